// Cohen's kappa. R has no kappa in base; the references use its definition on R's table:
//   L <- sort(unique(c(ra, rb))); t <- table(factor(ra, levels=L), factor(rb, levels=L))
//   po <- sum(diag(t))/sum(t); pe <- sum(rowSums(t)*colSums(t))/sum(t)^2; (po-pe)/(1-pe)
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {
namespace {

TEST(Kappa, ThreeCategoriesMatchR) {
  // ra <- c("safe","safe","over","over","nonarr","safe","over","safe","nonarr","over","safe","safe")
  // rb <- c("safe","over","over","over","nonarr","safe","safe","safe","safe","over","safe","nonarr")
  const std::vector<std::string> ra{"safe", "safe", "over",   "over", "nonarr", "safe",
                                    "over", "safe", "nonarr", "over", "safe",   "safe"};
  const std::vector<std::string> rb{"safe", "over", "over", "over", "nonarr", "safe",
                                    "safe", "safe", "safe", "over", "safe",   "nonarr"};
  const KappaResult k = cohen_kappa(ra, rb);
  EXPECT_EQ(k.n, 12);
  ASSERT_EQ(k.categories, (std::vector<std::string>{"nonarr", "over", "safe"}));
  // t (rows ra, columns rb):  nonarr 1 0 1 / over 0 3 1 / safe 1 1 4
  EXPECT_EQ(k.table, (std::vector<std::vector<std::int64_t>>{{1, 0, 1}, {0, 3, 1}, {1, 1, 4}}));
  EXPECT_NEAR(k.po, 0.66666666666666663, 1e-15);     // po
  EXPECT_NEAR(k.pe, 0.3888888888888889, 1e-15);      // pe
  EXPECT_NEAR(k.kappa, 0.45454545454545442, 1e-14);  // (po-pe)/(1-pe)
}

TEST(Kappa, FromTableMatchesR) {
  // The paper's Section 7.4 figures are consistent with this table: 61 trials, 56 agreements (92%),
  // all 5 disagreements trace-safe / coder-overshoot, trace criterion 19 overshoots:
  // t2 <- matrix(c(19,0,5,37),2,byrow=TRUE) -> po 0.91803278688524592, pe 0.54017737167428115,
  //   kappa 0.82174167153711286 (the paper: kappa = 0.82, observed agreement 92%)
  KappaResult k = cohen_kappa({{19, 0}, {5, 37}});
  EXPECT_EQ(k.n, 61);
  EXPECT_NEAR(k.po, 0.91803278688524592, 1e-15);
  EXPECT_NEAR(k.pe, 0.54017737167428115, 1e-15);
  EXPECT_NEAR(k.kappa, 0.82174167153711286, 1e-14);
  // Systematic disagreement gives a negative kappa:
  // t3 <- matrix(c(0,4,6,0),2,byrow=TRUE) -> po 0, pe 0.48, kappa -0.92307692307692302
  k = cohen_kappa({{0, 4}, {6, 0}});
  EXPECT_NEAR(k.kappa, -0.92307692307692302, 1e-14);
  // Perfect agreement over two used categories.
  k = cohen_kappa({{3, 0, 0}, {0, 2, 0}, {0, 0, 0}});
  EXPECT_NEAR(k.kappa, 1.0, 1e-15);
}

TEST(Kappa, UndefinedAndInvalidInput) {
  // One category used by both raters throughout: pe = 1, kappa undefined.
  EXPECT_THROW(cohen_kappa({"safe", "safe"}, {"safe", "safe"}), std::domain_error);
  EXPECT_THROW(cohen_kappa({{0, 0}, {0, 4}}), std::domain_error);
  EXPECT_THROW(cohen_kappa({"a"}, {"a", "b"}), std::invalid_argument);
  EXPECT_THROW(cohen_kappa(std::vector<std::string>{}, std::vector<std::string>{}), std::invalid_argument);
  EXPECT_THROW(cohen_kappa({{1, 2}, {3}}), std::invalid_argument);
  EXPECT_THROW(cohen_kappa({{1, -2}, {3, 4}}), std::invalid_argument);
  EXPECT_THROW(cohen_kappa({{0, 0}, {0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace s2d::stats
