// The Table 8 analysis from cells (Section 6.4), and its readable table.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "shared/analysis/stats/ablation.hpp"
#include "shared/analysis/stats/detail.hpp"

namespace s2d::stats {

const char* to_string(Cadence c) {
  return c == Cadence::kContinuous ? "continuous" : "settle";
}

namespace {

void validate(const std::vector<AblationCell>& cells) {
  const char* fn = "analyze_ablation";
  if (cells.empty()) detail::bad(fn, "no cells");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const AblationCell& c = cells[i];
    const std::string where = "cell " + std::to_string(i + 1);
    if (!std::isfinite(c.rate_hz) || c.rate_hz <= 0.0) detail::bad(fn, where + ": rate_hz must be positive");
    if (!std::isfinite(c.speed_mps) || c.speed_mps <= 0.0)
      detail::bad(fn, where + ": speed_mps must be positive");
    detail::check_kn(fn, c.overshoot, c.n);
    for (std::size_t j = 0; j < i; ++j) {
      if (cells[j].rate_hz == c.rate_hz && cells[j].speed_mps == c.speed_mps && cells[j].cadence == c.cadence)
        detail::bad(fn, where + " repeats cell " + std::to_string(j + 1));
    }
  }
}

std::string pct(double v) {
  return fmt::format("{:.1f}", 100.0 * v);
}

std::string num(double v, const char* spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v)
                          : std::string(std::isnan(v) ? "undefined" : "inf");
}

}  // namespace

AblationResult analyze_ablation(const std::vector<AblationCell>& cells, double critical_speed_mps) {
  validate(cells);
  if (!std::isfinite(critical_speed_mps) || critical_speed_mps <= 0.0)
    detail::bad("analyze_ablation", "the critical-rate speed must be positive");
  AblationResult r;
  for (const AblationCell& c : cells) {
    r.cells.push_back(
        {c, static_cast<double>(c.overshoot) / static_cast<double>(c.n), wilson_interval(c.overshoot, c.n)});
  }

  // Rates present in both arms, in order of first appearance.
  for (const AblationCell& c : cells) {
    if (c.cadence != Cadence::kContinuous) continue;
    for (const AblationCell& s : cells) {
      if (s.cadence == Cadence::kSettle && s.rate_hz == c.rate_hz && s.speed_mps == c.speed_mps) {
        RateComparison rc{c.rate_hz, c.speed_mps, c, s, 0.0};
        rc.fisher_p = fisher_exact_p(Table2x2::from_counts(c.overshoot, c.n, s.overshoot, s.n));
        r.fisher_per_rate.push_back(rc);
      }
    }
  }
  std::stable_sort(r.fisher_per_rate.begin(), r.fisher_per_rate.end(), [&](const auto& a, const auto& b) {
    auto first = [&](const RateComparison& x) { return std::min(x.continuous.line, x.settle.line); };
    return first(a) < first(b);
  });

  // The most common speed: most cells, then most trials, then the lower speed.
  std::map<double, std::pair<int, std::int64_t>> by_speed;
  for (const AblationCell& c : cells) {
    auto& [count, trials] = by_speed[c.speed_mps];
    ++count;
    trials += c.n;
  }
  auto best = by_speed.begin();
  for (auto it = by_speed.begin(); it != by_speed.end(); ++it) {
    if (it->second > best->second) best = it;  // strict: ties keep the lower speed
  }
  r.most_common_speed_mps = best->first;

  AblationPooled pooled;
  pooled.speed_mps = best->first;
  std::vector<Table2x2> strata;
  for (const RateComparison& rc : r.fisher_per_rate) {
    if (rc.speed_mps != pooled.speed_mps) continue;
    pooled.rates_hz.push_back(rc.rate_hz);
    pooled.continuous_k += rc.continuous.overshoot;
    pooled.continuous_n += rc.continuous.n;
    pooled.settle_k += rc.settle.overshoot;
    pooled.settle_n += rc.settle.n;
    strata.push_back(
        Table2x2::from_counts(rc.continuous.overshoot, rc.continuous.n, rc.settle.overshoot, rc.settle.n));
  }
  if (!strata.empty()) {
    pooled.fisher_p = fisher_exact_p(
        Table2x2::from_counts(pooled.continuous_k, pooled.continuous_n, pooled.settle_k, pooled.settle_n));
    pooled.cmh = cmh_test(strata);
    r.pooled = pooled;
  }

  // Logistic dose–response on every continuous cell.
  std::vector<DoseCount> doses;
  for (const AblationCell& c : cells) {
    if (c.cadence == Cadence::kContinuous) doses.push_back({c.dose_m(), c.overshoot, c.n});
  }
  r.logistic.speed_mps = critical_speed_mps;
  r.logistic.cells = static_cast<int>(doses.size());
  for (const DoseCount& d : doses) r.logistic.n += d.n;
  if (doses.empty()) {
    r.logistic.error = "no continuous cells to fit";
  } else {
    try {
      r.logistic.fit = fit_logistic(doses);
    } catch (const std::exception& e) {  // separation, a single dose, no convergence
      r.logistic.error = e.what();
    }
  }
  return r;
}

std::string format_ablation_text(const AblationResult& r) {
  std::string out;
  out += "Cells: overshoot k/n with Wilson 95% interval\n";
  out += fmt::format("  {:>8} {:>9} {:<11} {:>9} {:>7}  {}\n", "rate_hz", "speed_mps", "cadence", "overshoot",
                     "rate", "wilson95");
  for (const AblationCellResult& c : r.cells) {
    out += fmt::format("  {:>8g} {:>9.2f} {:<11} {:>9} {:>6}%  [{}, {}]%\n", c.cell.rate_hz, c.cell.speed_mps,
                       to_string(c.cell.cadence), fmt::format("{}/{}", c.cell.overshoot, c.cell.n),
                       pct(c.rate), pct(c.wilson95.lo), pct(c.wilson95.hi));
  }
  out += "\nPer-rate Fisher exact test (two-sided), continuous vs settle\n";
  if (r.fisher_per_rate.empty()) out += "  (no rate has both arms)\n";
  for (const RateComparison& rc : r.fisher_per_rate) {
    out += fmt::format("  {:>6g} Hz at {:.2f} m/s: {}/{} vs {}/{}  p = {}\n", rc.rate_hz, rc.speed_mps,
                       rc.continuous.overshoot, rc.continuous.n, rc.settle.overshoot, rc.settle.n,
                       num(rc.fisher_p, "{:.3g}"));
  }
  out += "\n";
  if (!r.pooled) {
    out += fmt::format("Pooled and CMH: no rate at the most common speed ({:.2f} m/s) has both arms\n",
                       r.most_common_speed_mps);
  } else {
    const AblationPooled& p = *r.pooled;
    std::string rates;
    for (double f : p.rates_hz) {
      if (!rates.empty()) rates.push_back('/');
      rates.append(fmt::format("{:g}", f));
    }
    out += fmt::format("Pooled over {} Hz at {:.2f} m/s: continuous {}/{}, settle {}/{}, Fisher p = {}\n",
                       rates, p.speed_mps, p.continuous_k, p.continuous_n, p.settle_k, p.settle_n,
                       num(p.fisher_p, "{:.3g}"));
    out += fmt::format(
        "CMH over {} strata: chi2 = {} (continuity-corrected), p = {}; chi2 = {} (uncorrected), p = {}\n",
        p.cmh.strata, num(p.cmh.chi2_cc, "{:.2f}"), num(p.cmh.p_cc, "{:.3g}"), num(p.cmh.chi2, "{:.2f}"),
        num(p.cmh.p, "{:.3g}"));
    out += fmt::format("Mantel-Haenszel common odds ratio = {}, 95% CI (Robins-Breslow-Greenland) [{}, {}]\n",
                       num(p.cmh.mh_or, "{:.3g}"), num(p.cmh.mh_or_ci.lo, "{:.3g}"),
                       num(p.cmh.mh_or_ci.hi, "{:.4g}"));
  }
  out += "\n";
  const AblationLogistic& l = r.logistic;
  out += fmt::format(
      "Logistic dose-response P = 1/(1+exp(-(alpha+beta x))), x = v/f, on {} continuous cells ({} trials)\n",
      l.cells, l.n);
  if (!l.fit) {
    out += "  no fit: " + l.error + "\n";
  } else {
    const LogisticFit& f = *l.fit;
    out += fmt::format("  alpha = {:.4g} (se {:.3g}), beta = {:.4g} per m (se {:.3g})\n", f.alpha, f.se_alpha,
                       f.beta, f.se_beta);
    out += fmt::format("  x* = -alpha/beta = {:.4g} m per period; critical rate at {:.2f} m/s = {:.4g} Hz\n",
                       f.x_star(), l.speed_mps, f.critical_rate_hz(l.speed_mps));
  }
  return out;
}

}  // namespace s2d::stats
