#include "console/campaign/h3.hpp"

#include <cmath>

#include "db/store/wall_clock.hpp"

namespace s2d::campaign {
namespace {

using json = nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::vector<stats::DoseCount> doses(const std::vector<StairCellCount>& cells) {
  std::vector<stats::DoseCount> d;
  for (const auto& c : cells)
    if (c.n > 0) d.push_back({c.cell.dose_m(), c.overshoot, c.n});
  return d;
}

json cell_list(const std::vector<StairCellCount>& cells) {
  json a = json::array();
  for (const auto& c : cells)
    a.push_back({{"cell", c.cell.key()},
                 {"dose_m", number(c.cell.dose_m())},
                 {"overshoot", c.overshoot},
                 {"n", c.n}});
  return a;
}

struct FitPrediction {
  json fit;                           // alpha, beta, x*, ... or {"error": ...}
  std::vector<double> p;              // per dose
  std::vector<stats::Interval> ci80;  // per dose
};

FitPrediction fit_and_predict(const std::vector<stats::DoseCount>& cells, const std::vector<double>& at,
                              std::uint64_t seed) {
  FitPrediction out;
  stats::BootstrapOptions opt;
  opt.replicates = kH3Replicates;
  opt.level = kH3Level;
  opt.seed = seed;
  opt.speed_mps = 0.30;
  opt.doses = at;
  try {
    const stats::LogisticBootstrap b = stats::bootstrap_logistic(cells, opt);
    out.fit = {{"alpha", number(b.fit.alpha)},
               {"beta", number(b.fit.beta)},
               {"x_star_m", number(b.fit.x_star())},
               {"critical_rate_hz", number(b.fit.critical_rate_hz(0.30))},
               {"n", b.fit.n_trials},
               {"bootstrap_excluded", b.excluded}};
    out.p = b.predicted;
    out.ci80 = b.prediction;
  } catch (const std::exception& e) {
    out.fit = {{"error", e.what()}};
  }
  return out;
}

// The paper's printed predictions (Sections 4.5 and 6.4), registered beside the simulation's own.
json paper_prediction(const CampaignCell& c) {
  if (!c.speed_mps || std::abs(*c.speed_mps - 0.30) > 1e-9 || !c.rate_hz) return nullptr;
  if (*c.rate_hz == 40)
    return {{"protocol_clean", 0.43},
            {"protocol_clean_interval80", {0.18, 0.63}},
            {"sensitivity", 0.22},
            {"sensitivity_interval80", {0.09, 0.31}}};
  if (*c.rate_hz == 15) return {{"protocol_clean", 0.62}, {"sensitivity", 0.57}};
  return nullptr;
}

std::optional<double> opt_number(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

std::optional<stats::Interval> opt_interval(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != 2 ||
      !j[key][0].is_number() || !j[key][1].is_number())
    return std::nullopt;
  return stats::Interval{j[key][0].get<double>(), j[key][1].get<double>()};
}

}  // namespace

json h3_prediction_body(const std::vector<StairCellCount>& fit_cells,
                        const std::vector<StairCellCount>& legacy_cells,
                        const std::vector<CampaignCell>& validation, std::uint64_t bootstrap_seed) {
  std::vector<double> at;
  for (const auto& c : validation)
    if (c.cadence == "continuous") at.push_back(c.dose_m());
  const auto clean_cells = doses(fit_cells);
  auto with_legacy = clean_cells;
  for (const auto& d : doses(legacy_cells)) with_legacy.push_back(d);
  const FitPrediction clean = fit_and_predict(clean_cells, at, bootstrap_seed);
  const FitPrediction sens = fit_and_predict(with_legacy, at, bootstrap_seed);

  json predictions = json::array();
  std::size_t i = 0;
  for (const auto& c : validation) {
    json p = {{"cell", c.key()},
              {"cadence", c.cadence.value_or("")},
              {"rate_hz", number(c.rate_hz.value_or(NAN))},
              {"speed_mps", number(c.speed_mps.value_or(NAN))},
              {"dose_m", number(c.dose_m())}};
    if (c.cadence == "continuous") {
      p["protocol_clean"] = clean.p.empty()
                                ? json(nullptr)
                                : json{{"p", number(clean.p[i])},
                                       {"interval80", {number(clean.ci80[i].lo), number(clean.ci80[i].hi)}}};
      p["sensitivity"] = sens.p.empty()
                             ? json(nullptr)
                             : json{{"p", number(sens.p[i])},
                                    {"interval80", {number(sens.ci80[i].lo), number(sens.ci80[i].hi)}}};
      p["paper"] = paper_prediction(c);
      ++i;
    } else {
      p["max_rate"] = kSettleMaxRate;
    }
    predictions.push_back(p);
  }
  return {
      {"hypothesis", "H3"},
      {"statement",
       "Registered before the validation cells ran: the continuous-climb overshoot rate at each held-out "
       "cell "
       "predicted by the logistic dose-response P = 1/(1+exp(-(alpha+beta x))), x = v/f, fitted on the "
       "continuous cells already recorded (protocol-clean) and on those plus the legacy ~50 Hz batch "
       "(sensitivity), with 80% percentile bootstrap intervals; climb-settle at most 10% overshoot per cell. "
       "The paper's printed predictions (Sections 4.5, 6.4) are given beside them."},
      {"criterion", "trace_criterion"},
      {"fit_cells", cell_list(fit_cells)},
      {"legacy_cells", cell_list(legacy_cells)},
      {"protocol_clean_fit", clean.fit},
      {"sensitivity_fit", sens.fit},
      {"bootstrap", {{"replicates", kH3Replicates}, {"level", kH3Level}, {"seed", bootstrap_seed}}},
      {"predictions", predictions}};
}

std::vector<H3Check> h3_checks(const Study& s) {
  const auto observed =
      count_stair_cells(s, "trace_criterion", {CellRole::matrix, CellRole::sensitivity, CellRole::legacy});
  std::vector<H3Check> out;
  for (const auto& sp : s.predictions) {
    const db::PredictionCheck& pc = sp.check;
    H3Check h;
    h.campaign = sp.campaign;
    h.seq = pc.prediction.seq;
    h.registered_utc = db::format_utc(pc.prediction.registered_utc_ns);
    h.hash = pc.prediction.hash;
    h.hash_ok = pc.hash_ok;
    h.registered_before = pc.registered_before;
    if (pc.first_trial_start_utc_ns) h.first_trial_utc = db::format_utc(*pc.first_trial_start_utc_ns);
    h.body = json::parse(pc.prediction.body, nullptr, false);
    if (h.body.is_discarded()) h.body = nullptr;
    if (h.body.is_object() && h.body.contains("predictions") && h.body["predictions"].is_array()) {
      for (const auto& p : h.body["predictions"]) {
        if (!p.is_object() || !p.contains("cell") || !p["cell"].is_string()) continue;
        H3CellCheck c;
        c.cell = p["cell"].get<std::string>();
        c.cadence = p.value("cadence", "");
        c.rate_hz = opt_number(p, "rate_hz").value_or(NAN);
        c.dose_m = opt_number(p, "dose_m").value_or(NAN);
        for (const auto& o : observed)
          if (o.cell.key() == c.cell) {
            c.overshoot = o.overshoot;
            c.n = o.n;
          }
        if (c.n > 0) c.wilson95 = stats::wilson_interval(c.overshoot, c.n);
        if (p.contains("protocol_clean")) {
          c.protocol_clean_p = opt_number(p["protocol_clean"], "p");
          c.protocol_clean_80 = opt_interval(p["protocol_clean"], "interval80");
        }
        if (p.contains("sensitivity")) {
          c.sensitivity_p = opt_number(p["sensitivity"], "p");
          c.sensitivity_80 = opt_interval(p["sensitivity"], "interval80");
        }
        if (p.contains("paper")) {
          c.paper_protocol_clean_p = opt_number(p["paper"], "protocol_clean");
          c.paper_sensitivity_p = opt_number(p["paper"], "sensitivity");
        }
        c.max_rate = opt_number(p, "max_rate");
        h.cells.push_back(c);
      }
    }
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace s2d::campaign
