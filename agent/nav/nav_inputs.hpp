// What every controller in agent/nav reads in one iteration: the robot's latest streams and the
// camera pipeline's result if a new frame arrived. Built by the loop driver; never owns I/O.
#pragma once
#include "agent/nav/line/line_detect.hpp"
#include "shared/robot/robot_io.hpp"

namespace s2d::nav {

struct NavInputs {
  double t_s = 0.0;                      // loop time, s
  const RobotSensors* sensors = nullptr; // latest sample of every stream
  const LineMeasurement* line = nullptr; // fresh camera result, or null if no new frame
  bool fresh_ranges = false;             // the range stream delivered since the last iteration
};

inline double imu_pitch_deg(const NavInputs& in) { return in.sensors->imu_rpy_rad[1] * 57.29577951308232; }
inline double imu_yaw_rad(const NavInputs& in) { return in.sensors->imu_rpy_rad[2]; }

}  // namespace s2d::nav
