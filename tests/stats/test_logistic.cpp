// The logistic dose–response against R's glm(..., family = binomial). R's references were computed
// with control = glm.control(epsilon = 1e-15, maxit = 100) so that they are converged to the last
// digits (the default epsilon = 1e-8 moves the standard errors in the 7th digit).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

// The paper's continuous cells (Table 8): 40/30/20/15 Hz at 0.30 m/s and 10 Hz at 0.35 m/s.
// R: k <- c(5,6,9,7,4); n <- c(15,15,15,15,5); x <- c(0.30/40,0.30/30,0.30/20,0.30/15,0.35/10)
std::vector<DoseCount> table8_continuous() {
  return {{0.30 / 40, 5, 15}, {0.30 / 30, 6, 15}, {0.30 / 20, 9, 15}, {0.30 / 15, 7, 15}, {0.35 / 10, 4, 5}};
}

void expect_rel(double got, double want, double rel) {
  EXPECT_NEAR(got, want, rel * std::abs(want));
}

TEST(Logistic, Table8FitMatchesGlm) {
  // g <- glm(cbind(k, n-k) ~ x, family=binomial, control=glm.control(epsilon=1e-15, maxit=100))
  const LogisticFit f = fit_logistic(table8_continuous());
  expect_rel(f.alpha, -1.0285217432391205, 1e-9);          // coef(g)[1]
  expect_rel(f.beta, 63.604749647082599, 1e-9);            // coef(g)[2]
  expect_rel(f.se_alpha, 0.59355089534313932, 1e-8);       // sqrt(diag(vcov(g)))[1]
  expect_rel(f.se_beta, 36.998380254319031, 1e-8);         // sqrt(diag(vcov(g)))[2]
  expect_rel(f.cov_alpha_beta, -19.83625884337739, 1e-8);  // vcov(g)[1,2]
  expect_rel(f.deviance, 1.4784807741030892, 1e-9);        // g$deviance
  expect_rel(f.null_deviance, 4.7627741502586041, 1e-9);   // g$null.deviance
  EXPECT_EQ(f.n_trials, 65);
  EXPECT_EQ(f.n_events, 31);
  EXPECT_EQ(f.n_cells, 5);
  // -coef(g)[1]/coef(g)[2] -> 0.01617051791 ; 0.30 / that -> 18.55228149
  expect_rel(f.x_star(), 0.01617051791, 1e-9);
  expect_rel(f.critical_rate_hz(0.30), 18.55228149, 1e-9);
  // predict(g, data.frame(x=c(0.30/40, 0.30/15, 0)), type="response")
  expect_rel(f.predict(0.30 / 40), 0.36551968636593174, 1e-9);
  expect_rel(f.predict(0.30 / 15), 0.56059403169972111, 1e-9);
  expect_rel(f.predict(0.0), 0.26337079542713099, 1e-9);
  EXPECT_NEAR(f.predict(f.x_star()), 0.5, 1e-12);
}

TEST(Logistic, PerTrialDataGiveTheSameFitAsGlm) {
  // yy <- rep(rep(c(1,0), 5), times=as.vector(rbind(k, n-k))); xx <- rep(x, times=n)
  // g2 <- glm(yy ~ xx, family=binomial, control=glm.control(epsilon=1e-15, maxit=100))
  std::vector<double> x;
  std::vector<int> y;
  for (const DoseCount& c : table8_continuous()) {
    for (std::int64_t i = 0; i < c.n; ++i) {
      x.push_back(c.x);
      y.push_back(i < c.k ? 1 : 0);
    }
  }
  const LogisticFit f = fit_logistic_trials(x, y);
  expect_rel(f.alpha, -1.0285217432391189, 1e-9);         // coef(g2)[1]
  expect_rel(f.beta, 63.604749647082521, 1e-9);           // coef(g2)[2]
  expect_rel(f.se_alpha, 0.59355089534304184, 1e-8);      // sqrt(diag(vcov(g2)))[1]
  expect_rel(f.se_beta, 36.998380254309481, 1e-8);        // sqrt(diag(vcov(g2)))[2]
  expect_rel(f.deviance, 86.686329358299275, 1e-9);       // g2$deviance (0/1 data: -2 logLik)
  expect_rel(f.null_deviance, 89.970622734454793, 1e-9);  // g2$null.deviance
  EXPECT_EQ(f.n_trials, 65);
  const auto cells = group_trials(x, y);
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(cells.front().k, 5);  // the smallest dose, 0.30/40
  EXPECT_EQ(cells.back().n, 5);   // the largest, 0.35/10
}

TEST(Logistic, HandCasesMatchGlm) {
  // kk <- c(1,3,2,6,8); nn <- rep(10,5); xh <- 1:5
  // g3 <- glm(cbind(kk,nn-kk) ~ xh, family=binomial, control=glm.control(epsilon=1e-15, maxit=100))
  LogisticFit f = fit_logistic({{1, 1, 10}, {2, 3, 10}, {3, 2, 10}, {4, 6, 10}, {5, 8, 10}});
  expect_rel(f.alpha, -3.0754844222412272, 1e-9);     // coef(g3)[1]
  expect_rel(f.beta, 0.8449268619681225, 1e-9);       // coef(g3)[2]
  expect_rel(f.se_alpha, 0.94218583221825025, 1e-8);  // sqrt(diag(vcov(g3)))
  expect_rel(f.se_beta, 0.2669970146070918, 1e-8);
  expect_rel(f.deviance, 2.0148649974857871, 1e-9);  // g3$deviance
  // A decreasing response: kd <- c(9,7,8,3,1)
  // g4 <- glm(cbind(kd,10-kd) ~ xh, family=binomial, control=glm.control(epsilon=1e-15, maxit=100))
  f = fit_logistic({{1, 9, 10}, {2, 7, 10}, {3, 8, 10}, {4, 3, 10}, {5, 1, 10}});
  expect_rel(f.alpha, 3.4763708085411449, 1e-9);     // coef(g4)[1]
  expect_rel(f.beta, -1.038562576062912, 1e-9);      // coef(g4)[2]
  expect_rel(f.se_alpha, 1.0061571895074419, 1e-8);  // sqrt(diag(vcov(g4)))
  expect_rel(f.se_beta, 0.29398147634823601, 1e-8);
}

TEST(Logistic, SensitivityFitWithLegacyBatchMatchesGlm) {
  // The final cells plus the legacy ~50 Hz batch (0/10 at 0.30 m/s):
  // k5 <- c(k,0); n5 <- c(n,10); x5 <- c(x,0.30/50)
  // g5 <- glm(cbind(k5,n5-k5) ~ x5, family=binomial, control=glm.control(epsilon=1e-15, maxit=100))
  auto cells = table8_continuous();
  cells.push_back({0.30 / 50, 0, 10});
  const LogisticFit f = fit_logistic(cells);
  expect_rel(f.alpha, -1.6599990223760586, 1e-9);      // coef(g5)[1]
  expect_rel(f.beta, 95.573135654431979, 1e-9);        // coef(g5)[2]
  expect_rel(f.x_star(), 0.017368887302998938, 1e-9);  // -coef(g5)[1]/coef(g5)[2]
}

TEST(Logistic, SeparationIsAnErrorNotAFit) {
  // All 0 / all 1.
  EXPECT_THROW(fit_logistic({{0.01, 0, 5}, {0.02, 0, 5}}), SeparationError);
  EXPECT_THROW(fit_logistic({{0.01, 5, 5}, {0.02, 5, 5}}), SeparationError);
  // Complete separation, increasing and decreasing.
  EXPECT_THROW(fit_logistic({{0.01, 0, 5}, {0.02, 0, 5}, {0.03, 5, 5}}), SeparationError);
  EXPECT_THROW(fit_logistic({{0.01, 4, 4}, {0.02, 0, 5}}), SeparationError);
  // Quasi-complete: the events and non-events share only one dose.
  EXPECT_THROW(fit_logistic({{0.01, 0, 5}, {0.02, 3, 5}, {0.03, 5, 5}}), SeparationError);
  EXPECT_THROW(fit_logistic({{0.01, 2, 5}, {0.02, 0, 5}}), SeparationError);
  try {
    fit_logistic({{0.01, 0, 5}, {0.02, 0, 5}});
    FAIL();
  } catch (const SeparationError& e) {
    EXPECT_NE(std::string(e.what()).find("all 0"), std::string::npos) << e.what();
  }
  // Per-trial separation too.
  EXPECT_THROW(fit_logistic_trials({1, 2, 3, 4}, {0, 0, 1, 1}), SeparationError);
  // Overlap at two doses is fine.
  EXPECT_NO_THROW(fit_logistic_trials({1, 2, 3, 4}, {0, 1, 0, 1}));
}

TEST(Logistic, RejectsInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(fit_logistic({}), std::invalid_argument);
  EXPECT_THROW(fit_logistic({{0.01, 6, 5}, {0.02, 1, 5}}), std::invalid_argument);   // k > n
  EXPECT_THROW(fit_logistic({{0.01, 0, 0}, {0.02, 1, 5}}), std::invalid_argument);   // n = 0
  EXPECT_THROW(fit_logistic({{0.01, -1, 5}, {0.02, 1, 5}}), std::invalid_argument);  // k < 0
  EXPECT_THROW(fit_logistic({{nan, 1, 5}, {0.02, 1, 5}}), std::invalid_argument);
  EXPECT_THROW(fit_logistic({{inf, 1, 5}, {0.02, 1, 5}}), std::invalid_argument);
  EXPECT_THROW(fit_logistic({{0.02, 1, 5}, {0.02, 3, 5}}), std::invalid_argument);  // one dose
  EXPECT_THROW(fit_logistic_trials({0.01, 0.02}, {0, 2}), std::invalid_argument);   // y not 0/1
  EXPECT_THROW(fit_logistic_trials({0.01, 0.02}, {0}), std::invalid_argument);      // lengths
  try {
    fit_logistic({{0.01, 1, 5}, {0.02, 7, 5}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cell 2: k = 7 exceeds n = 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2d::stats
