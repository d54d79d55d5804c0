#include "console/plot/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

struct Acc {
  float min = std::numeric_limits<float>::infinity(), max = -std::numeric_limits<float>::infinity();
  std::uint32_t count = 0;
  void raw(float y) {
    if (std::isnan(y)) return;
    min = std::min(min, y), max = std::max(max, y), ++count;
  }
  void block(float lo, float hi, std::uint32_t n) {
    if (n == 0) return;
    min = std::min(min, lo), max = std::max(max, hi), count += n;
  }
};

// min, max and count of v[a, b) from the index's blocks and raw samples at the ends
Acc range_minmax(std::span<const float> v, const MinMaxIndex& ix, std::size_t a, std::size_t b) {
  constexpr std::size_t B1 = MinMaxIndex::kBlock1, B2 = MinMaxIndex::kBlock2;
  const std::size_t n1 = ix.count1.size() * B1, n2 = ix.count2.size() * B2;  // samples the levels cover
  Acc acc;
  std::size_t i = a;
  for (; i < b && i % B1 != 0; ++i) acc.raw(v[i]);
  for (; i + B1 <= b && i + B1 <= n1 && i % B2 != 0; i += B1)
    acc.block(ix.min1[i / B1], ix.max1[i / B1], ix.count1[i / B1]);
  for (; i + B2 <= b && i + B2 <= n2; i += B2) acc.block(ix.min2[i / B2], ix.max2[i / B2], ix.count2[i / B2]);
  for (; i + B1 <= b && i + B1 <= n1; i += B1) acc.block(ix.min1[i / B1], ix.max1[i / B1], ix.count1[i / B1]);
  for (; i < b; ++i) acc.raw(v[i]);
  return acc;
}

Decimated decimate_indexed(std::span<const double> t, std::span<const float> v, Range x, int columns, ValueMap map,
                           const MinMaxIndex& ix) {
  Decimated d;
  const std::size_t n = std::min(t.size(), v.size());
  if (n == 0 || columns <= 0 || !x.valid()) return d;
  t = t.first(n);
  v = v.first(n);
  const auto [i0, i1] = visible_indices(t, x);
  const auto value = [&](std::size_t i) { return static_cast<float>(map(static_cast<double>(v[i]))); };
  for (std::size_t i = i0; i-- > 0;) {
    if (std::isnan(v[i])) continue;
    d.has_before = true, d.t_before = t[i], d.v_before = value(i);
    break;
  }
  for (std::size_t i = i1; i < n; ++i) {
    if (std::isnan(v[i])) continue;
    d.has_after = true, d.t_after = t[i], d.v_after = value(i);
    break;
  }
  d.visible_samples = i1 - i0;
  const double per_px = columns / x.span();
  const auto column_of = [&](std::size_t i) { return std::clamp(static_cast<int>((t[i] - x.min) * per_px), 0, columns - 1); };
  std::size_t a = i0;
  while (a < i1) {
    const int px = column_of(a);
    // the first sample of a later column (the same rule as the sample-by-sample path)
    const std::size_t b = static_cast<std::size_t>(
        std::partition_point(t.begin() + static_cast<std::ptrdiff_t>(a), t.begin() + static_cast<std::ptrdiff_t>(i1),
                             [&](const double& ti) { return column_of(static_cast<std::size_t>(&ti - t.data())) <= px; }) -
        t.begin());
    const Acc acc = range_minmax(v, ix, a, b);
    if (acc.count > 0) {
      float lo = static_cast<float>(map(acc.min)), hi = static_cast<float>(map(acc.max));
      if (lo > hi) std::swap(lo, hi);  // a negative scale
      std::size_t f = a, l = b - 1;
      while (std::isnan(v[f])) ++f;
      while (std::isnan(v[l])) --l;
      d.columns.push_back(Column{px, lo, hi, value(f), value(l), acc.count});
    }
    a = b;
  }
  return d;
}

}  // namespace

std::size_t MinMaxIndex::bytes() const {
  return (min1.capacity() + max1.capacity() + min2.capacity() + max2.capacity()) * sizeof(float) +
         count1.capacity() + count2.capacity() * sizeof(std::uint16_t);
}

MinMaxIndex build_minmax_index(std::span<const float> v) {
  constexpr std::size_t B1 = MinMaxIndex::kBlock1, B2 = MinMaxIndex::kBlock2;
  MinMaxIndex ix;
  const std::size_t n1 = v.size() / B1, n2 = v.size() / B2;
  ix.min1.resize(n1), ix.max1.resize(n1), ix.count1.resize(n1);
  for (std::size_t k = 0; k < n1; ++k) {
    Acc acc;
    for (std::size_t i = k * B1; i < (k + 1) * B1; ++i) acc.raw(v[i]);
    ix.min1[k] = acc.min, ix.max1[k] = acc.max, ix.count1[k] = static_cast<std::uint8_t>(acc.count);
  }
  ix.min2.resize(n2), ix.max2.resize(n2), ix.count2.resize(n2);
  constexpr std::size_t per = B2 / B1;
  for (std::size_t k = 0; k < n2; ++k) {
    Acc acc;
    for (std::size_t j = k * per; j < (k + 1) * per; ++j) acc.block(ix.min1[j], ix.max1[j], ix.count1[j]);
    ix.min2[k] = acc.min, ix.max2[k] = acc.max, ix.count2[k] = static_cast<std::uint16_t>(acc.count);
  }
  return ix;
}

Decimated decimate(std::span<const double> t, std::span<const float> v, Range x, int columns, ValueMap map,
                   const MinMaxIndex* index) {
  if (index) return decimate_indexed(t, v, x, columns, map, *index);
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
