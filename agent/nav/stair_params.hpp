// Parameters of the stair traversal (Section 4.4, Table 2), declared in nav_param_table.hpp. The
// options beyond the paper are named and off by default.
#pragma once
#include <cstdint>
#include <span>

#include "agent/nav/nav_param_table.hpp"
#include "shared/core/param_table.hpp"

namespace s2d::nav {

enum class Cadence : std::uint8_t {
  settle,           // climb-settle: burst, stop, evaluate on the settled pitch (the paper's proposal)
  continuous,       // climb without stopping, evaluate in motion (the paper's ablation arm)
};

enum class ArrivalRule : std::uint8_t {
  relative,  // min pitch < PITCH_DEEP, then pitch - min > PITCH_RECOVERY (the paper's rule)
  absolute,  // pitch > absolute_arrival_pitch_deg after the minimum climb (the ablation it did not run)
};

inline std::span<const ParamChoice<Cadence>> param_choices(Cadence) {
  static constexpr ParamChoice<Cadence> c[] = {{"settle", Cadence::settle}, {"continuous", Cadence::continuous}};
  return c;
}
inline std::span<const ParamChoice<ArrivalRule>> param_choices(ArrivalRule) {
  static constexpr ParamChoice<ArrivalRule> c[] = {{"relative", ArrivalRule::relative},
                                                   {"absolute", ArrivalRule::absolute}};
  return c;
}

struct StairParams {
  // One member per row of the table (nav_param_table.hpp), initialised to its declared default.
  S2D_STAIR_PARAMS(S2D_PARAM_MEMBER)
  // Not a parameter: the heading change on the top (+ left), set from the course for each trial.
  double summit_turn_deg = -90.0;
};

}  // namespace s2d::nav
