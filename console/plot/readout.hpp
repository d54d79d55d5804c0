// Cursor readouts: zero-order hold (the value a channel held at time t is its last sample at or
// before t), never the nearest sample (PlotJuggler #1197). Pure.
#pragma once
#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>

namespace s2d::plot {

// Index of the last sample with t[i] <= t_s, or none before the first sample.
inline std::optional<std::size_t> hold_index(std::span<const double> t, double t_s) {
  const auto it = std::upper_bound(t.begin(), t.end(), t_s);
  if (it == t.begin()) return std::nullopt;
  return static_cast<std::size_t>(it - t.begin() - 1);
}

template <class V>
std::optional<double> hold_value(std::span<const double> t, std::span<const V> v, double t_s) {
  const auto i = hold_index(t.first(std::min(t.size(), v.size())), t_s);
  if (!i) return std::nullopt;
  return static_cast<double>(v[*i]);
}

}  // namespace s2d::plot
