// Cochran–Mantel–Haenszel test for 2x2xK tables and the Mantel–Haenszel common odds ratio with the
// Robins–Breslow–Greenland (1986) variance, following R's mantelhaen.test line by line.
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

double chi2_upper(double stat) {
  if (!std::isfinite(stat)) return std::numeric_limits<double>::quiet_NaN();
  const boost::math::chi_squared_distribution<double> chi(1.0);
  return boost::math::cdf(boost::math::complement(chi, stat));
}

}  // namespace

CmhResult cmh_test(const std::vector<Table2x2>& strata, double level) {
  const char* fn = "cmh_test";
  if (strata.empty()) detail::bad(fn, "no strata");
  detail::check_level(fn, level);
  double delta = 0.0, var = 0.0;
  double s_diag = 0.0, s_offd = 0.0;
  double v1 = 0.0, v2 = 0.0, v3 = 0.0;  // the three RBG sums
  for (std::size_t i = 0; i < strata.size(); ++i) {
    const Table2x2& t = strata[i];
    const std::string where = "stratum " + std::to_string(i + 1);
    detail::check_count(fn, (where + " a").c_str(), t.a);
    detail::check_count(fn, (where + " b").c_str(), t.b);
    detail::check_count(fn, (where + " c").c_str(), t.c);
    detail::check_count(fn, (where + " d").c_str(), t.d);
    const double a = t.a, b = t.b, c = t.c, d = t.d;
    const double n = a + b + c + d;
    if (n < 2) detail::bad(fn, where + " holds " + std::to_string(t.total()) + " trials; need at least 2");
    const double r1 = a + b, r2 = c + d, c1 = a + c, c2 = b + d;
    delta += a - r1 * c1 / n;
    var += r1 * r2 * c1 * c2 / (n * n * (n - 1.0));
    s_diag += a * d / n;
    s_offd += b * c / n;
    const double n2 = n * n;
    v1 += (a + d) * a * d / n2;
    v2 += ((a + d) * b * c + (b + c) * a * d) / n2;
    v3 += (b + c) * b * c / n2;
  }
  CmhResult r;
  r.strata = static_cast<int>(strata.size());
  r.level = level;
  r.delta = delta;
  r.variance = var;
  const double yates = std::abs(delta) >= 0.5 ? 0.5 : 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.chi2_cc = var > 0.0 ? std::pow(std::abs(delta) - yates, 2) / var : nan;
  r.chi2 = var > 0.0 ? delta * delta / var : nan;
  r.p_cc = chi2_upper(r.chi2_cc);
  r.p = chi2_upper(r.chi2);
  r.mh_or = s_diag / s_offd;  // +inf when s_offd == 0, NaN when both are 0 (as R)
  r.log_or_se =
      std::sqrt(v1 / (2.0 * s_diag * s_diag) + v2 / (2.0 * s_diag * s_offd) + v3 / (2.0 * s_offd * s_offd));
  if (std::isfinite(r.mh_or) && r.mh_or > 0.0 && std::isfinite(r.log_or_se)) {
    const double z = detail::z_for_level(level);
    r.mh_or_ci = {r.mh_or * std::exp(-z * r.log_or_se), r.mh_or * std::exp(z * r.log_or_se)};
  } else {
    r.mh_or_ci = {nan, nan};
  }
  return r;
}

}  // namespace s2d::stats
