#include "console/plot/decimate.hpp"

#include <algorithm>
#include <cmath>

namespace s2d::plot {

std::pair<std::size_t, std::size_t> visible_indices(std::span<const double> t, Range x) {
  const auto lo = std::lower_bound(t.begin(), t.end(), x.min);
  const auto hi = std::upper_bound(lo, t.end(), x.max);
  return {static_cast<std::size_t>(lo - t.begin()), static_cast<std::size_t>(hi - t.begin())};
}

namespace {

template <class V>
Decimated decimate_impl(std::span<const double> t, std::span<const V> v, Range x, int columns, ValueMap map) {
  Decimated d;
  const std::size_t n = std::min(t.size(), v.size());
  if (n == 0 || columns <= 0 || !x.valid()) return d;
  t = t.first(n);
  const auto [i0, i1] = visible_indices(t, x);
  const auto value = [&](std::size_t i) { return static_cast<float>(map(static_cast<double>(v[i]))); };
  for (std::size_t i = i0; i-- > 0;) {  // nearest non-missing sample before the range
    const float y = value(i);
    if (std::isnan(y)) continue;
    d.has_before = true, d.t_before = t[i], d.v_before = y;
    break;
  }
  for (std::size_t i = i1; i < n; ++i) {
    const float y = value(i);
    if (std::isnan(y)) continue;
    d.has_after = true, d.t_after = t[i], d.v_after = y;
    break;
  }
  d.visible_samples = i1 - i0;
  const double per_px = columns / x.span();
  d.columns.reserve(std::min<std::size_t>(static_cast<std::size_t>(columns), i1 - i0));
  Column* c = nullptr;
  for (std::size_t i = i0; i < i1; ++i) {
    const float y = value(i);
    if (std::isnan(y)) continue;
    int px = static_cast<int>((t[i] - x.min) * per_px);
    px = std::clamp(px, 0, columns - 1);  // t == x.max lands in the last column
    if (c == nullptr || c->px != px) {
      d.columns.push_back(Column{px, y, y, y, y, 0});
      c = &d.columns.back();
    }
    c->min = std::min(c->min, y);
    c->max = std::max(c->max, y);
    c->last = y;
    ++c->count;
  }
  return d;
}

}  // namespace

Decimated decimate(std::span<const double> t, std::span<const float> v, Range x, int columns, ValueMap map) {
  return decimate_impl(t, v, x, columns, map);
}

Decimated decimate(std::span<const double> t, std::span<const std::int16_t> v, Range x, int columns,
                   ValueMap map) {
  return decimate_impl(t, v, x, columns, map);
}

bool value_range(const Decimated& d, double& lo, double& hi) {
  bool any = false;
  const auto add = [&](double a, double b) {
    if (!any) lo = a, hi = b, any = true;
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  };
  for (const auto& c : d.columns) add(c.min, c.max);
  return any;
}

}  // namespace s2d::plot
