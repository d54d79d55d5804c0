// One trial in real time: the same trial runner as the lockstep driver (trial::TrialRun) with a
// steady clock and a wire sink — the control loop on its own thread at the imposed rate (each
// iteration held to its period by robot::Pacer; the measured period goes into telemetry), the camera
// pipeline on a second thread that never delays the loop (the loop reads its latest result), and the
// safety supervisor between the coordinator and the robot. The trial ends on its own (route done, failure, timeout, fall) or when the supervisor aborts
// it (stale lowstate, lost heartbeat, stop, e-stop); either way the robot is left holding (StopMove).
#pragma once
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "agent/trial/trial_record.hpp"
#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/nav_params.hpp"
#include "agent/robot/robot_backend.hpp"
#include "agent/runtime/runtime_sink.hpp"
#include "agent/safety/safety_params.hpp"
#include "shared/course/course.hpp"
#include "shared/trace/trial_kind.hpp"

namespace s2d::runtime {

struct RealtimeTrialConfig {
  std::uint64_t trial_uid = 1;
  TrialKind kind = TrialKind::stair;
  std::uint64_t seed = 1;
  nav::NavParams params;          // resolved; params.loop.rate_hz is the imposed rate
  Course course;                  // its route is the task chain
  double max_duration_s = 120.0;  // then the trial ends with failure "timeout"
  double post_roll_s = 1.0;       // keep looping after EXIT to record the consequences
  bool camera = true;             // run the camera pipeline (if the backend has a camera)
  bool publish_roi = true;        // JPEG-encode the ROI of every frame for the sink
  int roi_jpeg_quality = 70;
  safety::SafetyParams safety;
};

// Written by the command thread, read by the loop every iteration.
struct ControlInputs {
  std::atomic<double> heartbeat_rx_s{-1.0};  // the lease holder last heard (agent steady clock)
  std::atomic<bool> estop{false};
  std::atomic<bool> stop{false};
  std::string stop_by;  // set before `stop` is raised
};

// Loop timing since the last take_window() (for the ~2 Hz status).
struct LoopWindow {
  std::uint64_t iterations = 0;
  double seconds = 0.0;       // wall time covered
  double max_period_s = 0.0;  // worst period in the window
};

class RealtimeTrial {
 public:
  RealtimeTrial(robot::RobotBackend& backend, RealtimeTrialConfig config, RuntimeSink& sink,
                ControlInputs& controls);
  ~RealtimeTrial();  // stops and joins if still running
  RealtimeTrial(const RealtimeTrial&) = delete;
  RealtimeTrial& operator=(const RealtimeTrial&) = delete;

  void start();
  bool done() const { return done_; }
  void join();
  // After done(): what the trial produced (telemetry, truth, events, outcome), and why it was
  // aborted if the supervisor ended it (empty otherwise).
  const trial::TrialRecord& record() const { return record_; }
  const std::string& abort_reason() const { return abort_reason_; }
  std::uint64_t camera_frames_processed() const { return frames_done_; }
  LoopWindow take_window();
  std::uint8_t upper_state() const { return upper_state_; }

 private:
  void control_loop();
  void camera_loop();

  robot::RobotBackend& backend_;
  RealtimeTrialConfig cfg_;
  RuntimeSink& sink_;
  ControlInputs& controls_;
  std::thread loop_thread_, camera_thread_;
  std::atomic<bool> done_{false};
  std::atomic<bool> camera_running_{false};
  trial::TrialRecord record_;
  std::string abort_reason_;

  // camera pipeline -> loop: the latest measurement
  std::mutex line_m_;
  LineMeasurement line_latest_;
  std::uint64_t line_seq_ = 0;
  std::atomic<std::uint64_t> frames_done_{0};
  std::atomic<double> trial_t0_s_{0.0};

  // loop -> status
  std::mutex window_m_;
  LoopWindow window_;
  double window_start_s_ = -1.0;
  std::atomic<std::uint8_t> upper_state_{0};
};

}  // namespace s2d::runtime
