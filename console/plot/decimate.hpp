// Per-pixel-column min/max decimation (what lets a million points draw like a thousand): every
// sample whose time falls in a column contributes to that column's min and max, so no spike is lost,
// and the column also keeps its first and last sample so the line joins neighbours correctly.
// Pure: the renderer and the tests call the same function.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "console/plot/transform.hpp"

namespace s2d::plot {

struct Column {
  int px = 0;           // column index from the plot's left edge
  float min = 0, max = 0;
  float first = 0, last = 0;
  std::uint32_t count = 0;  // samples in the column
};

struct Decimated {
  std::vector<Column> columns;  // columns that hold samples, left to right
  // The nearest samples just outside the visible range (so the line runs to the plot's edges).
  bool has_before = false, has_after = false;
  double t_before = 0, t_after = 0;
  float v_before = 0, v_after = 0;
  std::size_t visible_samples = 0;
};

// Block minima and maxima of a float channel at two levels (16 and 256 samples), so a column over
// thousands of samples costs tens of reads: ~0.8 extra bytes a sample (a float is 4). Built once a
// channel has loaded; NaN (missing) samples are left out of a block's min, max and count.
struct MinMaxIndex {
  static constexpr std::size_t kBlock1 = 16, kBlock2 = 256;
  std::vector<float> min1, max1, min2, max2;
  std::vector<std::uint8_t> count1;   // non-missing samples per 16-block
  std::vector<std::uint16_t> count2;  // per 256-block
  std::size_t bytes() const;
};
MinMaxIndex build_minmax_index(std::span<const float> v);

// Samples t[i] (sorted ascending) with values v[i]; NaN values (missing) are skipped. `columns` is
// the plot's width in pixels; column k holds the samples with floor((t - x.min) / x.span() * columns)
// == k (the last column also takes t == x.max). `map` is applied to every value first. With an
// `index` of v the result is the same, read from the blocks.
Decimated decimate(std::span<const double> t, std::span<const float> v, Range x, int columns,
                   ValueMap map = {}, const MinMaxIndex* index = nullptr);
// The same for integer channels (states, counters).
Decimated decimate(std::span<const double> t, std::span<const std::int16_t> v, Range x, int columns,
                   ValueMap map = {});

// Smallest and largest value over the decimated columns (and the edge samples); false if empty.
bool value_range(const Decimated& d, double& lo, double& hi);

// Index range [first, last) of samples with t in [x.min, x.max].
std::pair<std::size_t, std::size_t> visible_indices(std::span<const double> t, Range x);

}  // namespace s2d::plot
