// The thread-safe latest-value store every backend feeds: each new stream sample is checked
// (agent/safety/sample_checks) before it is merged; rejected ones are counted and do not refresh the
// stream's receive time. Camera images are kept here too (latest only) with a condition variable for
// the camera pipeline.
#pragma once
#include <condition_variable>
#include <mutex>

#include "agent/robot/robot_backend.hpp"
#include "agent/safety/safety_params.hpp"

namespace s2d::robot {

class SensorIntake {
 public:
  explicit SensorIntake(safety::SampleLimits limits = {}) : limits_(limits) {}
  // `candidate` carries the new sample in the fields of its stream (the others are ignored).
  // Returns false if the sample was rejected as hostile.
  bool offer_lowstate(const RobotSensors& candidate, double rx_s);
  bool offer_sportstate(const RobotSensors& candidate, double rx_s);
  bool offer_range(const RobotSensors& candidate, double rx_s);
  // A decoded image (encoded size checked by the caller with count_hostile on failure).
  bool offer_camera(cv::Mat gray, double rx_s, double exposure_t_s);
  void count_hostile(safety::Stream s, const std::string& reason);
  SensorSnapshot snapshot() const;
  bool wait_camera(std::uint64_t after_seq, int timeout_ms, CameraFrame& out);
  void reset();  // forget everything (a new simulated trial)
  const safety::SampleLimits& limits() const { return limits_; }

 private:
  safety::SampleLimits limits_;
  mutable std::mutex m_;
  SensorSnapshot snap_;
  std::condition_variable camera_cv_;
  CameraFrame camera_;
  std::uint64_t camera_seq_ = 0;
};

}  // namespace s2d::robot
