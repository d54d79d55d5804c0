// One trial's summary in the paper's terms: success, duration, transitions, failure mode, and per
// trial kind the stair, corridor or line figures. Computed from the record by shared/analysis.
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "agent/trial/trial_record.hpp"
#include "shared/trace/trial_kind.hpp"
#include "shared/analysis/labels/corridor_metrics.hpp"
#include "shared/analysis/labels/line_metrics.hpp"
#include "shared/analysis/labels/stair_labels.hpp"

namespace s2d::trial {

struct TrialSummary {
  TrialKind trial = TrialKind::stair;
  std::uint64_t seed = 0;
  bool success = false;
  double duration_s = 0.0;
  int transitions = 0;
  std::string failure_mode;  // "" on success
  // stair
  StairTraceLabel stair;
  std::optional<std::string> truth_outcome;
  std::string arrival_rule;  // relative | absolute | watchdog | none
  bool watchdog = false;
  int peak_events_at_arrival = 0;
  // corridor
  CorridorMetrics corridor;
  // line
  LineMetrics line;
};

TrialSummary summarize(const TrialRecord& r);
// The `s2d run --json` object.
nlohmann::json to_json(const TrialSummary& s);

}  // namespace s2d::trial
