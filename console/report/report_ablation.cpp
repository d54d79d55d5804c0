// Table 8 and the stair analysis of Section 6.4 from the stored labels.
#include <algorithm>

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
  // The figure the report has always given: stair trials of every campaign read, overshoot or not.
  for (auto& k : agreement_pairs(s, "stair", std::nullopt, overshoot_question()))
    if (k.n > 0) r.kappa.push_back(std::move(k));
  return r;
}

}  // namespace detail
}  // namespace s2d::campaign
