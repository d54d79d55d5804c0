#include "shared/analysis/labels/line_metrics.hpp"

#include <algorithm>
#include <cstdlib>

namespace s2d {

LineMetrics line_metrics(const std::vector<TelemetrySample>& tel, const std::vector<TrialEvent>& events) {
  LineMetrics m;
  double last_loss_t = -1.0, exit_t = -1.0;
  for (const auto& e : events) {
    if (e.kind == EventKind::lost_line) {
      ++m.lost_line_events;
      last_loss_t = e.t_s;
    } else if (e.kind == EventKind::line_recovered) {
      ++m.recoveries;
      if (last_loss_t >= 0) m.max_recovery_s = std::max(m.max_recovery_s, e.t_s - last_loss_t);
      last_loss_t = -1.0;
    } else if (is_transition_to(e, UpperState::EXIT) && exit_t < 0) {
      exit_t = e.t_s;
    }
  }
  double start = -1.0;
  for (const auto& s : tel)
    if (s.cmd_vx_mps > 0.01) {
      start = s.t_s;
      break;
    }
  double end = exit_t >= 0 ? exit_t : (tel.empty() ? 0.0 : tel.back().t_s);
  // The trial ends when the line stays lost at its end: the traversal ended at that loss.
  if (last_loss_t >= 0 && last_loss_t <= end) {
    end = last_loss_t;
    --m.lost_line_events;  // the end of the tape is not a dropout
  }
  m.traversal_time_s = start >= 0 ? std::max(0.0, end - start) : 0.0;
  return m;
}

}  // namespace s2d
