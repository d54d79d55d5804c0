// Logistic dose–response P = 1 / (1 + exp(-(alpha + beta x))) by maximum likelihood (Section 4.5),
// fitted by iteratively reweighted least squares on binomial counts, as R's glm(family = binomial).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

double inv_logit(double eta) {
  return eta >= 0.0 ? 1.0 / (1.0 + std::exp(-eta)) : std::exp(eta) / (1.0 + std::exp(eta));
}

// y log(y / mu) with 0 log 0 = 0.
double ylogy(double y, double mu) {
  return y > 0.0 ? y * std::log(y / mu) : 0.0;
}

// Binomial deviance of k of n at probability p.
double cell_deviance(double k, double n, double p) {
  return 2.0 * (ylogy(k, n * p) + ylogy(n - k, n * (1.0 - p)));
}

std::string fmt_double(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void validate_cells(const std::vector<DoseCount>& cells) {
  const char* fn = "fit_logistic";
  if (cells.empty()) detail::bad(fn, "no cells");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const DoseCount& c = cells[i];
    const std::string where = "cell " + std::to_string(i + 1);
    if (!std::isfinite(c.x)) detail::bad(fn, where + ": dose " + fmt_double(c.x) + " is not finite");
    if (c.n <= 0) detail::bad(fn, where + ": n = " + std::to_string(c.n) + " must be positive");
    if (c.k < 0) detail::bad(fn, where + ": k = " + std::to_string(c.k) + " is negative");
    if (c.k > c.n)
      detail::bad(fn, where + ": k = " + std::to_string(c.k) + " exceeds n = " + std::to_string(c.n));
  }
  const auto [lo, hi] = std::minmax_element(cells.begin(), cells.end(),
                                            [](const DoseCount& a, const DoseCount& b) { return a.x < b.x; });
  if (lo->x == hi->x)
    detail::bad(fn, "all cells have the same dose " + fmt_double(lo->x) + "; need two distinct doses");
}

// The MLE of a logistic regression on one covariate exists iff the events and non-events overlap
// in x by more than one point: separated when every event lies at a dose >= every non-event's
// (or <=), ties at one dose included (quasi-complete separation).
void check_separation(const std::vector<DoseCount>& cells) {
  const double inf = std::numeric_limits<double>::infinity();
  double min_event = inf, max_event = -inf, min_non = inf, max_non = -inf;
  std::int64_t events = 0, trials = 0;
  for (const DoseCount& c : cells) {
    events += c.k;
    trials += c.n;
    if (c.k > 0) min_event = std::min(min_event, c.x), max_event = std::max(max_event, c.x);
    if (c.k < c.n) min_non = std::min(min_non, c.x), max_non = std::max(max_non, c.x);
  }
  if (events == 0) {
    throw SeparationError(
        "fit_logistic: no events in " + std::to_string(trials) +
        " trials (all 0): the data are separated and the maximum likelihood fit does not exist");
  }
  if (events == trials) {
    throw SeparationError(
        "fit_logistic: every one of " + std::to_string(trials) +
        " trials is an event (all 1): the data are separated and the maximum likelihood fit does not exist");
  }
  if (min_event >= max_non) {
    throw SeparationError("fit_logistic: the data are separated (every event at dose >= " +
                          fmt_double(min_event) + ", every non-event at dose <= " + fmt_double(max_non) +
                          "): the maximum likelihood fit does not exist (beta -> +inf)");
  }
  if (max_event <= min_non) {
    throw SeparationError("fit_logistic: the data are separated (every event at dose <= " +
                          fmt_double(max_event) + ", every non-event at dose >= " + fmt_double(min_non) +
                          "): the maximum likelihood fit does not exist (beta -> -inf)");
  }
}

}  // namespace

double LogisticFit::predict(double x) const {
  return inv_logit(alpha + beta * x);
}

LogisticFit fit_logistic(const std::vector<DoseCount>& cells) {
  validate_cells(cells);
  check_separation(cells);
  const Eigen::Index m = static_cast<Eigen::Index>(cells.size());
  // Centre and scale the dose so the 2x2 normal equations are well conditioned; transform back.
  double xbar = 0.0, ntot = 0.0, ktot = 0.0;
  for (const DoseCount& c : cells) xbar += c.x * c.n, ntot += c.n, ktot += c.k;
  xbar /= ntot;
  double sx = 0.0;
  for (const DoseCount& c : cells) sx = std::max(sx, std::abs(c.x - xbar));
  Eigen::MatrixXd X(m, 2);
  Eigen::VectorXd k(m), n(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const DoseCount& c = cells[static_cast<std::size_t>(i)];
    X(i, 0) = 1.0;
    X(i, 1) = (c.x - xbar) / sx;
    k(i) = static_cast<double>(c.k);
    n(i) = static_cast<double>(c.n);
  }
  // Start as glm does: mu = (k + 0.5) / (n + 1).
  Eigen::VectorXd eta(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double mu = (k(i) + 0.5) / (n(i) + 1.0);
    eta(i) = std::log(mu / (1.0 - mu));
  }
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Eigen::Matrix2d info = Eigen::Matrix2d::Identity();
  double dev_old = std::numeric_limits<double>::infinity();
  double dev = 0.0;
  int it = 0;
  bool converged = false;
  const int kMaxIter = 100;
  for (it = 1; it <= kMaxIter; ++it) {
    Eigen::VectorXd w(m), z(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double p = inv_logit(eta(i));
      const double v = std::max(p * (1.0 - p), 1e-300);
      w(i) = n(i) * v;
      z(i) = eta(i) + (k(i) - n(i) * p) / (n(i) * v);
    }
    info = X.transpose() * w.asDiagonal() * X;
    const Eigen::Vector2d rhs = X.transpose() * (w.array() * z.array()).matrix();
    const Eigen::LDLT<Eigen::Matrix2d> ldlt(info);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive())
      throw std::domain_error("fit_logistic: the information matrix is singular");
    const Eigen::Vector2d b_new = ldlt.solve(rhs);
    eta = X * b_new;
    dev = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) dev += cell_deviance(k(i), n(i), inv_logit(eta(i)));
    const double step = (b_new - b).cwiseAbs().maxCoeff();
    b = b_new;
    // glm's rule (|dev - dev_old| / (|dev| + 0.1) < 1e-8), tightened, plus a step rule.
    if (std::abs(dev - dev_old) / (std::abs(dev) + 0.1) < 1e-14 ||
        step < 1e-13 * (1.0 + b.cwiseAbs().maxCoeff())) {
      converged = true;
      break;
    }
    dev_old = dev;
  }
  if (!converged || !b.allFinite()) {
    throw std::domain_error("fit_logistic: IRLS did not converge in " + std::to_string(kMaxIter) +
                            " iterations");
  }
  // Information at the estimate, then back to (alpha, beta) on the original dose scale:
  // eta = b0 + b1 (x - xbar) / sx  =>  beta = b1 / sx, alpha = b0 - beta xbar.
  {
    Eigen::VectorXd w(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double p = inv_logit(eta(i));
      w(i) = n(i) * p * (1.0 - p);
    }
    info = X.transpose() * w.asDiagonal() * X;
  }
  const Eigen::Matrix2d cov_s = info.inverse();
  Eigen::Matrix2d T;  // (alpha, beta) = T (b0, b1)
  T << 1.0, -xbar / sx, 0.0, 1.0 / sx;
  const Eigen::Vector2d ab = T * b;
  const Eigen::Matrix2d cov = T * cov_s * T.transpose();

  LogisticFit f;
  f.alpha = ab(0);
  f.beta = ab(1);
  f.se_alpha = std::sqrt(cov(0, 0));
  f.se_beta = std::sqrt(cov(1, 1));
  f.cov_alpha_beta = cov(0, 1);
  f.deviance = dev;
  const double p0 = ktot / ntot;
  f.null_deviance = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) f.null_deviance += cell_deviance(k(i), n(i), p0);
  f.iterations = it;
  f.n_trials = static_cast<std::int64_t>(ntot);
  f.n_events = static_cast<std::int64_t>(ktot);
  f.n_cells = static_cast<int>(m);
  return f;
}

std::vector<DoseCount> group_trials(const std::vector<double>& x, const std::vector<int>& y) {
  const char* fn = "group_trials";
  if (x.size() != y.size())
    detail::bad(fn, std::to_string(x.size()) + " doses but " + std::to_string(y.size()) + " outcomes");
  if (x.empty()) detail::bad(fn, "no trials");
  std::map<double, DoseCount> by_dose;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string where = "trial " + std::to_string(i + 1);
    if (!std::isfinite(x[i])) detail::bad(fn, where + ": dose " + fmt_double(x[i]) + " is not finite");
    if (y[i] != 0 && y[i] != 1)
      detail::bad(fn, where + ": outcome " + std::to_string(y[i]) + " is not 0 or 1");
    DoseCount& c = by_dose[x[i]];
    c.x = x[i];
    c.n += 1;
    c.k += y[i];
  }
  std::vector<DoseCount> out;
  out.reserve(by_dose.size());
  for (const auto& [dose, c] : by_dose) out.push_back(c);
  return out;
}

LogisticFit fit_logistic_trials(const std::vector<double>& x, const std::vector<int>& y) {
  const std::vector<DoseCount> cells = group_trials(x, y);
  LogisticFit f = fit_logistic(cells);
  // The same estimates as on the grouped counts; the deviances are those of the 0/1 model
  // (-2 log-likelihood, its saturated model being perfect), as glm(y ~ x) reports them.
  const double p0 = static_cast<double>(f.n_events) / static_cast<double>(f.n_trials);
  f.deviance = 0.0;
  f.null_deviance = 0.0;
  for (const DoseCount& c : cells) {
    const double p = f.predict(c.x);
    f.deviance -= 2.0 * (c.k * std::log(p) + (c.n - c.k) * std::log1p(-p));
    f.null_deviance -= 2.0 * (c.k * std::log(p0) + (c.n - c.k) * std::log1p(-p0));
  }
  return f;
}

}  // namespace s2d::stats
