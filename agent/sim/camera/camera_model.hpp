// The simulated Go2's front camera as an immutable description: a pinhole at the
// robot's front, tilted down toward the floor, with its photometric imperfections. Loaded once from the
// "camera" object of assets/robot.json and validated; the renderer and the geometry read it.
#pragma once
#include <array>

#include "agent/sim/camera/camera_param_table.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/core/param_table.hpp"

namespace s2d {

struct CameraModel {
  // One member per row of camera_param_table.hpp, initialised to its declared default.
  S2D_CAMERA_PARAMS(S2D_PARAM_MEMBER)

  // Pinhole intrinsics derived from the fields above (pixel centres at integer coordinates).
  double fx_px() const;
  double fy_px() const { return fx_px(); }
  double cx_px() const { return (width_px - 1) / 2.0; }
  double cy_px() const { return (height_px - 1) / 2.0; }
  double frame_period_s() const { return 1.0 / rate_hz; }
};

// Parses and validates a camera object; every field is required, unknown keys are rejected and each
// error names the field ("robot.json: camera.hfov_deg: value 200 is outside ...").
CameraModel parse_camera_model(const JsonObject& o);

}  // namespace s2d
