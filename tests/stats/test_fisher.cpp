// Fisher's exact test (two-sided) against R's fisher.test(matrix(c(a, b, c, d), 2, byrow=TRUE))$p.value.
#include <gtest/gtest.h>

#include <stdexcept>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

double fisher(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
  return fisher_exact_p(Table2x2{a, b, c, d});
}

TEST(Fisher, Table8PerRateAndPooledMatchR) {
  // fisher.test(matrix(c(6,9,1,14),2,byrow=TRUE))$p.value      (30 Hz: 6/15 vs 1/15)
  EXPECT_NEAR(fisher(6, 9, 1, 14), 0.08007662835, 1e-10);
  // fisher.test(matrix(c(9,6,0,15),2,byrow=TRUE))$p.value      (20 Hz: 9/15 vs 0/15)
  EXPECT_NEAR(fisher(9, 6, 0, 15), 0.0006996501749, 1e-13);
  // fisher.test(matrix(c(7,8,0,15),2,byrow=TRUE))$p.value      (15 Hz: 7/15 vs 0/15)
  EXPECT_NEAR(fisher(7, 8, 0, 15), 0.00632183908, 1e-12);
  // fisher.test(matrix(c(4,1,0,5),2,byrow=TRUE))$p.value       (10 Hz, 0.35 m/s: 4/5 vs 0/5)
  EXPECT_NEAR(fisher(4, 1, 0, 5), 0.04761904762, 1e-11);
  // fisher.test(matrix(c(22,23,1,44),2,byrow=TRUE))$p.value    (pooled 30/20/15 Hz)
  EXPECT_NEAR(fisher(22, 23, 1, 44), 2.403512019e-07, 1e-16);
  EXPECT_NEAR(fisher_exact_p(Table2x2::from_counts(22, 45, 1, 45)), 2.403512019e-07, 1e-16);
}

TEST(Fisher, ZeroCellsMatchR) {
  // fisher.test(matrix(c(0,5,5,0),2,byrow=TRUE))$p.value  -> 0.0079365079365079395
  EXPECT_NEAR(fisher(0, 5, 5, 0), 0.0079365079365079395, 1e-15);
  // fisher.test(matrix(c(0,15,9,6),2,byrow=TRUE))$p.value -> 0.00069965017491254334
  EXPECT_NEAR(fisher(0, 15, 9, 6), 0.00069965017491254334, 1e-15);
  // fisher.test(matrix(c(0,10,0,7),2,byrow=TRUE))$p.value -> 1   (an empty column)
  EXPECT_NEAR(fisher(0, 10, 0, 7), 1.0, 1e-15);
  // fisher.test(matrix(c(0,0,3,4),2,byrow=TRUE))$p.value  -> 1   (an empty row)
  EXPECT_NEAR(fisher(0, 0, 3, 4), 1.0, 1e-15);
}

TEST(Fisher, TiesInProbabilityUseRsRelativeTolerance) {
  // Symmetric tables: the mirrored table has the same probability up to rounding, and R counts it.
  // fisher.test(matrix(c(2,3,3,2),2,byrow=TRUE))$p.value  -> 0.99999999999999989
  EXPECT_NEAR(fisher(2, 3, 3, 2), 0.99999999999999989, 1e-14);
  // fisher.test(matrix(c(1,2,2,1),2,byrow=TRUE))$p.value  -> 1
  EXPECT_NEAR(fisher(1, 2, 2, 1), 1.0, 1e-14);
  // fisher.test(matrix(c(3,1,1,3),2,byrow=TRUE))$p.value  -> 0.48571428571428582
  EXPECT_NEAR(fisher(3, 1, 1, 3), 0.48571428571428582, 1e-14);
  // fisher.test(matrix(c(10,10,10,10),2,byrow=TRUE))$p.value -> 0.99999999999999989
  EXPECT_NEAR(fisher(10, 10, 10, 10), 0.99999999999999989, 1e-14);
}

TEST(Fisher, LargerTableMatchesR) {
  // fisher.test(matrix(c(12,5,3,20),2,byrow=TRUE))$p.value -> 0.00029998942167433371
  EXPECT_NEAR(fisher(12, 5, 3, 20), 0.00029998942167433371, 1e-15);
}

TEST(Fisher, RejectsInvalidTables) {
  EXPECT_THROW(fisher(-1, 2, 3, 4), std::invalid_argument);
  EXPECT_THROW(fisher(0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(Table2x2::from_counts(6, 5, 0, 5), std::invalid_argument);
  EXPECT_THROW(Table2x2::from_counts(1, 5, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace s2d::stats
