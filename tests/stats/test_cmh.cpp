// Cochran–Mantel–Haenszel and the Mantel–Haenszel odds ratio against R's mantelhaen.test.
// In R the strata are x[, , k] = matrix(c(a, b, c, d), 2, byrow=TRUE); array(c(a, c, b, d, ...))
// fills the same column-major.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

// The Table 8 matched-speed strata: 30, 20, 15 Hz, continuous row first.
// R: x <- array(0, c(2,2,3)); kc <- c(6,9,7); ks <- c(1,0,0)
//    for (s in 1:3) x[,,s] <- matrix(c(kc[s],15-kc[s],ks[s],15-ks[s]),2,byrow=TRUE)
std::vector<Table2x2> table8_strata() {
  return {Table2x2::from_counts(6, 15, 1, 15), Table2x2::from_counts(9, 15, 0, 15),
          Table2x2::from_counts(7, 15, 0, 15)};
}

TEST(Cmh, Table8MatchesR) {
  const CmhResult r = cmh_test(table8_strata());
  EXPECT_EQ(r.strata, 3);
  EXPECT_NEAR(r.chi2_cc, 22.70058708, 1e-8);      // mantelhaen.test(x)$statistic
  EXPECT_NEAR(r.p_cc, 1.893100215e-06, 1e-15);    // mantelhaen.test(x)$p.value
  EXPECT_NEAR(r.chi2, 25.02739726, 1e-8);         // mantelhaen.test(x, correct=FALSE)$statistic
  EXPECT_NEAR(r.p, 5.652144893e-07, 1e-15);       // mantelhaen.test(x, correct=FALSE)$p.value
  EXPECT_NEAR(r.mh_or, 36.0, 1e-10);              // mantelhaen.test(x)$estimate
  EXPECT_NEAR(r.mh_or_ci.lo, 4.841613999, 1e-8);  // mantelhaen.test(x)$conf.int[1]
  EXPECT_NEAR(r.mh_or_ci.hi, 267.6793318, 1e-6);  // mantelhaen.test(x)$conf.int[2]
}

TEST(Cmh, SmallHandCaseMatchesR) {
  // x <- array(c(2,4,3,1, 5,2,5,8), dim=c(2,2,2))  i.e. strata {2,3;4,1} and {5,5;2,8}
  const std::vector<Table2x2> s{{2, 3, 4, 1}, {5, 5, 2, 8}};
  const CmhResult r = cmh_test(s);
  // DELTA = 0.5 exactly here, so R's Yates term makes the corrected statistic 0.
  EXPECT_NEAR(r.delta, 0.5, 1e-14);
  EXPECT_NEAR(r.chi2_cc, 0.0, 1e-14);                      // mantelhaen.test(x)$statistic -> 0
  EXPECT_NEAR(r.p_cc, 1.0, 1e-14);                         // mantelhaen.test(x)$p.value -> 1
  EXPECT_NEAR(r.chi2, 0.13411764705882351, 1e-13);         // mantelhaen.test(x, correct=FALSE)$statistic
  EXPECT_NEAR(r.p, 0.71420035034856344, 1e-13);            // mantelhaen.test(x, correct=FALSE)$p.value
  EXPECT_NEAR(r.mh_or, 1.2941176470588236, 1e-13);         // mantelhaen.test(x)$estimate
  EXPECT_NEAR(r.mh_or_ci.lo, 0.31490266815024809, 1e-12);  // mantelhaen.test(x)$conf.int
  EXPECT_NEAR(r.mh_or_ci.hi, 5.3182797537618969, 1e-12);
  // mantelhaen.test(x, conf.level=0.90)$conf.int -> 0.39523803120890194 4.2372958880161171
  const CmhResult r90 = cmh_test(s, 0.90);
  EXPECT_NEAR(r90.mh_or_ci.lo, 0.39523803120890194, 1e-12);
  EXPECT_NEAR(r90.mh_or_ci.hi, 4.2372958880161171, 1e-12);
}

TEST(Cmh, NoYatesTermWhenDeltaBelowHalf) {
  // y <- array(c(3,3,3,4, 4,4,5,4), dim=c(2,2,2)): DELTA = -0.0045 < 0.5, so R applies no correction
  const std::vector<Table2x2> s{{3, 3, 3, 4}, {4, 5, 4, 4}};
  const CmhResult r = cmh_test(s);
  EXPECT_NEAR(r.delta, -0.0045248868778280382, 1e-14);
  EXPECT_NEAR(r.chi2_cc, 1.0283939571571004e-05, 1e-15);   // mantelhaen.test(y)$statistic
  EXPECT_NEAR(r.chi2, r.chi2_cc, 1e-18);                   // mantelhaen.test(y, correct=FALSE)$statistic
  EXPECT_NEAR(r.p_cc, 0.99744130173207068, 1e-13);         // mantelhaen.test(y)$p.value
  EXPECT_NEAR(r.mh_or, 0.99757869249394671, 1e-13);        // mantelhaen.test(y)$estimate
  EXPECT_NEAR(r.mh_or_ci.lo, 0.23763249394439723, 1e-12);  // mantelhaen.test(y)$conf.int
  EXPECT_NEAR(r.mh_or_ci.hi, 4.1878247843949614, 1e-12);
}

TEST(Cmh, InfiniteOddsRatioWhenNoOffDiagonal) {
  // z <- array(c(3,0,0,2, 4,0,1,5), dim=c(2,2,2)); mantelhaen.test(z)
  //   -> statistic 7.100649350649352, p 0.0077056030628071606, estimate Inf, conf.int NaN NaN
  const CmhResult r = cmh_test({{3, 0, 0, 2}, {4, 1, 0, 5}});
  EXPECT_NEAR(r.chi2_cc, 7.100649350649352, 1e-12);
  EXPECT_NEAR(r.p_cc, 0.0077056030628071606, 1e-14);
  EXPECT_TRUE(std::isinf(r.mh_or));
  EXPECT_TRUE(std::isnan(r.mh_or_ci.lo));
  EXPECT_TRUE(std::isnan(r.mh_or_ci.hi));
}

TEST(Cmh, RejectsInvalidStrata) {
  EXPECT_THROW(cmh_test({}), std::invalid_argument);
  EXPECT_THROW(cmh_test({{1, 0, 0, 0}}),
               std::invalid_argument);  // R: sample size in each stratum must be > 1
  EXPECT_THROW(cmh_test({{1, -1, 2, 3}}), std::invalid_argument);
  EXPECT_THROW(cmh_test(table8_strata(), 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace s2d::stats
