#include "shared/analysis/labels/corridor_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "shared/math/vec2.hpp"
#include "shared/trace/sub_states.hpp"

namespace s2d {

CorridorMetrics corridor_metrics(const std::vector<TelemetrySample>& tel,
                                 const std::vector<TruthSample>& truth) {
  CorridorMetrics m;
  std::size_t first = tel.size(), last = tel.size();
  for (std::size_t i = 0; i < tel.size(); ++i) {
    if (tel[i].upper_state == UpperState::NARROW_CORRIDOR) {
      if (first == tel.size()) first = i;
      last = i;
    } else if (first != tel.size()) {
      break;
    }
  }
  if (first == tel.size()) return m;
  m.seen = true;
  m.enter_t_s = tel[first].t_s;
  const std::size_t exit_i = std::min(last + 1, tel.size() - 1);
  m.exit_t_s = tel[exit_i].t_s;
  m.corridor_time_s = m.exit_t_s - m.enter_t_s;
  // Completed: the segment ended (a later iteration exists) after the turn, walking the new leg,
  // and not by the maneuver failing. The coordinator leaves NARROW_CORRIDOR in the iteration the
  // maneuver reaches DONE, so the last corridor iteration shows EXIT_WALK and the next one carries
  // DONE (or FAILED) or already the next state's phase.
  const auto last_phase = static_cast<CorridorPhase>(tel[last].sub_state);
  const bool after_turn = last_phase == CorridorPhase::EXIT_WALK || last_phase == CorridorPhase::DONE;
  const bool failed_exit = last + 1 < tel.size() && tel[last + 1].upper_state == UpperState::EXIT &&
                           tel[last + 1].sub_state == static_cast<std::uint8_t>(CorridorPhase::FAILED);
  m.completed = last + 1 < tel.size() && after_turn && !failed_exit;
  const double entry = tel[first].imu_yaw_deg;
  const double change = tel[exit_i].imu_yaw_deg - entry;
  m.turn_deg = change;
  const double axis_exit = entry + 90.0 * std::round(change / 90.0);
  m.exit_heading_error_deg = std::abs(tel[exit_i].imu_yaw_deg - axis_exit);
  double min_range = 1e9;
  for (std::size_t i = first; i <= last; ++i) {
    const auto& s = tel[i];
    min_range = std::min({min_range, double(s.range_left_m), double(s.range_right_m)});
    const auto ph = static_cast<CorridorPhase>(s.sub_state);
    if (ph == CorridorPhase::APPROACH) {
      m.peak_heading_deviation_deg =
          std::max(m.peak_heading_deviation_deg, std::abs(double(s.imu_yaw_deg) - entry));
    } else if (ph == CorridorPhase::EXIT_WALK || ph == CorridorPhase::DONE) {
      m.peak_heading_deviation_deg =
          std::max(m.peak_heading_deviation_deg, std::abs(double(s.imu_yaw_deg) - axis_exit));
    }
  }
  m.min_lateral_range_m = min_range;
  if (truth.size() >= tel.size()) {
    m.truth_available = true;
    for (std::size_t i = first; i <= exit_i; ++i) {
      m.wall_contact = m.wall_contact || truth[i].contact;
      m.max_penetration_m = std::max(m.max_penetration_m, double(truth[i].penetration_m));
      if (truth[i].fall) m.completed = false;  // fell in the corridor: not a traversal
    }
  }
  return m;
}

}  // namespace s2d
