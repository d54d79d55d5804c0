// The simulated front camera's parameters, declared once: X(type, name, default, lo, hi, unit,
// meaning), the "camera" section of assets/robot.json (shared/core/param_table.hpp says what is
// generated from them). Defaults = the values robot.json ships (docs/calibration.md: sources).
#pragma once

#define S2D_CAMERA_PARAMS(X)                                                                            \
  X(int, width_px, 640, 16, 4096, "px", "image columns")                                                 \
  X(int, height_px, 480, 16, 4096, "px", "image rows")                                                   \
  X(double, rate_hz, 15.0, 0.5, 240.0, "Hz", "frames delivered to the line pipeline (rendered at multiples of 1/rate)") \
  X(double, hfov_deg, 70.0, 10.0, 160.0, "deg", "horizontal field of view (square pixels: vfov follows)") \
  X(Vec3Param, position_m, (Vec3Param{0.30, 0.0, 0.05}), -1.0, 1.0, "m", "optical centre in the body frame (x fwd, y left, z up): on the robot") \
  X(double, pitch_down_deg, 35.0, 0.0, 89.0, "deg", "optical axis below the body's x axis (it looks at the floor ahead)") \
  X(double, noise_sigma_gray, 3.0, 0.0, 50.0, "gray", "additive sensor noise (1 sigma)")                    \
  X(double, exposure_jitter, 0.08, 0.0, 0.5, "1", "per-frame gain varies uniformly in [1 - j, 1 + j] (auto-exposure)") \
  X(double, vignetting, 0.10, 0.0, 0.9, "1", "relative darkening at the image corners (0 = none)")
