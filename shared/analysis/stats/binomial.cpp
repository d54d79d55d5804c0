// Wilson score interval (Section 5.4: every reported rate carries one).
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

double detail::z_for_level(double level) {
  const boost::math::normal_distribution<double> norm(0.0, 1.0);
  return boost::math::quantile(boost::math::complement(norm, (1.0 - level) / 2.0));
}

Interval wilson_interval(std::int64_t k, std::int64_t n, double level) {
  detail::check_kn("wilson_interval", k, n);
  detail::check_level("wilson_interval", level);
  const double z = detail::z_for_level(level);
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double center = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  Interval iv{std::max(0.0, center - half), std::min(1.0, center + half)};
  if (k == 0) iv.lo = 0.0;
  if (k == n) iv.hi = 1.0;
  return iv;
}

}  // namespace s2d::stats
