// Fisher's exact test for a 2x2 table, two-sided as R's fisher.test.
#include <algorithm>
#include <boost/math/distributions/hypergeometric.hpp>
#include <vector>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

Table2x2 Table2x2::from_counts(std::int64_t k1, std::int64_t n1, std::int64_t k2, std::int64_t n2) {
  detail::check_kn("Table2x2::from_counts (row 1)", k1, n1);
  detail::check_kn("Table2x2::from_counts (row 2)", k2, n2);
  return Table2x2{k1, n1 - k1, k2, n2 - k2};
}

double fisher_exact_p(const Table2x2& t) {
  const char* fn = "fisher_exact_p";
  detail::check_count(fn, "a", t.a);
  detail::check_count(fn, "b", t.b);
  detail::check_count(fn, "c", t.c);
  detail::check_count(fn, "d", t.d);
  const std::int64_t total = t.total();
  if (total <= 0) detail::bad(fn, "the table is empty");
  // Conditional on the margins, a ~ Hypergeometric(col-1 total "defective" items among `total`,
  // row-1 total drawn). R: m = a + c, n = b + d, k = a + b; lo = max(0, k - n), hi = min(k, m).
  const std::int64_t m = t.a + t.c;
  const std::int64_t nn = t.b + t.d;
  const std::int64_t k = t.a + t.b;
  const std::int64_t lo = std::max<std::int64_t>(0, k - nn);
  const std::int64_t hi = std::min(k, m);
  const boost::math::hypergeometric_distribution<double> h(static_cast<unsigned>(m), static_cast<unsigned>(k),
                                                           static_cast<unsigned>(total));
  std::vector<double> d;
  d.reserve(static_cast<std::size_t>(hi - lo + 1));
  double sum = 0.0;
  for (std::int64_t x = lo; x <= hi; ++x) {
    d.push_back(boost::math::pdf(h, static_cast<unsigned>(x)));
    sum += d.back();
  }
  const double observed = d[static_cast<std::size_t>(t.a - lo)];
  const double rel_err = 1.0 + 1e-7;
  double p = 0.0;
  for (double v : d) {
    if (v <= observed * rel_err) p += v;
  }
  return std::min(1.0, p / sum);
}

}  // namespace s2d::stats
