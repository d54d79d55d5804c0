// The paper's statistics (Sections 5.4, 6.4, 4.5, 7.4): Wilson intervals, Fisher's exact test,
// Cochran–Mantel–Haenszel with the Mantel–Haenszel common odds ratio, the logistic dose–response in
// x = v/f with a percentile bootstrap, Mann–Whitney U and Cohen's kappa.
//
// Every function reproduces the corresponding R function (named beside it) and is tested against
// values R computed. Plain structs in, plain structs out; Boost.Math and Eigen stay in the .cpp files.
//
// Errors: invalid input (k > n, negative counts, n = 0, non-finite doses, ...) throws
// std::invalid_argument naming the function and the value; a well-formed input on which the
// statistic is undefined (separated logistic data, all observations tied, ...) throws
// std::domain_error (SeparationError for the logistic fit).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace s2d::stats {

// A two-sided interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// ---------------------------------------------------------------- binomial.cpp

// Wilson score interval for k successes in n trials, the interval of
// R's prop.test(k, n, correct = FALSE)$conf.int. `level` in (0, 1). Exactly [0, ..] for k = 0
// and [.., 1] for k = n.
Interval wilson_interval(std::int64_t k, std::int64_t n, double level = 0.95);

// ---------------------------------------------------------------- fisher.cpp

// A 2x2 table. Rows are the two groups (e.g. continuous, settle), columns the outcome
// (event, no event):      event  no-event
//                 row 1     a       b
//                 row 2     c       d
// As an R matrix: matrix(c(a, b, c, d), 2, byrow = TRUE).
struct Table2x2 {
  std::int64_t a = 0, b = 0, c = 0, d = 0;

  // Row 1 has k1 events of n1, row 2 has k2 of n2.
  static Table2x2 from_counts(std::int64_t k1, std::int64_t n1, std::int64_t k2, std::int64_t n2);
  std::int64_t total() const { return a + b + c + d; }
};

// Two-sided p of Fisher's exact test: the sum of the hypergeometric probabilities of all tables
// with the observed margins whose probability is <= that of the observed table, with R's relative
// tolerance 1 + 1e-7 (R's fisher.test(m)$p.value). All cells >= 0; an empty table throws.
double fisher_exact_p(const Table2x2& t);

// ---------------------------------------------------------------- cmh.cpp

// Cochran–Mantel–Haenszel test of a 2x2xK table and the Mantel–Haenszel common odds ratio with the
// Robins–Breslow–Greenland variance of log(OR): R's mantelhaen.test(x, correct = TRUE / FALSE)
// where x[, , k] is the k-th Table2x2 as an R matrix. Each stratum must hold at least 2 trials.
// Undefined quantities: chi2 and p are NaN when the variance is 0; mh_or is +inf when every
// stratum's b*c is 0 (NaN when a*d is 0 too), as R gives them; the CI is [NaN, NaN] whenever mh_or
// is 0, infinite or NaN (R then gives [NaN, NaN] or a half-defined interval).
struct CmhResult {
  int strata = 0;
  double delta = 0.0;     // sum(a) - sum(E[a]) over strata
  double variance = 0.0;  // sum of the hypergeometric variances of a
  double chi2_cc = 0.0;   // with continuity correction (R's default, correct = TRUE)
  double p_cc = 0.0;
  double chi2 = 0.0;  // without continuity correction (correct = FALSE)
  double p = 0.0;
  double mh_or = 0.0;      // sum(a d / n) / sum(b c / n)
  double log_or_se = 0.0;  // Robins–Breslow–Greenland standard error of log(mh_or)
  Interval mh_or_ci;       // mh_or * exp(-/+ z se), z for `level`
  double level = 0.95;
};
CmhResult cmh_test(const std::vector<Table2x2>& strata, double level = 0.95);

// ---------------------------------------------------------------- logistic.cpp

// The outcome of trials at one dose: k events in n trials (one protocol cell).
struct DoseCount {
  double x = 0.0;  // dose, here x = v/f in m per control period
  std::int64_t k = 0;
  std::int64_t n = 0;
};

// The data are (quasi-)completely separated — all 0, all 1, or every event at doses >= every
// non-event (or the reverse) — so the maximum likelihood estimate does not exist.
struct SeparationError : std::domain_error {
  using std::domain_error::domain_error;
};

// P(event | x) = 1 / (1 + exp(-(alpha + beta x))) by maximum likelihood (IRLS, Newton on the
// binomial log-likelihood). Matches R's glm(cbind(k, n - k) ~ x, family = binomial).
struct LogisticFit {
  double alpha = 0.0;
  double beta = 0.0;
  double se_alpha = 0.0;  // from the inverse Fisher information at the estimate
  double se_beta = 0.0;
  double cov_alpha_beta = 0.0;
  double deviance = 0.0;       // residual deviance, as R's glm()$deviance
  double null_deviance = 0.0;  // as R's glm()$null.deviance
  int iterations = 0;
  std::int64_t n_trials = 0;
  std::int64_t n_events = 0;
  int n_cells = 0;

  // The 50% dose x* = -alpha / beta (m per control period).
  double x_star() const { return -alpha / beta; }
  // The loop rate at which speed v puts the dose at x*: f* = v / x* (Hz).
  double critical_rate_hz(double speed_mps) const { return speed_mps / x_star(); }
  // P(event) at dose x.
  double predict(double x) const;
};

// Fit on cells (k of n at dose x; cells with equal x are allowed). Throws std::invalid_argument on
// bad input (no cells, n <= 0, k < 0, k > n, non-finite x, fewer than two distinct doses) and
// SeparationError on separated data; std::domain_error if IRLS does not converge.
LogisticFit fit_logistic(const std::vector<DoseCount>& cells);
// The same fit on per-trial data: dose x[i], outcome y[i] in {0, 1}.
LogisticFit fit_logistic_trials(const std::vector<double>& x, const std::vector<int>& y);
// Groups per-trial data into one DoseCount per distinct dose, in increasing dose.
std::vector<DoseCount> group_trials(const std::vector<double>& x, const std::vector<int>& y);

// ---------------------------------------------------------------- bootstrap.cpp

struct BootstrapOptions {
  int replicates = 2000;
  double level = 0.95;  // e.g. 0.80, the paper's pre-specified interval
  std::uint64_t seed = 20260610;
  double speed_mps = 0.30;    // for the critical-rate interval
  std::vector<double> doses;  // doses at which to predict P(event)
};

// Percentile bootstrap: each replicate resamples the n trials of every cell with replacement
// (within the cell, so every cell keeps its n and its dose), refits, and records alpha, beta, x*
// and the predictions. Intervals are the (1-level)/2 and (1+level)/2 quantiles of the replicates
// (R's quantile(type = 7)). The critical-rate interval is the x* interval mapped through
// f* = v / x* end for end (percentile intervals respect monotone maps); an end whose x* is <= 0
// maps to +inf. Replicates whose resample is separated (or does not converge) have no MLE: they
// are excluded and counted in `excluded`; replicates with beta <= 0 (no increasing dose–response,
// so x* is not a threshold) are kept and counted in `beta_nonpositive`. The generator is
// std::mt19937_64 with `seed` and a portable bounded draw, so results are the same everywhere.
struct LogisticBootstrap {
  LogisticFit fit;  // the fit to the data themselves
  int replicates = 0;
  int excluded = 0;
  int beta_nonpositive = 0;
  double level = 0.0;
  std::uint64_t seed = 0;
  double speed_mps = 0.0;
  Interval alpha, beta, x_star, critical_rate_hz;
  std::vector<double> doses;
  std::vector<double> predicted;     // fit.predict(dose)
  std::vector<Interval> prediction;  // bootstrap interval of P(event) at each dose
};
LogisticBootstrap bootstrap_logistic(const std::vector<DoseCount>& cells, const BootstrapOptions& opt);
// Per-trial data; the resampling cells are the distinct doses.
LogisticBootstrap bootstrap_logistic_trials(const std::vector<double>& x, const std::vector<int>& y,
                                            const BootstrapOptions& opt);

// Sample quantile, R's quantile(v, prob, type = 7). `v` need not be sorted; must be non-empty.
double quantile_type7(std::vector<double> v, double prob);

// ---------------------------------------------------------------- mann_whitney.cpp

enum class MwExact {
  kAuto,    // exact when both samples have < 50 values and there are no ties (R's exact = NULL)
  kAlways,  // exact unless there are ties (R's exact = TRUE)
  kNever,   // normal approximation (R's exact = FALSE)
};
enum class MwMethod { kExact, kNormal, kNormalCorrected };

struct MannWhitneyOptions {
  MwExact exact = MwExact::kAuto;
  bool correct = true;  // continuity correction of the normal approximation (R's default)
};

// Two-sided Wilcoxon rank-sum / Mann–Whitney test of x against y: R's wilcox.test(x, y, ...).
// `w` is R's W statistic: the rank sum of x minus nx (nx + 1) / 2, i.e. U for the first sample,
// the number of pairs (x_i, y_j) with x_i > y_j plus half the tied pairs. `u_y` = nx ny - w.
struct MannWhitneyResult {
  double w = 0.0;
  double u_y = 0.0;
  double p = 0.0;
  MwMethod method = MwMethod::kExact;
  bool ties = false;
  double z = 0.0;  // the normal approximation's z (0 for the exact test)
  int nx = 0, ny = 0;
  const char* method_name() const;  // R's METHOD string
};
// Both samples non-empty and finite. All values tied (no variance) throws std::domain_error.
MannWhitneyResult mann_whitney(const std::vector<double>& x, const std::vector<double>& y,
                               const MannWhitneyOptions& opt = {});
// P(W <= q) under H0 for sample sizes m, n without ties: R's pwilcox(q, m, n).
double pwilcox(double q, int m, int n);

// ---------------------------------------------------------------- kappa.cpp

// Cohen's kappa for two raters over any set of categories: observed agreement po, agreement
// expected from the raters' marginals pe, kappa = (po - pe) / (1 - pe), with its large-sample
// standard error under the alternative (Fleiss, Cohen & Everitt 1969, Psychol. Bull. 72:323):
//   var = [sum_i p_ii (1 - (p_i. + p_.i)(1 - k))^2 + (1 - k)^2 sum_{i!=j} p_ij (p_.i + p_j.)^2
//          - (k - pe (1 - k))^2] / (n (1 - pe)^2)
// and the Wald interval kappa -+ z se, clipped to kappa's range [-1, 1]. With perfect agreement se is
// 0 and the interval collapses to [1, 1]: the large-sample interval says nothing there.
struct KappaResult {
  std::int64_t n = 0;
  std::vector<std::string> categories;           // rows = rater A, columns = rater B
  std::vector<std::vector<std::int64_t>> table;  // table[i][j]: A said categories[i], B categories[j]
  double po = 0.0;
  double pe = 0.0;
  double kappa = 0.0;
  double se = 0.0;      // Fleiss-Cohen-Everitt large-sample SE of kappa (non-null)
  double level = 0.95;  // of `ci`
  Interval ci;          // kappa -+ qnorm(1 - (1 - level)/2) se, clipped to [-1, 1]
};
// Labels of the same items by two raters (same length, non-empty), over the sorted union of the
// categories they used. Throws std::domain_error when pe = 1 (both raters used one and the same
// category throughout), where kappa is undefined.
KappaResult cohen_kappa(const std::vector<std::string>& rater_a, const std::vector<std::string>& rater_b);
// From a square agreement table (non-negative, non-empty total); categories are named "0", "1", ...
KappaResult cohen_kappa(const std::vector<std::vector<std::int64_t>>& table, double level = 0.95);

// One item's labels by the two raters.
struct LabelPair {
  std::string a;
  std::string b;
};
// Over a given vocabulary (e.g. a trial kind's outcomes), in its order: categories no rater used stay
// as zero rows and columns (they change neither po nor pe). A label outside the vocabulary, a category
// listed twice, no pairs or a level outside (0, 1) throws std::invalid_argument; pe = 1 throws
// std::domain_error.
KappaResult cohen_kappa_over(const std::vector<LabelPair>& pairs, const std::vector<std::string>& categories,
                             double level = 0.95);

}  // namespace s2d::stats
