// Table 8 and the stair analysis of Section 6.4 from the stored labels.
#include <algorithm>
#include <set>

#include "console/report/report.hpp"
#include "shared/trace/trial_kind.hpp"
#include "console/report/report_detail.hpp"

namespace s2d::campaign {
namespace {

const std::vector<CellRole> kTable8{CellRole::matrix, CellRole::sensitivity};

// The analysis of `s2d stats ablation` on counts from the store; cells with no scorable trial are left
// out (the paper's rule for the trials whose traces did not record).
void analyze(const std::vector<StairCellCount>& counts, std::optional<stats::AblationResult>& out,
             std::string& error) {
  std::vector<stats::AblationCell> cells;
  for (const auto& c : counts) {
    if (c.n == 0 || !c.cell.rate_hz || !c.cell.speed_mps) continue;
    stats::AblationCell a;
    a.rate_hz = *c.cell.rate_hz;
    a.speed_mps = *c.cell.speed_mps;
    a.cadence = c.cell.cadence == "continuous" ? stats::Cadence::kContinuous : stats::Cadence::kSettle;
    a.overshoot = c.overshoot;
    a.n = c.n;
    cells.push_back(a);
  }
  if (cells.empty()) {
    error = "no scorable stair trials in the Table 8 cells";
    return;
  }
  try {
    out = stats::analyze_ablation(cells);
  } catch (const std::exception& e) {
    error = e.what();
  }
}

bool overshoot_question(const std::string& outcome, std::string& answer) {
  if (outcome == "unscorable") return false;
  answer = outcome == "overshoot" ? "overshoot" : "no_overshoot";
  return true;
}

std::vector<KappaPair> kappa_pairs(const Study& s) {
  std::set<std::string> raters;
  for (const auto& t : s.trials)
    if (parse_trial_kind(t.info.kind) == TrialKind::stair)
      for (const auto& [r, o] : t.outcome) raters.insert(r);
  // The trace criterion first, as the paper sets every other source against it.
  std::vector<std::string> order;
  for (const char* r : {"trace_criterion", "trace_pitch_only", "ground_truth", "operator"})
    if (raters.erase(r)) order.emplace_back(r);
  order.insert(order.end(), raters.begin(), raters.end());
  std::vector<KappaPair> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      KappaPair k;
      k.rater_a = order[i];
      k.rater_b = order[j];
      std::vector<std::string> a, b;
      for (const auto& t : s.trials) {
        if (parse_trial_kind(t.info.kind) != TrialKind::stair) continue;
        const auto oa = t.outcome.find(k.rater_a), ob = t.outcome.find(k.rater_b);
        if (oa == t.outcome.end() || ob == t.outcome.end()) continue;
        std::string qa, qb;
        if (!overshoot_question(oa->second, qa) || !overshoot_question(ob->second, qb)) continue;
        a.push_back(qa);
        b.push_back(qb);
        ++k.outcomes[oa->second][ob->second];
      }
      k.n = static_cast<std::int64_t>(a.size());
      if (a.empty()) continue;
      try {
        k.result = stats::cohen_kappa(a, b);
      } catch (const std::exception& e) {
        k.error = e.what();
      }
      out.push_back(std::move(k));
    }
  return out;
}

}  // namespace

namespace detail {

AblationReport ablation_report(const Study& s) {
  AblationReport r;
  r.cells = count_stair_cells(s, "trace_criterion", kTable8);
  analyze(r.cells, r.trace, r.trace_error);
  r.pitch_only_cells = count_stair_cells(s, "trace_pitch_only", kTable8);
  analyze(r.pitch_only_cells, r.pitch_only, r.pitch_only_error);
  r.legacy = count_stair_cells(s, "trace_criterion", {CellRole::legacy});
  std::vector<stats::DoseCount> doses;
  for (const auto* v : {&r.cells, &r.legacy})
    for (const auto& c : *v)
      if (c.cell.cadence == "continuous" && c.n > 0) doses.push_back({c.cell.dose_m(), c.overshoot, c.n});
  if (r.legacy.empty()) {
    r.with_legacy_error = "no legacy batch in the store";
  } else {
    try {
      r.with_legacy_fit = stats::fit_logistic(doses);
    } catch (const std::exception& e) {
      r.with_legacy_error = e.what();
    }
  }
  for (const auto& t : s.trials) {
    if (parse_trial_kind(t.info.kind) != TrialKind::stair) continue;
    ++r.stair_trials;
    const auto o = t.outcome.find("trace_criterion");
    if (o == t.outcome.end() || (o->second != "overshoot" && o->second != "safe")) ++r.excluded;
  }
  r.h3 = h3_checks(s);
  r.kappa = kappa_pairs(s);
  return r;
}

}  // namespace detail
}  // namespace s2d::campaign
