#include "agent/sim/camera/camera_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "shared/math/vec2.hpp"

namespace s2d {

double CameraModel::fx_px() const {
  return (width_px / 2.0) / std::tan(deg_to_rad(hfov_deg) / 2.0);
}

namespace {

std::array<double, 3> read_vec3(const JsonObject& o, const char* key, double lo, double hi) {
  const auto& v = o.raw(key);
  if (!v.is_array() || v.size() != 3) o.fail(key, "expected [x, y, z], three numbers");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number()) o.fail(key, "expected [x, y, z], three numbers");
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i]) || out[i] < lo || out[i] > hi)
      o.fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", out[i], lo, hi));
  }
  return out;
}

}  // namespace

CameraModel parse_camera_model(const JsonObject& o) {
  o.only_keys({"width_px", "height_px", "rate_hz", "hfov_deg", "position_m", "pitch_down_deg",
               "noise_sigma_gray", "exposure_jitter", "vignetting"});
  CameraModel m;
  m.width_px = o.integer("width_px", 16, 4096);
  m.height_px = o.integer("height_px", 16, 4096);
  m.rate_hz = o.number("rate_hz", 0.5, 240.0);
  m.hfov_deg = o.number("hfov_deg", 10.0, 160.0);
  // The camera sits on the robot: within a metre of the body origin.
  m.position_m = read_vec3(o, "position_m", -1.0, 1.0);
  // It must look at the floor in front of the robot, so it points below the body's x axis.
  m.pitch_down_deg = o.number("pitch_down_deg", 0.0, 89.0);
  m.noise_sigma_gray = o.number("noise_sigma_gray", 0.0, 50.0);
  m.exposure_jitter = o.number("exposure_jitter", 0.0, 0.5);
  m.vignetting = o.number("vignetting", 0.0, 0.9);
  return m;
}

}  // namespace s2d
