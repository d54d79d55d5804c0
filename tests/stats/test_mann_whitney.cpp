// Mann–Whitney U (Wilcoxon rank sum) against R's wilcox.test(x, y)$statistic (W) and $p.value.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

// R: x <- c(0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46); y <- c(1.15, 0.88, 0.90, 0.74, 1.21)
const std::vector<double> kX{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
const std::vector<double> kY{1.15, 0.88, 0.90, 0.74, 1.21};
// R: a <- c(1, 2, 2, 3, 4, 5, 5, 5); b <- c(2, 3, 3, 6, 7, 7)   (ties)
const std::vector<double> kA{1, 2, 2, 3, 4, 5, 5, 5};
const std::vector<double> kB{2, 3, 3, 6, 7, 7};

TEST(MannWhitney, ExactWithoutTiesMatchesR) {
  // wilcox.test(x, y) -> W = 35, p = 0.2544122544122544, "Wilcoxon rank sum exact test"
  MannWhitneyResult r = mann_whitney(kX, kY);
  EXPECT_EQ(r.method, MwMethod::kExact);
  EXPECT_STREQ(r.method_name(), "Wilcoxon rank sum exact test");
  EXPECT_FALSE(r.ties);
  EXPECT_DOUBLE_EQ(r.w, 35.0);
  EXPECT_DOUBLE_EQ(r.u_y, 15.0);
  EXPECT_NEAR(r.p, 0.2544122544122544, 1e-14);
  // wilcox.test(y, x) -> W = 15, p = 0.2544122544122544 (the lower branch)
  r = mann_whitney(kY, kX);
  EXPECT_DOUBLE_EQ(r.w, 15.0);
  EXPECT_NEAR(r.p, 0.2544122544122544, 1e-14);
  // wilcox.test(c(1,2,3), c(4,5,6,7)) -> W = 0, p = 0.057142857142857141
  r = mann_whitney({1, 2, 3}, {4, 5, 6, 7});
  EXPECT_DOUBLE_EQ(r.w, 0.0);
  EXPECT_NEAR(r.p, 0.057142857142857141, 1e-15);
  // wilcox.test(c(10,20,30), c(1,2)) -> W = 6, p = 0.2
  r = mann_whitney({10, 20, 30}, {1, 2});
  EXPECT_DOUBLE_EQ(r.w, 6.0);
  EXPECT_NEAR(r.p, 0.2, 1e-15);
}

TEST(MannWhitney, NormalApproximationOnRequestMatchesR) {
  // wilcox.test(x, y, exact=FALSE) -> W = 35, p = 0.24462360512698336 (with continuity correction)
  MannWhitneyResult r = mann_whitney(kX, kY, {MwExact::kNever, true});
  EXPECT_EQ(r.method, MwMethod::kNormalCorrected);
  EXPECT_NEAR(r.p, 0.24462360512698336, 1e-14);
  // wilcox.test(x, y, exact=FALSE, correct=FALSE) -> p = 0.22067136191984679
  r = mann_whitney(kX, kY, {MwExact::kNever, false});
  EXPECT_EQ(r.method, MwMethod::kNormal);
  EXPECT_STREQ(r.method_name(), "Wilcoxon rank sum test");
  EXPECT_NEAR(r.p, 0.22067136191984679, 1e-14);
}

TEST(MannWhitney, TiesUseTheTieCorrectedNormalApproximation) {
  // wilcox.test(a, b) -> W = 15, p = 0.26555137075942337, "... with continuity correction"
  MannWhitneyResult r = mann_whitney(kA, kB);
  EXPECT_TRUE(r.ties);
  EXPECT_EQ(r.method, MwMethod::kNormalCorrected);
  EXPECT_STREQ(r.method_name(), "Wilcoxon rank sum test with continuity correction");
  EXPECT_DOUBLE_EQ(r.w, 15.0);
  EXPECT_NEAR(r.p, 0.26555137075942337, 1e-14);
  // wilcox.test(a, b, correct=FALSE) -> p = 0.23845477532844717
  r = mann_whitney(kA, kB, {MwExact::kAuto, false});
  EXPECT_NEAR(r.p, 0.23845477532844717, 1e-14);
  // wilcox.test(a, b, exact=TRUE) -> ties: R falls back to the normal approximation, p = 0.26555137075942337
  r = mann_whitney(kA, kB, {MwExact::kAlways, true});
  EXPECT_EQ(r.method, MwMethod::kNormalCorrected);
  EXPECT_NEAR(r.p, 0.26555137075942337, 1e-14);
}

// R: u <- round(seq(0.5, 60.5, by=1) * 1.37 + 0.001*(1:61), 4); v <- seq(0.25, 50.25, by=1) * 1.41
std::vector<double> large_u() {
  std::vector<double> u;
  for (int i = 1; i <= 61; ++i) u.push_back(std::round(((i - 0.5) * 1.37 + 0.001 * i) * 1e4) / 1e4);
  return u;
}
std::vector<double> large_v() {
  std::vector<double> v;
  for (int i = 0; i <= 50; ++i) v.push_back((0.25 + i) * 1.41);
  return v;
}

TEST(MannWhitney, LargeSamplesUseTheNormalApproximation) {
  // 61 and 51 distinct values. wilcox.test(u, v) -> W = 1787, p = 0.17713604027932955
  MannWhitneyResult r = mann_whitney(large_u(), large_v());
  EXPECT_FALSE(r.ties);
  EXPECT_EQ(r.method, MwMethod::kNormalCorrected);
  EXPECT_DOUBLE_EQ(r.w, 1787.0);
  EXPECT_NEAR(r.p, 0.17713604027932955, 1e-13);
  // Forced exact with 60 values: wilcox.test(u[1:60], v[1:30], exact=TRUE) -> W = 1344, p
  // = 9.9857450323766927e-05
  const auto u = large_u();
  const auto v = large_v();
  r = mann_whitney({u.begin(), u.begin() + 60}, {v.begin(), v.begin() + 30}, {MwExact::kAlways, true});
  EXPECT_EQ(r.method, MwMethod::kExact);
  EXPECT_DOUBLE_EQ(r.w, 1344.0);
  EXPECT_NEAR(r.p, 9.9857450323766927e-05, 1e-16);
}

TEST(MannWhitney, PwilcoxMatchesR) {
  // pwilcox(c(0, 3, 10, 24, 25, 49), 10, 5)
  const double q[] = {0, 3, 10, 24, 25, 49};
  const double want[] = {0.000333000333000333, 0.002331002331002331, 0.037629037629037625,
                         0.47652347652347654,  0.52347652347652351,  0.99966699966699968};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(pwilcox(q[i], 10, 5), want[i], 1e-15) << q[i];
  // pwilcox(c(300, 1200), 49, 49) -> 2.6115662252321572e-12 0.49999999999999767
  EXPECT_NEAR(pwilcox(300, 49, 49), 2.6115662252321572e-12, 1e-20);
  EXPECT_NEAR(pwilcox(1200, 49, 49), 0.5, 1e-12);
  // pwilcox(2, 3, 4) -> 0.11428571428571428
  EXPECT_NEAR(pwilcox(2, 3, 4), 0.11428571428571428, 1e-15);
  EXPECT_EQ(pwilcox(-1, 3, 4), 0.0);
  EXPECT_EQ(pwilcox(12, 3, 4), 1.0);
}

TEST(MannWhitney, RejectsInvalidInput) {
  EXPECT_THROW(mann_whitney({}, {1.0}), std::invalid_argument);
  EXPECT_THROW(mann_whitney({1.0}, {}), std::invalid_argument);
  EXPECT_THROW(mann_whitney({1.0, std::numeric_limits<double>::quiet_NaN()}, {2.0}), std::invalid_argument);
  EXPECT_THROW(mann_whitney({1.0, 2.0}, {std::numeric_limits<double>::infinity()}), std::invalid_argument);
  // All tied: R gives p = NaN; here it is an error.
  EXPECT_THROW(mann_whitney({3, 3}, {3, 3, 3}), std::domain_error);
  // The exact distribution of huge samples is refused rather than exhausting memory.
  std::vector<double> big(2000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<double>(i);
  std::vector<double> big2(2000);
  for (std::size_t i = 0; i < big2.size(); ++i) big2[i] = i + 0.5;
  EXPECT_THROW(mann_whitney(big, big2, {MwExact::kAlways, true}), std::invalid_argument);
  EXPECT_NO_THROW(mann_whitney(big, big2));
}

}  // namespace
}  // namespace s2d::stats
