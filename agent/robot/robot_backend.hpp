// What the agent needs from a robot, whichever it is: the latest sensor snapshot with the time each
// stream was last received, sport commands, and the latest camera image. Implementations: go2/ (a
// Go2 or s2d-sim over DDS with Unitree's topics) and sim/ (the in-process simulator in real time).
// Every method is thread-safe: the control loop, the camera pipeline and the command thread call in
// concurrently.
#pragma once
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/safety/sample_checks.hpp"
#include "shared/robot/robot_io.hpp"
#include "shared/trace/trace.hpp"
#include "shared/trace/trial_kind.hpp"

namespace s2d::robot {

// When each stream last delivered an accepted sample (agent steady clock, s; -1 = never).
struct StreamTimes {
  double lowstate_rx_s = -1.0;
  double sportstate_rx_s = -1.0;
  double range_rx_s = -1.0;
  double camera_rx_s = -1.0;
};

struct SensorSnapshot {
  RobotSensors sensors;           // the latest accepted value of every stream (robot stamps)
  StreamTimes rx;                 // receive times
  safety::HostileCounts hostile;  // samples rejected so far
};

// One camera image, decoded to grey.
struct CameraFrame {
  cv::Mat gray;                // CV_8UC1
  std::uint64_t seq = 0;       // increasing per backend, from 1
  double rx_s = -1.0;          // when it arrived (agent steady clock)
  double exposure_t_s = -1.0;  // robot/simulator time of the exposure if known
};

// What the sim backend needs to set up a trial (ignored by a real robot: it is where it is).
struct TrialSetup {
  TrialKind kind = TrialKind::stair;  // also the course name
  std::uint64_t seed = 1;
  std::optional<LinePipelineParams> line_pipeline;  // the pipeline that will read the images: a renderer
                                                    // may fill only its region of interest
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual std::string name() const = 0;  // "go2" | "sim"
  // Called before each trial (the sim resets its world to the trial's course and seed and returns once
  // its streams deliver again).
  virtual void prepare_trial(const TrialSetup& setup) = 0;
  // Called after each trial.
  virtual void end_trial() {}
  virtual SensorSnapshot snapshot() const = 0;
  virtual void send(const SportCommand& c) = 0;  // already checked by the safety supervisor
  virtual bool has_camera() const = 0;
  // Waits up to `timeout_ms` for an image newer than `after_seq`; true and fills `out` if there is one.
  virtual bool wait_camera(std::uint64_t after_seq, int timeout_ms, CameraFrame& out) = 0;
  // Ground truth now, only where a simulator provides it (for the trial summary, never the controllers).
  virtual std::optional<TruthSample> truth() const { return std::nullopt; }
  // Events a simulator raised since the last call (contact_begin/contact_end/fall), with simulator time.
  virtual std::vector<TrialEvent> take_events() { return {}; }
  // Sport-service responses seen with a non-zero status (go2 only): for the status and logs.
  virtual std::uint64_t command_errors() const { return 0; }
};

}  // namespace s2d::robot
