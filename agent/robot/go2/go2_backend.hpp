// `--robot go2`: a Go2 (or s2d-sim) over DDS with Unitree's own topics and types (shared/go2):
// subscribes rt/lowstate, rt/sportmodestate, rt/utlidar/range_info (best-effort), sends sport
// requests on rt/api/sport/request and reads rt/api/sport/response; the camera through the videohub
// service (api 1001, one JPEG per request) or, with `camera`, an OpenCV VideoCapture device or
// GStreamer pipeline. Every sample passes the hostile-sample checks before it is used. If a simulator
// publishes rt/s2d/sim/truth on the domain, the latest truth is offered for trial summaries.
#pragma once
#include <memory>
#include <string>

#include "agent/robot/robot_backend.hpp"

namespace s2d::robot {

struct Go2BackendOptions {
  int domain = 0;                // 0 on a real Go2
  std::string camera;            // "" = videohub; a number = /dev/videoN; else a device path or pipeline
  double camera_rate_hz = 15.0;  // frames requested (videohub) or read (VideoCapture) per second
  int videohub_timeout_ms = 500;
};

std::unique_ptr<RobotBackend> make_go2_backend(const Go2BackendOptions& o);

}  // namespace s2d::robot
