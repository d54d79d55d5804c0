// Shared by the camera and line tests: the default camera (the values the lead puts in
// assets/robot.json), the shipped e2e course and its floor texture, and poses on the tape.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "agent/sim/camera/camera_geometry.hpp"
#include "agent/sim/camera/camera_model.hpp"
#include "agent/sim/camera/floor_texture.hpp"
#include "shared/course/course.hpp"

namespace s2d::testing {

// A Go2 front camera for the tests: 640 x 480 px at 15 Hz, 70 deg horizontal field of view.
inline const char* kDefaultCameraJson = R"({
  "width_px": 640, "height_px": 480, "rate_hz": 15, "hfov_deg": 70,
  "position_m": [0.30, 0.0, 0.05], "pitch_down_deg": 35,
  "noise_sigma_gray": 2.0, "exposure_jitter": 0.1, "vignetting": 0.1
})";

inline nlohmann::json default_camera_json() {
  return nlohmann::json::parse(kDefaultCameraJson);
}

inline CameraModel camera_from(const nlohmann::json& j) {
  return parse_camera_model(JsonObject(j, "robot.json", "camera"));
}

inline CameraModel default_camera() {
  return camera_from(default_camera_json());
}

// The same camera without noise, gain jitter or vignetting: for exact geometric checks.
inline CameraModel clean_camera() {
  auto j = default_camera_json();
  j["noise_sigma_gray"] = 0.0;
  j["exposure_jitter"] = 0.0;
  j["vignetting"] = 0.0;
  return camera_from(j);
}

inline const Course& e2e_course() {
  static const Course c = load_course(default_course_file(), "e2e");
  return c;
}

inline const FloorTexture& e2e_texture() {
  static const FloorTexture t(e2e_course());
  return t;
}

// Standing height of the Go2's body origin used by the tests.
constexpr double kBodyHeight_m = 0.30;

// A body pose relative to the tape at arc length s: `lateral_m` = where the tape centre lies in the body
// frame (+ = tape to the robot's LEFT), `heading_rad` = robot yaw minus the tape's direction (+ = turned
// left).
inline BodyPose pose_on_tape(double s_m, double lateral_m, double heading_rad, double z_m = kBodyHeight_m) {
  const Track& t = *e2e_course().track;
  const Vec2 c = t.point_at(s_m);
  const double yaw = t.heading_at(s_m) + heading_rad;
  const Vec2 p = c - rotate(Vec2{0.0, lateral_m}, yaw);
  return {p.x, p.y, z_m, 0.0, 0.0, yaw};
}

}  // namespace s2d::testing
