#include "console/dds/truth_clock.hpp"

namespace s2d::console {

void TruthClock::add_telemetry(double t_s, std::int64_t stamp_ns) {
  if (window_.empty()) ref_ns_ = stamp_ns;
  const Pair p{t_s, stamp_ns, t_s - static_cast<double>(stamp_ns - ref_ns_) * 1e-9};
  while (!window_.empty() && window_.back().offset_s <= p.offset_s) window_.pop_back();
  window_.push_back(p);
  while (window_.size() > 1 && window_.front().t_s < t_s - kWindowS) window_.pop_front();
}

std::optional<double> TruthClock::trial_time_s(std::int64_t stamp_ns) const {
  if (window_.empty()) return std::nullopt;
  return window_.front().offset_s + static_cast<double>(stamp_ns - ref_ns_) * 1e-9;
}

}  // namespace s2d::console
