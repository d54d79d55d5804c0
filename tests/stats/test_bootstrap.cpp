// Percentile bootstrap of the logistic fit. The resampling cannot match R's random stream, so the
// intervals are compared with R's own bootstrap of the same design (20000 replicates on each side)
// within Monte Carlo error; determinism and the quantile rule are checked exactly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

std::vector<DoseCount> table8_continuous() {
  return {{0.30 / 40, 5, 15}, {0.30 / 30, 6, 15}, {0.30 / 20, 9, 15}, {0.30 / 15, 7, 15}, {0.35 / 10, 4, 5}};
}

TEST(Quantile, Type7MatchesR) {
  // v <- c(3.1, -2, 7.5, 0.25, 4, 4, 9.75, 1); quantile(v, c(0, 0.1, 0.25, 0.5, 0.9, 1), type=7)
  const std::vector<double> v{3.1, -2, 7.5, 0.25, 4, 4, 9.75, 1};
  EXPECT_NEAR(quantile_type7(v, 0.0), -2.0, 1e-14);
  EXPECT_NEAR(quantile_type7(v, 0.1), -0.4249999999999996, 1e-14);
  EXPECT_NEAR(quantile_type7(v, 0.25), 0.8125, 1e-14);
  EXPECT_NEAR(quantile_type7(v, 0.5), 3.55, 1e-14);
  EXPECT_NEAR(quantile_type7(v, 0.9), 8.175, 1e-14);
  EXPECT_NEAR(quantile_type7(v, 1.0), 9.75, 1e-14);
  EXPECT_THROW(quantile_type7({}, 0.5), std::invalid_argument);
}

TEST(Bootstrap, IsDeterministicForASeed) {
  BootstrapOptions o;
  o.replicates = 300;
  o.level = 0.80;
  o.doses = {0.30 / 40};
  const LogisticBootstrap a = bootstrap_logistic(table8_continuous(), o);
  const LogisticBootstrap b = bootstrap_logistic(table8_continuous(), o);
  EXPECT_EQ(a.alpha.lo, b.alpha.lo);
  EXPECT_EQ(a.beta.hi, b.beta.hi);
  EXPECT_EQ(a.prediction[0].lo, b.prediction[0].lo);
  o.seed += 1;
  const LogisticBootstrap c = bootstrap_logistic(table8_continuous(), o);
  EXPECT_NE(a.beta.hi, c.beta.hi);
  EXPECT_EQ(a.replicates, 300);
  EXPECT_EQ(a.seed, 20260610u);
}

// R, the same resampling (a cell's n trials drawn with replacement = rbinom(n, k/n)), separated
// replicates excluded by the same rule (none occurred):
//   set.seed(1); B <- 20000; for (b in 1:B) { kb <- rbinom(5, n, k/n); g <- glm.fit(cbind(1,x),
//     cbind(kb,n-kb), family=binomial()); a <- g$coefficients; res[b,] <- c(a, -a[1]/a[2],
//     plogis(a[1]+a[2]*0.30/40), plogis(a[1]+a[2]*0.30/15)) }
//   apply(res, 2, quantile, c(0.10, 0.90), type=7)     (and c(0.025, 0.975))
// 80%: alpha [-1.899862996, -0.336027778], beta [21.22440118, 120.10843342],
//      x* [0.01047482024, 0.02329190691], P(40 Hz) [0.257100710, 0.469884557],
//      P(15 Hz) [0.4637720336, 0.6733511537]
// 95%: alpha [-2.40728373122, 0.04216729166], beta [-0.8615891019, 154.2880824559],
//      P(40 Hz) [0.2061310525, 0.5298355529], P(15 Hz) [0.4120360508, 0.7327080485]
TEST(Bootstrap, AgreesWithRsBootstrapWithinMonteCarloError) {
  BootstrapOptions o;
  o.replicates = 20000;
  o.level = 0.80;
  o.doses = {0.30 / 40, 0.30 / 15};
  const LogisticBootstrap b = bootstrap_logistic(table8_continuous(), o);
  EXPECT_EQ(b.excluded, 0);
  EXPECT_NEAR(b.alpha.lo, -1.899862996, 0.06);
  EXPECT_NEAR(b.alpha.hi, -0.336027778, 0.06);
  EXPECT_NEAR(b.beta.lo, 21.22440118, 3.0);
  EXPECT_NEAR(b.beta.hi, 120.10843342, 3.0);
  EXPECT_NEAR(b.x_star.lo, 0.01047482024, 0.0006);
  EXPECT_NEAR(b.x_star.hi, 0.02329190691, 0.0006);
  EXPECT_NEAR(b.prediction[0].lo, 0.257100710, 0.01);
  EXPECT_NEAR(b.prediction[0].hi, 0.469884557, 0.01);
  EXPECT_NEAR(b.prediction[1].lo, 0.4637720336, 0.01);
  EXPECT_NEAR(b.prediction[1].hi, 0.6733511537, 0.01);
  // The point estimates are the fit's own, and inside their intervals.
  EXPECT_NEAR(b.predicted[0], 0.36551968636593174, 1e-9);
  EXPECT_GT(b.prediction[0].hi, b.predicted[0]);
  EXPECT_LT(b.prediction[0].lo, b.predicted[0]);
  // The critical rate interval is the x* interval mapped through f* = v / x*.
  EXPECT_DOUBLE_EQ(b.critical_rate_hz.lo, 0.30 / b.x_star.hi);
  EXPECT_DOUBLE_EQ(b.critical_rate_hz.hi, 0.30 / b.x_star.lo);
  // In R, mean(res[,2] <= 0) is 0.0264: a few replicates have no increasing dose-response.
  EXPECT_NEAR(static_cast<double>(b.beta_nonpositive) / b.replicates, 0.0264, 0.006);
  o.level = 0.95;
  const LogisticBootstrap w = bootstrap_logistic(table8_continuous(), o);
  EXPECT_NEAR(w.alpha.lo, -2.40728373122, 0.08);
  EXPECT_NEAR(w.alpha.hi, 0.04216729166, 0.08);
  EXPECT_NEAR(w.beta.lo, -0.8615891019, 4.0);
  EXPECT_NEAR(w.beta.hi, 154.2880824559, 4.0);
  EXPECT_NEAR(w.prediction[0].lo, 0.2061310525, 0.012);
  EXPECT_NEAR(w.prediction[0].hi, 0.5298355529, 0.012);
  EXPECT_NEAR(w.prediction[1].lo, 0.4120360508, 0.012);
  EXPECT_NEAR(w.prediction[1].hi, 0.7327080485, 0.012);
  EXPECT_LT(w.beta.lo, b.beta.lo);  // wider at the higher level
  EXPECT_GT(w.beta.hi, b.beta.hi);
}

TEST(Bootstrap, SeparatedReplicatesAreExcludedAndCounted) {
  // Two 3-trial cells: many resamples are separated (e.g. 0/3 then 3/3), which have no MLE.
  BootstrapOptions o;
  o.replicates = 500;
  const LogisticBootstrap b = bootstrap_logistic({{0.01, 1, 3}, {0.02, 2, 3}}, o);
  EXPECT_GT(b.excluded, 0);
  EXPECT_LT(b.excluded, b.replicates);
  // With two doses the MLE exists iff both resampled cells are mixed (0 < k < 3); a cell stays
  // mixed with probability 1 - (2/3)^3 - (1/3)^3 = 2/3, so 1 - 4/9 = 5/9 of replicates are excluded.
  EXPECT_NEAR(static_cast<double>(b.excluded) / b.replicates, 5.0 / 9.0, 0.08);
}

TEST(Bootstrap, PerTrialDataResampleWithinDoses) {
  std::vector<double> x;
  std::vector<int> y;
  for (const DoseCount& c : table8_continuous()) {
    for (std::int64_t i = 0; i < c.n; ++i) {
      x.push_back(c.x);
      y.push_back(i < c.k ? 1 : 0);
    }
  }
  BootstrapOptions o;
  o.replicates = 200;
  const LogisticBootstrap a = bootstrap_logistic_trials(x, y, o);
  // The cells come out in increasing dose, the order of table8_continuous(), so the streams match.
  const LogisticBootstrap b = bootstrap_logistic(table8_continuous(), o);
  EXPECT_EQ(a.beta.lo, b.beta.lo);
  EXPECT_EQ(a.x_star.hi, b.x_star.hi);
}

TEST(Bootstrap, RejectsInvalidOptions) {
  BootstrapOptions o;
  o.replicates = 0;
  EXPECT_THROW(bootstrap_logistic(table8_continuous(), o), std::invalid_argument);
  o.replicates = 10;
  o.level = 1.0;
  EXPECT_THROW(bootstrap_logistic(table8_continuous(), o), std::invalid_argument);
  o.level = 0.8;
  o.speed_mps = 0.0;
  EXPECT_THROW(bootstrap_logistic(table8_continuous(), o), std::invalid_argument);
  o.speed_mps = 0.3;
  EXPECT_THROW(bootstrap_logistic({{0.01, 0, 5}, {0.02, 0, 5}}, o), SeparationError);
}

}  // namespace
}  // namespace s2d::stats
