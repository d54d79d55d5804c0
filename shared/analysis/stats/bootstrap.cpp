// Percentile bootstrap of the logistic dose–response (Section 4.5: the pre-specified 80% intervals),
// resampling trials within each cell with a fixed seed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

// Uniform integer in [0, bound) from mt19937_64 by rejection: unlike std::uniform_int_distribution
// (whose algorithm is up to the library), the same on every platform.
std::uint64_t draw_below(std::mt19937_64& rng, std::uint64_t bound) {
  const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % bound;
  }
}

}  // namespace

double quantile_type7(std::vector<double> v, double prob) {
  if (v.empty()) detail::bad("quantile_type7", "no values");
  if (!(prob >= 0.0 && prob <= 1.0)) detail::bad("quantile_type7", "probability must be in [0, 1]");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * prob;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

LogisticBootstrap bootstrap_logistic(const std::vector<DoseCount>& cells, const BootstrapOptions& opt) {
  const char* fn = "bootstrap_logistic";
  if (opt.replicates < 1) detail::bad(fn, "replicates = " + std::to_string(opt.replicates) + " must be >= 1");
  detail::check_level(fn, opt.level);
  if (!std::isfinite(opt.speed_mps) || opt.speed_mps <= 0.0)
    detail::bad(fn, "speed_mps must be positive and finite");
  for (double d : opt.doses) {
    if (!std::isfinite(d)) detail::bad(fn, "a prediction dose is not finite");
  }
  LogisticBootstrap out;
  out.fit = fit_logistic(cells);  // validates the cells; throws on separated data
  out.replicates = opt.replicates;
  out.level = opt.level;
  out.seed = opt.seed;
  out.speed_mps = opt.speed_mps;
  out.doses = opt.doses;
  for (double d : opt.doses) out.predicted.push_back(out.fit.predict(d));

  std::mt19937_64 rng(opt.seed);
  std::vector<double> alphas, betas, xstars;
  std::vector<std::vector<double>> preds(opt.doses.size());
  std::vector<DoseCount> resample = cells;
  for (int r = 0; r < opt.replicates; ++r) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      // Draw n trials with replacement from the cell's n: trials [0, k) are the events.
      std::int64_t k = 0;
      const auto n = static_cast<std::uint64_t>(cells[i].n);
      for (std::uint64_t j = 0; j < n; ++j) {
        if (draw_below(rng, n) < static_cast<std::uint64_t>(cells[i].k)) ++k;
      }
      resample[i].k = k;
    }
    LogisticFit f;
    try {
      f = fit_logistic(resample);
    } catch (const std::domain_error&) {  // separated or not converged: no MLE for this replicate
      ++out.excluded;
      continue;
    }
    alphas.push_back(f.alpha);
    betas.push_back(f.beta);
    xstars.push_back(f.x_star());
    if (f.beta <= 0.0) ++out.beta_nonpositive;
    for (std::size_t j = 0; j < opt.doses.size(); ++j) preds[j].push_back(f.predict(opt.doses[j]));
  }
  if (alphas.empty()) {
    throw std::domain_error("bootstrap_logistic: every one of " + std::to_string(opt.replicates) +
                            " replicates was separated; no interval");
  }
  const double plo = (1.0 - opt.level) / 2.0, phi = (1.0 + opt.level) / 2.0;
  auto iv = [&](const std::vector<double>& v) {
    return Interval{quantile_type7(v, plo), quantile_type7(v, phi)};
  };
  out.alpha = iv(alphas);
  out.beta = iv(betas);
  out.x_star = iv(xstars);
  // f* = v / x* is decreasing in x* > 0, so its percentile interval is the x* interval mapped
  // end for end. When the x* interval reaches x* <= 0 the data allow no finite upper rate: +inf.
  out.critical_rate_hz.lo =
      out.x_star.hi > 0.0 ? opt.speed_mps / out.x_star.hi : std::numeric_limits<double>::infinity();
  out.critical_rate_hz.hi =
      out.x_star.lo > 0.0 ? opt.speed_mps / out.x_star.lo : std::numeric_limits<double>::infinity();
  for (const auto& p : preds) out.prediction.push_back(iv(p));
  return out;
}

LogisticBootstrap bootstrap_logistic_trials(const std::vector<double>& x, const std::vector<int>& y,
                                            const BootstrapOptions& opt) {
  return bootstrap_logistic(group_trials(x, y), opt);
}

}  // namespace s2d::stats
