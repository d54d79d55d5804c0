// The ablation result as the JSON of `s2d stats ablation --json`.
#include "shared/analysis/stats/ablation_json.hpp"

#include <cmath>

namespace s2d::stats {

namespace {

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json interval(const Interval& iv) {
  return nlohmann::ordered_json::array({number(iv.lo), number(iv.hi)});
}

}  // namespace

nlohmann::ordered_json ablation_to_json(const AblationResult& r) {
  using json = nlohmann::ordered_json;
  json out = json::object();
  json cells = json::array();
  for (const AblationCellResult& c : r.cells) {
    cells.push_back({{"rate_hz", c.cell.rate_hz},
                     {"speed_mps", c.cell.speed_mps},
                     {"cadence", to_string(c.cell.cadence)},
                     {"overshoot", c.cell.overshoot},
                     {"n", c.cell.n},
                     {"rate", number(c.rate)},
                     {"wilson95", interval(c.wilson95)}});
  }
  out["cells"] = cells;
  json per_rate = json::array();
  for (const RateComparison& rc : r.fisher_per_rate) {
    per_rate.push_back({{"rate_hz", rc.rate_hz}, {"speed_mps", rc.speed_mps}, {"p", number(rc.fisher_p)}});
  }
  out["fisher_per_rate"] = per_rate;
  if (r.pooled) {
    const AblationPooled& p = *r.pooled;
    out["pooled"] = {{"continuous", json::array({p.continuous_k, p.continuous_n})},
                     {"settle", json::array({p.settle_k, p.settle_n})},
                     {"fisher_p", number(p.fisher_p)}};
    out["cmh"] = {{"chi2_cc", number(p.cmh.chi2_cc)}, {"p_cc", number(p.cmh.p_cc)},
                  {"chi2", number(p.cmh.chi2)},       {"p", number(p.cmh.p)},
                  {"mh_or", number(p.cmh.mh_or)},     {"mh_or_ci95", interval(p.cmh.mh_or_ci)}};
  } else {
    out["pooled"] = nullptr;
    out["cmh"] = nullptr;
  }
  const AblationLogistic& l = r.logistic;
  json lg = json::object();
  if (l.fit) {
    const LogisticFit& f = *l.fit;
    lg = {{"alpha", number(f.alpha)},
          {"beta", number(f.beta)},
          {"se_alpha", number(f.se_alpha)},
          {"se_beta", number(f.se_beta)},
          {"x_star", number(f.x_star())},
          {"critical_rate_hz", number(f.critical_rate_hz(l.speed_mps))},
          {"n", l.n}};
  } else {
    lg = {{"alpha", nullptr},   {"beta", nullptr},   {"se_alpha", nullptr},
          {"se_beta", nullptr}, {"x_star", nullptr}, {"critical_rate_hz", nullptr},
          {"n", l.n},           {"error", l.error}};
  }
  out["logistic"] = lg;
  return out;
}

}  // namespace s2d::stats
