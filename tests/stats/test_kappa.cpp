// Cohen's kappa. R has no kappa in base; the references use its definition on R's table:
//   L <- sort(unique(c(ra, rb))); t <- table(factor(ra, levels=L), factor(rb, levels=L))
//   po <- sum(diag(t))/sum(t); pe <- sum(rowSums(t)*colSums(t))/sum(t)^2; (po-pe)/(1-pe)
// The standard error (Fleiss, Cohen & Everitt 1969) and the 95% interval, by hand on a table t:
//   kap <- function(t){n<-sum(t);p<-t/n;r<-rowSums(p);c<-colSums(p);po<-sum(diag(p));pe<-sum(r*c);
//     k<-(po-pe)/(1-pe);A<-sum(diag(p)*(1-(r+c)*(1-k))^2);
//     B<-(1-k)^2*sum((p*outer(c,r,"+")^2)[row(p)!=col(p)]);C<-(k-pe*(1-k))^2;
//     se<-sqrt((A+B-C)/(n*(1-pe)^2));c(k=k,se=se,lo=k-qnorm(.975)*se,hi=k+qnorm(.975)*se)}
// (R 4.2.2; printed with cat(sprintf("%.17g", kap(t)))). As a check of the formula, the standard deviation of
// kappa over 20000 multinomial resamples of the 100-item table below is 0.0520 (set.seed(1)), against se
// 0.0522.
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

// Expected kappa, se and interval of one table (values from kap(t) above).
void expect_kappa(const KappaResult& k, double kappa, double se, double lo, double hi) {
  EXPECT_NEAR(k.kappa, kappa, 1e-14);
  EXPECT_NEAR(k.se, se, 1e-14);
  EXPECT_NEAR(k.ci.lo, lo, 1e-14);
  EXPECT_NEAR(k.ci.hi, hi, 1e-14);
}

TEST(Kappa, StandardErrorAndIntervalMatchR) {
  // kap(matrix(c(1,0,1, 0,3,1, 1,1,4),3,byrow=TRUE))
  //   0.45454545454545442 0.2233699463097451 0.016748404549708551 0.89234250454120034
  expect_kappa(cohen_kappa({{1, 0, 1}, {0, 3, 1}, {1, 1, 4}}), 0.45454545454545442, 0.2233699463097451,
               0.016748404549708551, 0.89234250454120034);
  // The paper-consistent 2x2: kap(matrix(c(19,0,5,37),2,byrow=TRUE))
  //   0.82174167153711286 0.07515914627027806 0.67443245173859001 0.96905089133563571
  expect_kappa(cohen_kappa({{19, 0}, {5, 37}}), 0.82174167153711286, 0.07515914627027806, 0.67443245173859001,
               0.96905089133563571);
  // 3x3, n = 100: kap(matrix(c(40,3,2, 4,25,1, 1,2,22),3,byrow=TRUE))
  //   0.79844961240310075 0.052188987602855244 0.69616107631189716 0.90073814849430434
  expect_kappa(cohen_kappa({{40, 3, 2}, {4, 25, 1}, {1, 2, 22}}), 0.79844961240310075, 0.052188987602855244,
               0.69616107631189716, 0.90073814849430434);
  // A 90% interval: v <- kap(matrix(c(19,0,5,37),2,byrow=TRUE)); v["k"] -+ qnorm(.95)*v["se"]
  //   0.69811587719586987 0.94536746587835585
  const KappaResult k90 = cohen_kappa({{19, 0}, {5, 37}}, 0.90);
  EXPECT_EQ(k90.level, 0.90);
  EXPECT_NEAR(k90.ci.lo, 0.69811587719586987, 1e-14);
  EXPECT_NEAR(k90.ci.hi, 0.94536746587835585, 1e-14);
}

TEST(Kappa, PerfectAgreementBelowChanceAndSmallNMatchR) {
  // Perfect agreement: kap(matrix(c(3,0,0,0,2,0,0,0,0),3,byrow=TRUE)) -> 1 0 1 1
  expect_kappa(cohen_kappa({{3, 0, 0}, {0, 2, 0}, {0, 0, 0}}), 1.0, 0.0, 1.0, 1.0);
  // Systematic disagreement: kap(matrix(c(0,4,6,0),2,byrow=TRUE))
  //   -0.92307692307692302 0.22917061220162252 -1.3722430693070984 -0.47391077684674754
  // The lower end lies outside kappa's range and is clipped to -1.
  expect_kappa(cohen_kappa({{0, 4}, {6, 0}}), -0.92307692307692302, 0.22917061220162252, -1.0,
               -0.47391077684674754);
  // Below chance, inside the range: kap(matrix(c(1,3,4,2),2,byrow=TRUE))
  //   -0.39999999999999991 0.2839718295887817 -0.95657455861795759 0.15657455861795777
  expect_kappa(cohen_kappa({{1, 3}, {4, 2}}), -0.39999999999999991, 0.2839718295887817, -0.95657455861795759,
               0.15657455861795777);
  // n = 4: kap(matrix(c(2,1,0,1),2,byrow=TRUE))
  //   0.5 0.375 -0.23498649420252016 1.2349864942025202 (the upper end clipped to 1)
  expect_kappa(cohen_kappa({{2, 1}, {0, 1}}), 0.5, 0.375, -0.23498649420252016, 1.0);
}

TEST(Kappa, OverAVocabularyKeepsUnusedOutcomesAsZeroRows) {
  // Rater B never said non_arrival, nobody said fall: the table is the vocabulary's, in its order.
  //   kap(matrix(c(5,1,0,0, 2,6,0,0, 1,0,0,0, 0,0,0,0),4,byrow=TRUE)) gives the same as the 3x3
  //   kap(matrix(c(5,1,0, 2,6,0, 1,0,0),3,byrow=TRUE)):
  //   0.50413223140495877 0.19688637371736956 0.11824202987222104 0.89002243293769645
  std::vector<LabelPair> pairs;
  for (int i = 0; i < 5; ++i) pairs.push_back({"safe", "safe"});
  pairs.push_back({"safe", "overshoot"});
  for (int i = 0; i < 2; ++i) pairs.push_back({"overshoot", "safe"});
  for (int i = 0; i < 6; ++i) pairs.push_back({"overshoot", "overshoot"});
  pairs.push_back({"non_arrival", "safe"});
  const std::vector<std::string> vocabulary{"safe", "overshoot", "non_arrival", "fall"};
  const KappaResult k = cohen_kappa_over(pairs, vocabulary);
  EXPECT_EQ(k.n, 15);
  EXPECT_EQ(k.categories, vocabulary);
  EXPECT_EQ(k.table,
            (std::vector<std::vector<std::int64_t>>{{5, 1, 0, 0}, {2, 6, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}}));
  EXPECT_NEAR(k.po, 0.73333333333333339, 1e-15);
  EXPECT_NEAR(k.pe, 0.46222222222222220, 1e-15);
  expect_kappa(k, 0.50413223140495877, 0.19688637371736956, 0.11824202987222104, 0.89002243293769645);
  const KappaResult same = cohen_kappa({{5, 1, 0}, {2, 6, 0}, {1, 0, 0}});
  EXPECT_NEAR(same.kappa, k.kappa, 1e-15);
  EXPECT_NEAR(same.se, k.se, 1e-15);
}

TEST(Kappa, VocabularyErrorsNameTheLabel) {
  const std::vector<std::string> vocabulary{"safe", "overshoot"};
  try {
    cohen_kappa_over(std::vector<LabelPair>{{"safe", "safe"}, {"overshoot", "fall"}}, vocabulary);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rater B's label 'fall' of item 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cohen_kappa_over(std::vector<LabelPair>{}, vocabulary), std::invalid_argument);
  EXPECT_THROW(cohen_kappa_over(std::vector<LabelPair>{{"safe", "safe"}}, {"safe", "safe"}),
               std::invalid_argument);
  EXPECT_THROW(cohen_kappa_over(std::vector<LabelPair>{{"safe", "overshoot"}}, vocabulary, 1.0),
               std::invalid_argument);
  // Both raters said safe throughout: pe = 1 even though the vocabulary has two outcomes.
  EXPECT_THROW(cohen_kappa_over(std::vector<LabelPair>{{"safe", "safe"}, {"safe", "safe"}}, vocabulary),
               std::domain_error);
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
