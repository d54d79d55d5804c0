// Per-pixel-column min/max decimation and the state-lane runs, as pure functions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "console/plot/decimate.hpp"
#include "console/plot/runs.hpp"

namespace s2d::plot {
namespace {

// Brute force: min and max of every column's samples, straight from the definition.
struct Ref {
  float min = std::numeric_limits<float>::infinity(), max = -std::numeric_limits<float>::infinity();
  int count = 0;
};
std::vector<Ref> reference(const std::vector<double>& t, const std::vector<float>& v, Range x, int cols) {
  std::vector<Ref> r(static_cast<std::size_t>(cols));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < x.min || t[i] > x.max || std::isnan(v[i])) continue;
    const int px = std::min(cols - 1, static_cast<int>((t[i] - x.min) * cols / x.span()));
    auto& c = r[static_cast<std::size_t>(px)];
    c.min = std::min(c.min, v[i]);
    c.max = std::max(c.max, v[i]);
    ++c.count;
  }
  return r;
}

TEST(Decimate, KeepsEveryColumnsMinAndMaxOverAMillionPoints) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0, 1);
  const std::size_t n = 1'000'000;
  std::vector<double> t(n);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = i * 0.002;  // 500 Hz
    v[i] = std::sin(static_cast<float>(t[i])) + 0.1f * noise(rng);
  }
  v[123457] = 40;   // one-sample spikes must survive
  v[876543] = -55;
  for (const Range x : {Range{0, 2000}, Range{100.3, 1500.7}, Range{246.0, 247.5}}) {
    const int cols = 1213;
    const Decimated d = decimate(t, v, x, cols);
    const auto ref = reference(t, v, x, cols);
    std::size_t nonempty = 0, samples = 0;
    for (const auto& r : ref) nonempty += r.count > 0;
    ASSERT_EQ(d.columns.size(), nonempty);
    for (const Column& c : d.columns) {
      const Ref& r = ref[static_cast<std::size_t>(c.px)];
      EXPECT_EQ(c.min, r.min) << "column " << c.px;
      EXPECT_EQ(c.max, r.max) << "column " << c.px;
      EXPECT_EQ(static_cast<int>(c.count), r.count);
      samples += c.count;
    }
    EXPECT_EQ(samples, d.visible_samples);
    EXPECT_LE(d.columns.size(), static_cast<std::size_t>(cols));
  }
  double lo = 0, hi = 0;
  ASSERT_TRUE(value_range(decimate(t, v, Range{0, 2000}, 800), lo, hi));
  EXPECT_EQ(hi, 40);
  EXPECT_EQ(lo, -55);
}

TEST(Decimate, TheBlockIndexGivesExactlyTheSameColumns) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  const std::size_t n = 1'000'003;  // not a multiple of the block sizes
  std::vector<double> t(n);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 3.0 + i * 0.002;
    v[i] = u(rng);
    if (i % 1009 == 0) v[i] = std::numeric_limits<float>::quiet_NaN();  // missing samples
    if (i % 65537 == 0) v[i] = 90;
  }
  for (std::size_t i = 5000; i < 5300; ++i) v[i] = std::numeric_limits<float>::quiet_NaN();  // a whole block missing
  const MinMaxIndex ix = build_minmax_index(v);
  EXPECT_LT(ix.bytes(), n);  // well under a byte a sample
  for (const Range x : {Range{0, 2100}, Range{3.0, 2003.0}, Range{13.1, 13.9}, Range{500.01, 1700.3}}) {
    for (const ValueMap m : {ValueMap{}, ValueMap{-1000, 5}}) {
      for (const int cols : {1, 777, 1600}) {
        const Decimated a = decimate(t, v, x, cols, m);
        const Decimated b = decimate(t, v, x, cols, m, &ix);
        ASSERT_EQ(a.columns.size(), b.columns.size()) << x.min << " " << cols;
        for (std::size_t k = 0; k < a.columns.size(); ++k) {
          const Column &p = a.columns[k], &q = b.columns[k];
          ASSERT_EQ(p.px, q.px);
          ASSERT_EQ(p.min, q.min) << "column " << p.px;
          ASSERT_EQ(p.max, q.max) << "column " << p.px;
          ASSERT_EQ(p.first, q.first);
          ASSERT_EQ(p.last, q.last);
          ASSERT_EQ(p.count, q.count);
        }
        EXPECT_EQ(a.visible_samples, b.visible_samples);
        EXPECT_EQ(a.v_before, b.v_before);
        EXPECT_EQ(a.v_after, b.v_after);
      }
    }
  }
}

TEST(Decimate, FirstAndLastJoinNeighboursAndEdgesReachOutside) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6};
  const std::vector<float> v{10, 1, 5, 3, 7, 2, 20};
  const Decimated d = decimate(t, v, Range{0.5, 5.5}, 2);  // columns [0.5,3) and [3,5.5]
  ASSERT_EQ(d.columns.size(), 2u);
  EXPECT_EQ(d.columns[0].first, 1);
  EXPECT_EQ(d.columns[0].last, 5);
  EXPECT_EQ(d.columns[1].first, 3);
  EXPECT_EQ(d.columns[1].last, 2);
  EXPECT_EQ(d.columns[1].max, 7);
  ASSERT_TRUE(d.has_before && d.has_after);
  EXPECT_EQ(d.v_before, 10);
  EXPECT_EQ(d.t_after, 6);
}

TEST(Decimate, SkipsMissingValuesAndAppliesTheValueMap) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<double> t{0, 1, 2, 3};
  const std::vector<float> v{1, nan, nan, 4};
  const Decimated d = decimate(t, v, Range{0, 4}, 4, ValueMap{1000, 2});
  ASSERT_EQ(d.columns.size(), 2u);
  EXPECT_EQ(d.columns[0].min, 1002);
  EXPECT_EQ(d.columns[1].max, 4002);
  EXPECT_EQ(d.columns[1].px, 3);
}

TEST(Decimate, EmptyOrInvalidRangeGivesNothing) {
  const std::vector<double> t{0, 1};
  const std::vector<float> v{1, 2};
  EXPECT_TRUE(decimate(t, v, Range{5, 3}, 100).columns.empty());
  EXPECT_TRUE(decimate(t, v, Range{0, 1}, 0).columns.empty());
  EXPECT_TRUE(decimate({}, std::span<const float>{}, Range{0, 1}, 10).columns.empty());
}

TEST(Decimate, TransformPutsRangeEndsOnThePlotEdges) {
  const Transform T{Rect{100, 50, 400, 200}, Range{10, 20}, Range{-30, 10}};
  EXPECT_FLOAT_EQ(T.x_to_px(10), 100);
  EXPECT_FLOAT_EQ(T.x_to_px(20), 500);
  EXPECT_FLOAT_EQ(T.y_to_px(-30), 250);
  EXPECT_FLOAT_EQ(T.y_to_px(10), 50);
  EXPECT_NEAR(T.px_to_x(T.x_to_px(13.7)), 13.7, 1e-5);  // pixels are floats
  EXPECT_NEAR(T.px_to_y(T.y_to_px(2.5)), 2.5, 1e-6);
  EXPECT_EQ(T.y_row(0), 100);  // 250 - 30/40*200 = 100
}

TEST(StateRuns, HoldUntilTheNextChangeAndIncludeTheRunHeldAtTheLeftEdge) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5};
  const std::vector<std::int16_t> v{0, 0, 5, 5, 5, 6};
  const auto runs = state_runs(t, v, Range{1.5, 4.5});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].value, 0);
  EXPECT_LE(runs[0].t0_s, 1.5);  // covers the left edge
  EXPECT_EQ(runs[0].t1_s, 2);  // held until the sample that changed it
  EXPECT_EQ(runs[1].value, 5);
  EXPECT_EQ(runs[1].t1_s, 5);
  const std::vector<std::int16_t> masked{-1, -1, 3, 3, -1, -1};
  const auto m = state_runs(t, masked, Range{0, 5});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].t0_s, 2);
  EXPECT_EQ(m[0].t1_s, 4);
}

TEST(AllAbove, FindsTheFourFootDwellIntervals) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6};
  const std::vector<float> a{30, 30, 30, 10, 30, 30, 30};
  const std::vector<float> b{30, 10, 30, 30, 30, 30, 30};
  const std::vector<std::span<const float>> ch{a, b};
  const auto iv = all_above(t, ch, 24);
  ASSERT_EQ(iv.size(), 3u);
  EXPECT_EQ(iv[0].t0_s, 0);
  EXPECT_EQ(iv[0].t1_s, 1);
  EXPECT_EQ(iv[1].t0_s, 2);
  EXPECT_EQ(iv[1].t1_s, 3);
  EXPECT_EQ(iv[2].t0_s, 4);
  EXPECT_EQ(iv[2].t1_s, 6);
}

}  // namespace
}  // namespace s2d::plot
