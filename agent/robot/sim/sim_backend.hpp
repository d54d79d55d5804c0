// `--robot sim`: the in-process simulated Go2 stepping in real time on its own thread (2 ms steps held
// to steady_clock, a time-scale option for tests), its camera rendered on a second thread at the
// camera's rate so rendering never delays the physics. Between trials it keeps standing on the last
// course, so its streams stay fresh.
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "agent/trial/sim_world.hpp"
#include "agent/robot/robot_backend.hpp"
#include "agent/robot/sensor_intake.hpp"
#include "agent/sim/camera/camera_geometry.hpp"

namespace s2d::robot {

struct SimBackendOptions {
  std::string course_file;            // default: the shipped course
  std::string robot_file;             // default: the shipped robot
  double time_scale = 1.0;            // simulated seconds per real second
  TrialKind idle_course = TrialKind::stair;  // the course the robot stands on before the first trial
};

class SimBackend final : public RobotBackend {
 public:
  explicit SimBackend(SimBackendOptions o);
  ~SimBackend() override;
  std::string name() const override { return "sim"; }
  void prepare_trial(const TrialSetup& setup) override;
  SensorSnapshot snapshot() const override { return intake_.snapshot(); }
  void send(const SportCommand& c) override;
  bool has_camera() const override;
  bool wait_camera(std::uint64_t after_seq, int timeout_ms, CameraFrame& out) override {
    return intake_.wait_camera(after_seq, timeout_ms, out);
  }
  std::optional<TruthSample> truth() const override;
  std::vector<TrialEvent> take_events() override;

 private:
  void start_threads();
  void stop_threads();
  void step_thread();
  void render_thread();
  const trial::SimWorld& world_for(TrialKind kind);

  SimBackendOptions o_;
  std::map<TrialKind, std::unique_ptr<trial::SimWorld>> worlds_;
  const trial::SimWorld* world_ = nullptr;
  std::uint64_t seed_ = 0;
  std::pair<int, int> camera_rows_{0, 0};

  mutable std::mutex sim_m_;  // guards state_
  sim::SimState state_;
  std::vector<TrialEvent> events_;  // raised by the simulator, not yet taken

  SensorIntake intake_;
  std::atomic<bool> running_{false};
  std::thread step_thread_, render_thread_;
  // frame requests from the step thread to the render thread
  std::mutex frame_m_;
  std::condition_variable frame_cv_;
  bool frame_pending_ = false;
  BodyPose frame_pose_{};
  double frame_t_s_ = 0.0;
  std::int64_t frame_index_ = 0;
};

}  // namespace s2d::robot
