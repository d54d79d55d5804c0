#include "console/dds/truth_clock.hpp"

#include <cmath>

namespace s2d::console {

void TruthClock::add_telemetry(double t_s, std::int64_t stamp_ns) {
  if (window_.empty()) ref_ns_ = stamp_ns;
  const Pair p{t_s, stamp_ns, t_s - static_cast<double>(stamp_ns - ref_ns_) * 1e-9};
  if (!window_.empty() && std::abs(p.offset_s - window_.front().offset_s) > kStepS) {
    before_step_offset_s_ = window_.front().offset_s;  // the wall clocks stepped
    window_.clear();
  }
  while (!window_.empty() && window_.back().offset_s <= p.offset_s) window_.pop_back();
  window_.push_back(p);
  while (window_.size() > 1 && window_.front().t_s < t_s - kWindowS) window_.pop_front();
  latest_t_s_ = t_s;
}

std::optional<double> TruthClock::trial_time_s(std::int64_t stamp_ns) const {
  if (window_.empty()) return std::nullopt;
  const double wall_s = static_cast<double>(stamp_ns - ref_ns_) * 1e-9;
  const double now_side = window_.front().offset_s + wall_s;
  if (!before_step_offset_s_) return now_side;
  const double before_side = *before_step_offset_s_ + wall_s;
  return std::abs(before_side - latest_t_s_) < std::abs(now_side - latest_t_s_) ? before_side : now_side;
}

}  // namespace s2d::console
