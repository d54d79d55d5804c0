// Mann–Whitney U / Wilcoxon rank-sum test, two-sided, as R's wilcox.test(x, y) (Section 5.4: the
// corridor comparisons of exit-heading error and traversal time).
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

// Number of arrangements of m x-values and n y-values giving each W = 0..m n (no ties):
// the coefficients of the Gaussian binomial [m + n choose m]_q, built with additions only from
// c(m, n; w) = c(m - 1, n; w - n) + c(m, n - 1; w).
// Symmetric in (m, n); the inner dimension is the smaller one, so memory is (min + 1) (m n + 1).
constexpr double kMaxExactCells = 3e7;

std::vector<double> wilcox_counts(int m, int n) {
  if (n > m) std::swap(m, n);
  const int top = m * n;
  // layer[j][w] = c(i, j; w) for the current i.
  std::vector<std::vector<double>> prev(static_cast<std::size_t>(n + 1), std::vector<double>(top + 1, 0.0));
  for (int j = 0; j <= n; ++j) prev[static_cast<std::size_t>(j)][0] = 1.0;  // i = 0: only w = 0
  for (int i = 1; i <= m; ++i) {
    std::vector<std::vector<double>> cur(static_cast<std::size_t>(n + 1), std::vector<double>(top + 1, 0.0));
    cur[0][0] = 1.0;  // j = 0: only w = 0
    for (int j = 1; j <= n; ++j) {
      auto& c = cur[static_cast<std::size_t>(j)];
      const auto& left = cur[static_cast<std::size_t>(j - 1)];
      const auto& down = prev[static_cast<std::size_t>(j)];
      for (int w = 0; w <= i * j; ++w) {
        double v = left[static_cast<std::size_t>(w)];
        if (w >= j) v += down[static_cast<std::size_t>(w - j)];
        c[static_cast<std::size_t>(w)] = v;
      }
    }
    prev.swap(cur);
  }
  return prev[static_cast<std::size_t>(n)];
}

// Average ranks (1-based), as R's rank(ties.method = "average"); `ties` gets the tie-group sizes.
std::vector<double> average_ranks(const std::vector<double>& v, std::vector<int>& ties) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    const double avg = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t t = i; t <= j; ++t) r[idx[t]] = avg;
    ties.push_back(static_cast<int>(j - i + 1));
    i = j + 1;
  }
  return r;
}

void check_exact_size(int m, int n) {
  if (m < 1 || n < 1) detail::bad("pwilcox", "sample sizes must be positive");
  const double cells = (static_cast<double>(std::min(m, n)) + 1.0) * (static_cast<double>(m) * n + 1.0);
  if (cells > kMaxExactCells) {
    detail::bad("mann_whitney", "the exact distribution for samples of " + std::to_string(m) + " and " +
                                    std::to_string(n) + " is too large; use the normal approximation");
  }
}

// P(W <= q) (upper = false) or P(W >= q) (upper = true), summed directly so a small tail keeps
// its relative precision.
double wilcox_tail(double q, int m, int n, bool upper) {
  check_exact_size(m, n);
  const std::vector<double> c = wilcox_counts(m, n);
  double total = 0.0, tail = 0.0;
  for (std::size_t w = 0; w < c.size(); ++w) {
    total += c[w];
    const double wd = static_cast<double>(w);
    if (upper ? wd >= q : wd <= q) tail += c[w];
  }
  return tail / total;
}

}  // namespace

double pwilcox(double q, int m, int n) {
  if (m < 1 || n < 1) detail::bad("pwilcox", "sample sizes must be positive");
  if (std::isnan(q)) detail::bad("pwilcox", "q is NaN");
  const double qf = std::floor(q + 1e-7);  // R: q <- floor(q + 1e-7)
  if (qf < 0) return 0.0;
  if (qf >= static_cast<double>(m) * n) return 1.0;
  return wilcox_tail(qf, m, n, false);
}

const char* MannWhitneyResult::method_name() const {
  switch (method) {
    case MwMethod::kExact:
      return "Wilcoxon rank sum exact test";
    case MwMethod::kNormal:
      return "Wilcoxon rank sum test";
    case MwMethod::kNormalCorrected:
      return "Wilcoxon rank sum test with continuity correction";
  }
  return "?";
}

MannWhitneyResult mann_whitney(const std::vector<double>& x, const std::vector<double>& y,
                               const MannWhitneyOptions& opt) {
  const char* fn = "mann_whitney";
  if (x.empty()) detail::bad(fn, "the first sample is empty");
  if (y.empty()) detail::bad(fn, "the second sample is empty");
  for (double v : x) {
    if (!std::isfinite(v)) detail::bad(fn, "the first sample holds a non-finite value");
  }
  for (double v : y) {
    if (!std::isfinite(v)) detail::bad(fn, "the second sample holds a non-finite value");
  }
  std::vector<double> all = x;
  all.insert(all.end(), y.begin(), y.end());
  std::vector<int> ties;
  const std::vector<double> r = average_ranks(all, ties);

  MannWhitneyResult res;
  res.nx = static_cast<int>(x.size());
  res.ny = static_cast<int>(y.size());
  const double nx = res.nx, ny = res.ny;
  double rank_sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) rank_sum += r[i];
  res.w = rank_sum - nx * (nx + 1.0) / 2.0;
  res.u_y = nx * ny - res.w;
  res.ties = ties.size() != all.size();

  const bool want_exact =
      opt.exact == MwExact::kAlways || (opt.exact == MwExact::kAuto && res.nx < 50 && res.ny < 50);
  if (want_exact && !res.ties) {
    res.method = MwMethod::kExact;
    // R: if W > nx ny / 2, P(W >= w) (= pwilcox(w - 1, lower.tail = FALSE)), else P(W <= w).
    const bool upper = res.w > nx * ny / 2.0;
    const double p = wilcox_tail(res.w, res.nx, res.ny, upper);
    res.p = std::min(2.0 * p, 1.0);
    return res;
  }
  double tie_sum = 0.0;
  for (int t : ties) tie_sum += static_cast<double>(t) * t * t - t;
  const double n = nx + ny;
  const double sigma = std::sqrt((nx * ny / 12.0) * ((n + 1.0) - tie_sum / (n * (n - 1.0))));
  if (!(sigma > 0.0))
    throw std::domain_error("mann_whitney: all observations are tied; the test is undefined");
  double z = res.w - nx * ny / 2.0;
  double correction = 0.0;
  if (opt.correct) correction = z > 0.0 ? 0.5 : (z < 0.0 ? -0.5 : 0.0);  // sign(z) * 0.5
  res.method = opt.correct ? MwMethod::kNormalCorrected : MwMethod::kNormal;
  z = (z - correction) / sigma;
  res.z = z;
  const boost::math::normal_distribution<double> norm(0.0, 1.0);
  const double lower = boost::math::cdf(norm, z);
  const double upper = boost::math::cdf(boost::math::complement(norm, z));
  res.p = std::min(1.0, 2.0 * std::min(lower, upper));
  return res;
}

}  // namespace s2d::stats
