#include "agent/nav/stair_arrival.hpp"

#include <algorithm>

namespace s2d::nav {

ArrivalReason arrival_update(const StairParams& p, StairState& s, double pitch_deg,
                             const std::array<float, 4>& foot_force, double t_s, bool settled) {
  // Deep-pitch excursions, counted on every sample (the paper logs the count at trigger: 1).
  if (!s.in_deep_excursion && pitch_deg < p.pitch_deep_deg) {
    s.in_deep_excursion = true;
    ++s.peak_events;
  } else if (s.in_deep_excursion && pitch_deg > p.pitch_deep_deg + p.peak_hysteresis_deg) {
    s.in_deep_excursion = false;
  }
  // Four-foot confirmation (gate option): all channels above the contact threshold.
  const bool all_down = std::all_of(foot_force.begin(), foot_force.end(),
                                    [&](float f) { return f > p.contact_threshold; });
  if (all_down) {
    if (s.four_foot_since_t_s < 0) s.four_foot_since_t_s = t_s;
  } else {
    s.four_foot_since_t_s = -1.0;
  }
  if (!settled) return ArrivalReason::none;

  if (!s.have_min || pitch_deg < s.min_pitch_deg) {
    s.min_pitch_deg = pitch_deg;
    s.have_min = true;
  }
  s.margin_deg = pitch_deg - s.min_pitch_deg;
  s.deep_seen = s.min_pitch_deg < p.pitch_deep_deg;

  if (t_s - s.up_start_t_s < p.min_climb_s) return ArrivalReason::none;
  ArrivalReason fired = ArrivalReason::none;
  if (p.arrival_rule == ArrivalRule::relative) {
    if (s.deep_seen && s.margin_deg > p.recovery_margin_deg) fired = ArrivalReason::relative;
  } else if (pitch_deg > p.absolute_arrival_pitch_deg) {
    fired = ArrivalReason::absolute;
  }
  if (fired != ArrivalReason::none && p.four_foot_gate) {
    if (s.four_foot_since_t_s < 0 || t_s - s.four_foot_since_t_s < p.four_foot_gate_s) return ArrivalReason::none;
  }
  return fired;
}

}  // namespace s2d::nav
