#include <cmath>

#include "console/report/report_output.hpp"
#include "db/store/wall_clock.hpp"
#include "shared/analysis/stats/ablation_json.hpp"

namespace s2d::campaign {
namespace {

using json = nlohmann::ordered_json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
json interval(const stats::Interval& iv) {
  return json::array({number(iv.lo), number(iv.hi)});
}
json rate(std::int64_t k, std::int64_t n) {
  return n > 0 ? json(static_cast<double>(k) / static_cast<double>(n)) : json(nullptr);
}

json describe_json(const Describe& d) {
  return {{"n", d.n},
          {"mean", number(d.mean)},
          {"sd", number(d.sd)},
          {"min", number(d.min)},
          {"max", number(d.max)}};
}

json test_json(const std::optional<TestOutcome>& t) {
  if (!t) return nullptr;
  json j = {{"p", t->p ? number(*t->p) : json(nullptr)}, {"method", t->method}};
  if (t->statistic) j["w"] = number(*t->statistic);
  if (!t->error.empty()) j["error"] = t->error;
  return j;
}

json fit_json(const std::optional<stats::LogisticFit>& f, const std::string& error) {
  if (!f)
    return {{"alpha", nullptr}, {"beta", nullptr}, {"x_star", nullptr}, {"critical_rate_hz", nullptr},
            {"n", nullptr},     {"error", error}};
  return {{"alpha", number(f->alpha)},
          {"beta", number(f->beta)},
          {"se_alpha", number(f->se_alpha)},
          {"se_beta", number(f->se_beta)},
          {"x_star", number(f->x_star())},
          {"critical_rate_hz", number(f->critical_rate_hz(0.30))},
          {"n", f->n_trials}};
}

json count_cell(const StairCellCount& c) {
  json j = {{"cell", c.cell.key()},
            {"rate_hz", number(c.cell.rate_hz.value_or(NAN))},
            {"speed_mps", number(c.cell.speed_mps.value_or(NAN))},
            {"cadence", c.cell.cadence.value_or("")},
            {"margin_deg", number(c.cell.margin_deg.value_or(NAN))},
            {"overshoot", c.overshoot},
            {"n", c.n},
            {"rate", rate(c.overshoot, c.n)},
            {"wilson95", c.n > 0 ? interval(stats::wilson_interval(c.overshoot, c.n)) : json(nullptr)},
            {"excluded", c.excluded}};
  return j;
}

json truth_json(const std::vector<StairCellCount>& cells) {
  json a = json::array();
  for (const auto& c : cells) {
    if (c.truth.empty()) continue;
    json j = {{"rate_hz", number(c.cell.rate_hz.value_or(NAN))},
              {"speed_mps", number(c.cell.speed_mps.value_or(NAN))},
              {"cadence", c.cell.cadence.value_or("")}};
    std::int64_t n = 0;
    for (const char* o : {"safe", "overshoot", "non_arrival", "fall", "intervention", "unscorable"}) {
      const auto it = c.truth.find(o);
      j[o] = it == c.truth.end() ? 0 : it->second;
      n += it == c.truth.end() ? 0 : it->second;
    }
    j["n"] = n;
    a.push_back(j);
  }
  return a;
}

json ablation_json(const std::optional<stats::AblationResult>& r, const std::vector<StairCellCount>& cells,
                   bool with_truth) {
  if (!r) return nullptr;
  json j = stats::ablation_to_json(*r);
  if (with_truth) j["truth"] = truth_json(cells);
  return j;
}

json h3_json(const std::vector<H3Check>& checks) {
  json a = json::array();
  for (const auto& h : checks) {
    json cells = json::array();
    for (const auto& c : h.cells) {
      json j = {{"cell", c.cell},
                {"cadence", c.cadence},
                {"rate_hz", number(c.rate_hz)},
                {"dose_m", number(c.dose_m)},
                {"observed", json::array({c.overshoot, c.n})},
                {"rate", rate(c.overshoot, c.n)},
                {"wilson95", c.n > 0 ? interval(c.wilson95) : json(nullptr)}};
      auto pred = [&](const std::optional<double>& p, const std::optional<stats::Interval>& iv) -> json {
        if (!p) return nullptr;
        json x = {{"p", number(*p)}, {"interval80", iv ? interval(*iv) : json(nullptr)}};
        if (iv && c.n > 0) {
          const double obs = static_cast<double>(c.overshoot) / static_cast<double>(c.n);
          x["observed_inside80"] = obs >= iv->lo && obs <= iv->hi;
        }
        return x;
      };
      if (c.cadence == "continuous") {
        j["protocol_clean"] = pred(c.protocol_clean_p, c.protocol_clean_80);
        j["sensitivity"] = pred(c.sensitivity_p, c.sensitivity_80);
        j["paper"] = {
            {"protocol_clean", c.paper_protocol_clean_p ? json(*c.paper_protocol_clean_p) : json(nullptr)},
            {"sensitivity", c.paper_sensitivity_p ? json(*c.paper_sensitivity_p) : json(nullptr)}};
      }
      if (c.max_rate) {
        j["max_rate"] = *c.max_rate;
        j["within_max_rate"] =
            c.n > 0 ? json(static_cast<double>(c.overshoot) <= *c.max_rate * static_cast<double>(c.n))
                    : json(nullptr);
      }
      cells.push_back(j);
    }
    const json& b = h.body;
    a.push_back(
        {{"campaign", h.campaign},
         {"seq", h.seq},
         {"registered_utc", h.registered_utc},
         {"first_trial_utc", h.first_trial_utc.empty() ? json(nullptr) : json(h.first_trial_utc)},
         {"hash", h.hash},
         {"hash_ok", h.hash_ok},
         {"registered_before", h.registered_before},
         {"protocol_clean_fit",
          b.is_object() && b.contains("protocol_clean_fit") ? json(b["protocol_clean_fit"]) : json(nullptr)},
         {"sensitivity_fit",
          b.is_object() && b.contains("sensitivity_fit") ? json(b["sensitivity_fit"]) : json(nullptr)},
         {"cells", cells}});
  }
  return a;
}

json cross_tab(const std::map<std::string, std::map<std::string, std::int64_t>>& m) {
  json outcomes = json::object();
  for (const auto& [oa, row] : m) {
    json r = json::object();
    for (const auto& [ob, n] : row) r[ob] = n;
    outcomes[oa] = r;
  }
  return outcomes;
}

json kappa_json(const std::vector<Agreement>& pairs) {
  json a = json::array();
  for (const auto& k : pairs) {
    json j = {{"a", k.source_a}, {"b", k.source_b}, {"n", k.n}, {"question", "overshoot vs no overshoot"}};
    if (k.result) {
      j["kappa"] = number(k.result->kappa);
      j["po"] = number(k.result->po);
      j["pe"] = number(k.result->pe);
      j["categories"] = k.result->categories;
      j["table"] = k.result->table;
    } else {
      j["kappa"] = nullptr;
      j["error"] = k.error;
    }
    j["outcomes"] = cross_tab(k.outcomes);
    a.push_back(j);
  }
  return a;
}

json agreement_trials(const Agreement& g, const std::vector<AgreementTrial>& v) {
  json a = json::array();
  for (const auto& t : v)
    a.push_back({{"trial_id", t.trial_id},
                 {"cell", t.cell},
                 {"seed", t.seed},
                 {"outcomes", {{g.source_a, t.outcome_a}, {g.source_b, t.outcome_b}}}});
  return a;
}

json agreement_json(const std::vector<Agreement>& entries) {
  json a = json::array();
  for (const auto& g : entries) {
    json j = {{"kind", g.kind},
              {"campaign", g.campaign ? json(*g.campaign) : json(nullptr)},
              {"question", g.question},
              {"sources", json::array({g.source_a, g.source_b})},
              {"n", g.n}};
    if (g.result) {
      const auto& k = *g.result;
      j["kappa"] = number(k.kappa);
      j["se"] = number(k.se);
      j["ci95"] = interval(k.ci);
      j["po"] = number(k.po);
      j["pe"] = number(k.pe);
      j["categories"] = k.categories;
      j["confusion"] = k.table;
    } else {
      j["kappa"] = nullptr;
      j["se"] = nullptr;
      j["ci95"] = nullptr;
      j["confusion"] = nullptr;
      j["error"] = g.error;
    }
    j["disagreements"] = agreement_trials(g, g.disagreements);
    j["unscorable"] = agreement_trials(g, g.unscorable);
    a.push_back(j);
  }
  return a;
}

json corridor_json(const CorridorReport& c) {
  json arms = json::array();
  for (const auto& a : c.arms)
    arms.push_back({{"maneuver", a.maneuver},
                    {"trials", a.trials},
                    {"successes", a.successes},
                    {"failed", a.failed},
                    {"success_rate", rate(a.successes, a.trials)},
                    {"wilson95", interval(a.wilson95)},
                    {"wall_contact_trials", a.wall_contact},
                    {"corridor_time_s", describe_json(a.corridor_time_s)},
                    {"exit_heading_error_deg", describe_json(a.exit_heading_error_deg)},
                    {"peak_heading_deviation_deg", describe_json(a.peak_heading_deviation_deg)},
                    {"min_lateral_range_m", number(a.min_lateral_range_m)}});
  return {{"arms", arms},
          {"fisher_failure", test_json(c.fisher_failure)},
          {"fisher_contact", test_json(c.fisher_contact)},
          {"mann_whitney_exit_heading_error", test_json(c.mw_exit_heading_error)},
          {"mann_whitney_corridor_time", test_json(c.mw_corridor_time)}};
}

json counts_json(const std::map<std::string, std::int64_t>& m) {
  json j = json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

}  // namespace

nlohmann::ordered_json report_to_json(const Report& r) {
  const Study& s = r.study;
  const AblationReport& a = r.ablation;
  json campaigns = json::array();
  for (const auto& c : s.campaigns)
    campaigns.push_back(
        {{"name", c.name}, {"preset", c.preset}, {"created_utc", db::format_utc(c.created_utc_ns)}});
  json legacy = json::array();
  for (const auto& c : a.legacy) legacy.push_back(count_cell(c));
  json table8 = json::array();
  for (const auto& c : a.cells) table8.push_back(count_cell(c));
  json out;
  out["store"] = {{"path", s.db_path},
                  {"campaigns", campaigns},
                  {"trials_in_store", s.trials_in_store},
                  {"analysed", static_cast<std::int64_t>(s.trials.size())},
                  {"not_finished", s.not_finished},
                  {"outside_campaigns", s.outside_campaigns},
                  {"undescribed_cells", s.undescribed_cells}};
  out["ablation"] = ablation_json(a.trace, a.cells, true);
  out["pitch_only"] = ablation_json(a.pitch_only, a.pitch_only_cells, false);
  out["sensitivity"] = {{"legacy", legacy},
                        {"logistic_with_legacy", fit_json(a.with_legacy_fit, a.with_legacy_error)}};
  out["stair"] = {
      {"trials", a.stair_trials}, {"trace_criterion_undefined", a.excluded}, {"table8_cells", table8}};
  if (!a.trace) out["stair"]["error"] = a.trace_error;
  out["h3"] = h3_json(a.h3);
  out["kappa"] = kappa_json(a.kappa);
  out["agreement"] = agreement_json(r.agreement);
  out["corridor"] = corridor_json(r.corridor);
  const E2eReport& e = r.e2e;
  out["e2e"] = {{"trials", e.trials},
                {"successes", e.successes},
                {"success_rate", rate(e.successes, e.trials)},
                {"wilson95", interval(e.wilson95)},
                {"completion_time_s", describe_json(e.completion_time_s)},
                {"transitions", describe_json(e.transitions)},
                {"failure_modes", counts_json(e.failure_modes)},
                {"outcomes", counts_json(e.outcomes)},
                {"intervention_trials", e.intervention_trials},
                {"contact_trials", e.contact_trials}};
  const LineReport& l = r.line;
  out["line"] = {{"trials", l.trials},
                 {"successes", l.successes},
                 {"success_rate", rate(l.successes, l.trials)},
                 {"wilson95", interval(l.wilson95)},
                 {"traversal_time_s", describe_json(l.traversal_time_s)},
                 {"trials_with_lost_line", l.trials_with_lost_line},
                 {"lost_line_events_per_trial", describe_json(l.lost_line_events)},
                 {"max_recovery_per_trial_s", describe_json(l.max_recovery_s)},
                 {"max_recovery_s", l.trials > 0 ? json(l.max_recovery_overall_s) : json(nullptr)}};
  return out;
}

}  // namespace s2d::campaign
