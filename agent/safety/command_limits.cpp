#include "agent/safety/command_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace s2d::safety {
namespace {

void clamp_one(CheckedCommand& r, double& v, double lo, double hi, const char* name) {
  const double c = std::clamp(v, lo, hi);
  if (c != v) {
    if (!r.reason.empty()) r.reason += "; ";
    r.reason += fmt::format("{} {} clamped to {}", name, v, c);
    r.clamped = true;
    v = c;
  }
}

}  // namespace

CheckedCommand check_command(const SportCommand& c) {
  CheckedCommand r;
  r.command = c;
  const struct {
    double v;
    const char* name;
  } fields[] = {{c.vx_mps, "vx"}, {c.vy_mps, "vy"}, {c.vyaw_rps, "vyaw"}};
  for (const auto& f : fields) {
    if (!std::isfinite(f.v)) {
      r.rejected = true;
      r.reason = fmt::format("{} command rejected: {} is {}", to_string(c.kind), f.name, f.v);
      r.command = SportCommand{};  // StopMove
      return r;
    }
  }
  if (c.kind != SportCommandKind::move) {
    // Only Move carries velocities; the others go out without them.
    r.command.vx_mps = r.command.vy_mps = r.command.vyaw_rps = 0.0;
    return r;
  }
  clamp_one(r, r.command.vx_mps, SportLimits::vx_min_mps, SportLimits::vx_max_mps, "vx");
  clamp_one(r, r.command.vy_mps, -SportLimits::vy_max_mps, SportLimits::vy_max_mps, "vy");
  clamp_one(r, r.command.vyaw_rps, -SportLimits::vyaw_max_rps, SportLimits::vyaw_max_rps, "vyaw");
  return r;
}

}  // namespace s2d::safety
