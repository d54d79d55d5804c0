// Wilson score intervals against R's prop.test(k, n, correct = FALSE)$conf.int.
#include <gtest/gtest.h>

#include <stdexcept>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

constexpr double kTol = 1e-12;

struct WilsonCase {
  int k, n;
  double lo, hi;
};

TEST(Wilson, Table8CellsMatchR) {
  const WilsonCase cases[] = {
      {5, 15, 0.1517632444, 0.5828645226},   // prop.test(5, 15, correct=FALSE)$conf.int
      {6, 15, 0.1982449614, 0.6425316988},   // prop.test(6, 15, correct=FALSE)$conf.int
      {9, 15, 0.3574683012, 0.8017550386},   // prop.test(9, 15, correct=FALSE)$conf.int
      {7, 15, 0.2480953537, 0.6988301997},   // prop.test(7, 15, correct=FALSE)$conf.int
      {4, 5, 0.3755346298, 0.9637758914},    // prop.test(4, 5, correct=FALSE)$conf.int
      {1, 15, 0.01186689549, 0.2981652987},  // prop.test(1, 15, correct=FALSE)$conf.int
      {0, 15, 0.0, 0.203883301},             // prop.test(0, 15, correct=FALSE)$conf.int
      {0, 5, 0.0, 0.4344824648},             // prop.test(0, 5, correct=FALSE)$conf.int
  };
  for (const auto& c : cases) {
    const Interval iv = wilson_interval(c.k, c.n);
    EXPECT_NEAR(iv.lo, c.lo, 1e-10) << c.k << "/" << c.n;
    EXPECT_NEAR(iv.hi, c.hi, 1e-10) << c.k << "/" << c.n;
  }
}

TEST(Wilson, OtherLevelsMatchR) {
  // prop.test(3, 10, correct=FALSE, conf.level=0.80)$conf.int
  Interval iv = wilson_interval(3, 10, 0.80);
  EXPECT_NEAR(iv.lo, 0.15379917807596727, kTol);
  EXPECT_NEAR(iv.hi, 0.50262829476024917, kTol);
  // prop.test(3, 10, correct=FALSE, conf.level=0.99)$conf.int
  iv = wilson_interval(3, 10, 0.99);
  EXPECT_NEAR(iv.lo, 0.079566316523065797, kTol);
  EXPECT_NEAR(iv.hi, 0.67997532079889733, kTol);
}

TEST(Wilson, BoundsAreExactAtZeroAndN) {
  // prop.test(15, 15, correct=FALSE)$conf.int  -> 0.79611669896415138 1
  Interval iv = wilson_interval(15, 15);
  EXPECT_NEAR(iv.lo, 0.79611669896415138, kTol);
  EXPECT_EQ(iv.hi, 1.0);
  // prop.test(1, 1, correct=FALSE)$conf.int  -> 0.2065493143772375 1
  iv = wilson_interval(1, 1);
  EXPECT_NEAR(iv.lo, 0.2065493143772375, kTol);
  EXPECT_EQ(iv.hi, 1.0);
  EXPECT_EQ(wilson_interval(0, 15).lo, 0.0);
}

TEST(Wilson, RejectsInvalidInput) {
  EXPECT_THROW(wilson_interval(6, 5), std::invalid_argument);
  EXPECT_THROW(wilson_interval(0, 0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 5), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 5, 1.0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 5, 0.0), std::invalid_argument);
  try {
    wilson_interval(6, 5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("k = 6 exceeds n = 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2d::stats
