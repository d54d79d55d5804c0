#include "console/plot/runs.hpp"

#include <algorithm>

#include "console/plot/decimate.hpp"

namespace s2d::plot {

std::vector<Run> state_runs(std::span<const double> t, std::span<const std::int16_t> v, Range x) {
  std::vector<Run> out;
  const std::size_t n = std::min(t.size(), v.size());
  if (n == 0) return out;
  t = t.first(n);
  auto [i0, i1] = visible_indices(t, x);
  if (i0 > 0) --i0;  // the value held when the range begins
  for (std::size_t i = i0; i < i1; ++i) {
    if (!out.empty() && out.back().value == v[i]) continue;
    if (!out.empty()) out.back().t1_s = t[i];
    out.push_back(Run{t[i], t[i], v[i]});
  }
  // the last run holds until the next change after the range (or the last sample)
  if (!out.empty()) {
    out.back().t1_s = t[n - 1];
    for (std::size_t i = i1; i < n; ++i)
      if (v[i] != out.back().value) {
        out.back().t1_s = t[i];
        break;
      }
  }
  std::erase_if(out, [](const Run& r) { return r.value < 0; });
  return out;
}

std::vector<Interval> all_above(std::span<const double> t, std::span<const std::span<const float>> channels,
                                double threshold) {
  std::vector<Interval> out;
  std::size_t n = t.size();
  for (const auto& c : channels) n = std::min(n, c.size());
  bool in = false;
  for (std::size_t i = 0; i < n; ++i) {
    bool all = !channels.empty();
    for (const auto& c : channels) all = all && c[i] > threshold;
    if (all && !in) out.push_back({t[i], t[i]}), in = true;
    if (!all && in) out.back().t1_s = t[i], in = false;
  }
  if (in) out.back().t1_s = t[n - 1];
  return out;
}

}  // namespace s2d::plot
