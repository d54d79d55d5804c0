#include "agent/robot/sensor_intake.hpp"

#include <chrono>

namespace s2d::robot {

using safety::Stream;

bool SensorIntake::offer_lowstate(const RobotSensors& c, double rx_s) {
  std::lock_guard lk(m_);
  RobotSensors& s = snap_.sensors;
  if (auto why = safety::check_lowstate(limits_, c, s.lowstate_stamp_s)) {
    ++snap_.hostile.per_stream[static_cast<int>(Stream::lowstate)];
    snap_.hostile.last_reason = *why;
    return false;
  }
  s.t_s = c.t_s;
  s.lowstate_stamp_s = c.lowstate_stamp_s;
  s.imu_rpy_rad = c.imu_rpy_rad;
  s.gyro_rps = c.gyro_rps;
  s.foot_force = c.foot_force;
  snap_.rx.lowstate_rx_s = rx_s;
  return true;
}

bool SensorIntake::offer_sportstate(const RobotSensors& c, double rx_s) {
  std::lock_guard lk(m_);
  RobotSensors& s = snap_.sensors;
  if (auto why = safety::check_sportstate(limits_, c, s.sport_stamp_s)) {
    ++snap_.hostile.per_stream[static_cast<int>(Stream::sportstate)];
    snap_.hostile.last_reason = *why;
    return false;
  }
  s.sport_stamp_s = c.sport_stamp_s;
  s.odom_position_m = c.odom_position_m;
  s.odom_velocity_mps = c.odom_velocity_mps;
  s.odom_yaw_speed_rps = c.odom_yaw_speed_rps;
  snap_.rx.sportstate_rx_s = rx_s;
  return true;
}

bool SensorIntake::offer_range(const RobotSensors& c, double rx_s) {
  std::lock_guard lk(m_);
  RobotSensors& s = snap_.sensors;
  if (auto why = safety::check_range(limits_, c, s.range_stamp_s)) {
    ++snap_.hostile.per_stream[static_cast<int>(Stream::range)];
    snap_.hostile.last_reason = *why;
    return false;
  }
  s.range_stamp_s = c.range_stamp_s;
  s.range_front_m = c.range_front_m;
  s.range_left_m = c.range_left_m;
  s.range_right_m = c.range_right_m;
  snap_.rx.range_rx_s = rx_s;
  return true;
}

bool SensorIntake::offer_camera(cv::Mat gray, double rx_s, double exposure_t_s) {
  {
    std::lock_guard lk(m_);
    std::optional<std::string> why;
    if (gray.type() != CV_8UC1)
      why = "camera image is not 8-bit grey";
    else
      why = safety::check_image_size(limits_, gray.cols, gray.rows);
    if (why) {
      ++snap_.hostile.per_stream[static_cast<int>(Stream::camera)];
      snap_.hostile.last_reason = *why;
      return false;
    }
    camera_.gray = std::move(gray);
    camera_.seq = ++camera_seq_;
    camera_.rx_s = rx_s;
    camera_.exposure_t_s = exposure_t_s;
    snap_.rx.camera_rx_s = rx_s;
  }
  camera_cv_.notify_all();
  return true;
}

void SensorIntake::count_hostile(Stream s, const std::string& reason) {
  std::lock_guard lk(m_);
  ++snap_.hostile.per_stream[static_cast<int>(s)];
  snap_.hostile.last_reason = reason;
}

SensorSnapshot SensorIntake::snapshot() const {
  std::lock_guard lk(m_);
  return snap_;
}

bool SensorIntake::wait_camera(std::uint64_t after_seq, int timeout_ms, CameraFrame& out) {
  std::unique_lock lk(m_);
  if (!camera_cv_.wait_for(lk, std::chrono::milliseconds(timeout_ms),
                           [&] { return camera_seq_ > after_seq; }))
    return false;
  out.gray = camera_.gray.clone();  // the producer replaces, never writes into, the stored image
  out.seq = camera_.seq;
  out.rx_s = camera_.rx_s;
  out.exposure_t_s = camera_.exposure_t_s;
  return true;
}

void SensorIntake::reset() {
  std::lock_guard lk(m_);
  const auto hostile = snap_.hostile;  // counts are for the agent's life, not a trial
  snap_ = SensorSnapshot{};
  snap_.hostile = hostile;
  camera_ = CameraFrame{};
}

}  // namespace s2d::robot
