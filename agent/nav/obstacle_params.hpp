// Range-based obstacle handling, the corridor maneuver and line re-acquisition (Sections 4.2-4.3),
// declared in nav_param_table.hpp (one member per row, initialised to its declared default). The paper
// gives the corridor constants (Table 2) and leaves the rest to its reference implementation; the
// values are this project's, chosen for the course (docs/calibration.md).
#pragma once
#include <cstdint>
#include <span>

#include "agent/nav/nav_param_table.hpp"
#include "shared/core/param_table.hpp"

namespace s2d::nav {

enum class CorridorManeuver : std::uint8_t {
  split,    // 45 deg yaw -> ~10 cm push -> 45 deg yaw (the paper's maneuver)
  inplace,  // one in-place 90 deg yaw (the paper's baseline)
};

inline std::span<const ParamChoice<CorridorManeuver>> param_choices(CorridorManeuver) {
  static constexpr ParamChoice<CorridorManeuver> c[] = {{"split", CorridorManeuver::split},
                                                        {"inplace", CorridorManeuver::inplace}};
  return c;
}

struct ObstacleParams {
  S2D_OBSTACLE_PARAMS(S2D_PARAM_MEMBER)
};

struct AvoidanceParams {
  S2D_AVOIDANCE_PARAMS(S2D_PARAM_MEMBER)
};

struct ReacquireParams {
  S2D_REACQUIRE_PARAMS(S2D_PARAM_MEMBER)
};

struct CorridorParams {
  S2D_CORRIDOR_PARAMS(S2D_PARAM_MEMBER)
};

}  // namespace s2d::nav
