// The simulated Go2's front camera as an immutable description: a pinhole at the
// robot's front, tilted down toward the floor, with its photometric imperfections. Loaded once from the
// "camera" object of assets/robot.json and validated; the renderer and the geometry read it.
#pragma once
#include <array>

#include "shared/core/json_reader.hpp"

namespace s2d {

struct CameraModel {
  int width_px = 640;      // image columns
  int height_px = 480;     // image rows
  double rate_hz = 15.0;   // frame rate; frames are rendered at multiples of 1/rate
  double hfov_deg = 70.0;  // horizontal field of view (square pixels: vfov follows)
  std::array<double, 3> position_m{0.30, 0.0,
                                   0.05};  // optical centre in the body frame (x fwd, y left, z up)
  double pitch_down_deg = 35.0;            // optical axis below the body's x axis
  double noise_sigma_gray = 2.0;           // additive sensor noise, grey levels (1 sigma)
  double exposure_jitter = 0.10;           // per-frame gain varies uniformly in [1 - j, 1 + j]
  double vignetting = 0.10;                // relative darkening at the image corners (0 = none)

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
