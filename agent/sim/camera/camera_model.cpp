#include "agent/sim/camera/camera_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "shared/core/param_reader.hpp"
#include "shared/math/vec2.hpp"

namespace s2d {

double CameraModel::fx_px() const {
  return (width_px / 2.0) / std::tan(deg_to_rad(hfov_deg) / 2.0);
}

CameraModel parse_camera_model(const JsonObject& o) {
  CameraModel p;
  S2D_PARAM_READ_ALL(S2D_CAMERA_PARAMS);
  return p;
}

}  // namespace s2d
