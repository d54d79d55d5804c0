// What every controller in agent/nav reads in one iteration: the robot's latest streams and the
// camera pipeline's result if a new frame arrived. Built by the loop driver; never owns I/O.
#pragma once
#include "agent/nav/line/line_detect.hpp"
#include "shared/math/vec2.hpp"
#include "shared/robot/robot_io.hpp"

namespace s2d::nav {

struct NavInputs {
  double t_s = 0.0;                      // loop time, s
  const RobotSensors* sensors = nullptr; // latest sample of every stream
  const LineMeasurement* line = nullptr; // fresh camera result, or null if no new frame
  bool fresh_ranges = false;             // the range stream delivered since the last iteration
  double dt_s = 0.0;                     // since the active behaviour's previous step, 0 on the tick it is
                                         // entered (set by the coordinator), s
};

inline double imu_pitch_deg(const NavInputs& in) { return rad_to_deg(in.sensors->imu_rpy_rad[1]); }
inline double imu_yaw_rad(const NavInputs& in) { return in.sensors->imu_rpy_rad[2]; }

}  // namespace s2d::nav
