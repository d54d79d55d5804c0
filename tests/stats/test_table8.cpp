// The paper's Table 8 through the whole ablation analysis (Section 6.4 / 4.5), against the paper's
// printed figures (at the paper's rounding) and against R. README.md beside the library says which
// printed figures reproduce and how.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shared/analysis/stats/ablation.hpp"
#include "shared/analysis/stats/ablation_json.hpp"

namespace s2d::stats {
namespace {

std::string table8() {
  return std::string(S2D_TEST_DATA_DIR) + "/table8.csv";
}

// "33% [15, 58]%" as Table 8 prints a cell.
std::string paper_cell(const AblationCellResult& c) {
  auto pct = [](double v) { return std::to_string(static_cast<int>(std::lround(100.0 * v))); };
  return pct(c.rate) + "% [" + pct(c.wilson95.lo) + ", " + pct(c.wilson95.hi) + "]%";
}

class Table8 : public ::testing::Test {
 protected:
  void SetUp() override { r = analyze_ablation(read_ablation_csv(table8())); }
  AblationResult r;
};

TEST_F(Table8, WilsonIntervalsAsPrinted) {
  const char* printed[] = {"33% [15, 58]%", "40% [20, 64]%", "7% [1, 30]%",   "60% [36, 80]%", "0% [0, 20]%",
                           "47% [25, 70]%", "0% [0, 20]%",   "80% [38, 96]%", "0% [0, 43]%"};
  ASSERT_EQ(r.cells.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(paper_cell(r.cells[i]), printed[i]) << "row " << i + 1;
}

TEST_F(Table8, PerRateFisherAsPrinted) {
  ASSERT_EQ(r.fisher_per_rate.size(), 4u);
  // 30 Hz "p ~ 0.08": fisher.test(matrix(c(6,9,1,14),2,byrow=TRUE))$p.value -> 0.08007662835
  EXPECT_EQ(r.fisher_per_rate[0].rate_hz, 30.0);
  EXPECT_NEAR(r.fisher_per_rate[0].fisher_p, 0.08, 0.005);
  // 20 Hz "p ~ 7e-4": fisher.test(matrix(c(9,6,0,15),2,byrow=TRUE))$p.value -> 0.0006996501749
  EXPECT_EQ(r.fisher_per_rate[1].rate_hz, 20.0);
  EXPECT_NEAR(r.fisher_per_rate[1].fisher_p, 7e-4, 0.5e-4);
  // 15 Hz "p ~ 6e-3": fisher.test(matrix(c(7,8,0,15),2,byrow=TRUE))$p.value -> 0.00632183908
  EXPECT_EQ(r.fisher_per_rate[2].rate_hz, 15.0);
  EXPECT_NEAR(r.fisher_per_rate[2].fisher_p, 6e-3, 0.5e-3);
  // 10 Hz at 0.35 m/s "p ~ 0.048": fisher.test(matrix(c(4,1,0,5),2,byrow=TRUE))$p.value -> 0.04761904762
  EXPECT_EQ(r.fisher_per_rate[3].rate_hz, 10.0);
  EXPECT_EQ(r.fisher_per_rate[3].speed_mps, 0.35);
  EXPECT_NEAR(r.fisher_per_rate[3].fisher_p, 0.048, 0.0005);
  EXPECT_NEAR(r.fisher_per_rate[3].fisher_p, 0.04761904762, 1e-11);
}

TEST_F(Table8, PooledAndCmhAsPrinted) {
  ASSERT_TRUE(r.pooled.has_value());
  const AblationPooled& p = *r.pooled;
  EXPECT_EQ(p.speed_mps, 0.30);
  EXPECT_EQ(p.rates_hz, (std::vector<double>{30, 20, 15}));
  EXPECT_EQ(p.continuous_k, 22);
  EXPECT_EQ(p.continuous_n, 45);
  EXPECT_EQ(p.settle_k, 1);
  EXPECT_EQ(p.settle_n, 45);
  // "Fisher exact p ~ 2.4e-7": fisher.test(matrix(c(22,23,1,44),2,byrow=TRUE))$p.value -> 2.403512019e-07
  EXPECT_NEAR(p.fisher_p, 2.4e-7, 0.05e-7);
  EXPECT_NEAR(p.fisher_p, 2.403512019e-07, 1e-15);
  // "chi2(1) = 22.7, p ~ 1.9e-6" is the continuity-corrected statistic (R's default):
  // mantelhaen.test(x) -> 22.70058708, p 1.893100215e-06 ; correct=FALSE -> 25.02739726, 5.652144893e-07
  EXPECT_NEAR(p.cmh.chi2_cc, 22.7, 0.05);
  EXPECT_NEAR(p.cmh.p_cc, 1.9e-6, 0.05e-6);
  EXPECT_NEAR(p.cmh.chi2, 25.02739726, 1e-8);
  EXPECT_NEAR(p.cmh.p, 5.652144893e-07, 1e-15);
  // "OR ~ 36 (95% CI [4.8, 268])": mantelhaen.test(x)$estimate -> 36, $conf.int -> 4.841613999 267.6793318
  EXPECT_NEAR(p.cmh.mh_or, 36.0, 1e-9);
  EXPECT_NEAR(p.cmh.mh_or_ci.lo, 4.8, 0.05);
  EXPECT_NEAR(p.cmh.mh_or_ci.hi, 268.0, 0.5);
}

TEST_F(Table8, FinalLogisticFitAsPrinted) {
  // The paper's n = 65 is 4 x 15 at 0.30 m/s plus the 5 trials of the 10 Hz 0.35 m/s cell.
  EXPECT_EQ(r.logistic.n, 65);
  EXPECT_EQ(r.logistic.cells, 5);
  ASSERT_TRUE(r.logistic.fit.has_value()) << r.logistic.error;
  const LogisticFit& f = *r.logistic.fit;
  // glm(cbind(k, n-k) ~ x, family=binomial) with k <- c(5,6,9,7,4); n <- c(15,15,15,15,5);
  // x <- c(0.30/40,0.30/30,0.30/20,0.30/15,0.35/10) -> -1.028521743, 63.60474965
  EXPECT_NEAR(f.alpha, -1.03, 0.005);  // paper: alpha ~ -1.03
  EXPECT_NEAR(f.beta, 64.0, 0.5);      // paper: beta ~ 64 per m
  EXPECT_NEAR(f.alpha, -1.028521743, 1e-8);
  EXPECT_NEAR(f.beta, 63.60474965, 1e-7);
  EXPECT_NEAR(f.x_star(), 0.016, 0.0005);  // paper: x* ~ 0.016 m; -coef[1]/coef[2] -> 0.01617051791
  // paper: critical loop rate ~ 19 Hz at 0.30 m/s; 0.30 / 0.01617051791 -> 18.55228149
  EXPECT_NEAR(f.critical_rate_hz(0.30), 19.0, 0.5);
  EXPECT_NEAR(f.critical_rate_hz(0.30), 18.55228149, 1e-7);
}

TEST_F(Table8, JsonHasExactlyTheDocumentedKeys) {
  const auto j = ablation_to_json(r);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"cells", "fisher_per_rate", "pooled", "cmh", "logistic"}));
  keys.clear();
  for (const auto& [k, v] : j["cells"][0].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"rate_hz", "speed_mps", "cadence", "overshoot", "n", "rate",
                                            "wilson95"}));
  keys.clear();
  for (const auto& [k, v] : j["cmh"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"chi2_cc", "p_cc", "chi2", "p", "mh_or", "mh_or_ci95"}));
  keys.clear();
  for (const auto& [k, v] : j["pooled"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"continuous", "settle", "fisher_p"}));
  keys.clear();
  for (const auto& [k, v] : j["logistic"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"alpha", "beta", "se_alpha", "se_beta", "x_star",
                                            "critical_rate_hz", "n"}));
  keys.clear();
  for (const auto& [k, v] : j["fisher_per_rate"][0].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"rate_hz", "speed_mps", "p"}));
  EXPECT_EQ(j["pooled"]["continuous"], nlohmann::ordered_json::array({22, 45}));
  EXPECT_EQ(j["pooled"]["settle"], nlohmann::ordered_json::array({1, 45}));
  EXPECT_EQ(j["cells"][2]["cadence"], "settle");
  EXPECT_EQ(j["cells"][0]["wilson95"].size(), 2u);
  EXPECT_EQ(j["logistic"]["n"], 65);
}

TEST_F(Table8, TextTableNamesEveryPart) {
  const std::string t = format_ablation_text(r);
  EXPECT_NE(t.find("33.3%"), std::string::npos) << t;
  EXPECT_NE(t.find("22/45"), std::string::npos) << t;
  EXPECT_NE(t.find("22.70 (continuity-corrected)"), std::string::npos) << t;
  EXPECT_NE(t.find("x* = -alpha/beta = 0.01617"), std::string::npos) << t;
}

}  // namespace
}  // namespace s2d::stats
