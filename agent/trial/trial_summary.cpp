#include "agent/trial/trial_summary.hpp"

#include <nlohmann/json.hpp>

#include "shared/trace/trial_kind.hpp"

namespace s2d::trial {

TrialSummary summarize(const TrialRecord& r) {
  TrialSummary s;
  s.trial = r.kind;
  s.seed = r.seed;
  s.duration_s = r.duration_s;
  s.transitions = r.transitions;
  s.success = r.finished && !r.failed;
  s.failure_mode = s.success ? "" : (r.failure_mode.empty() ? "incomplete" : r.failure_mode);
  s.stair = stair_trace_label(r.telemetry);
  s.truth_outcome = stair_truth_outcome(r.telemetry, r.truth);
  s.arrival_rule = r.arrival_rule;
  s.peak_events_at_arrival = r.peak_events_at_arrival;
  s.watchdog = r.watchdog;
  // A stair trial succeeds only on a safe arrival.
  if (r.kind == TrialKind::stair && s.success && s.truth_outcome && *s.truth_outcome != "safe") {
    s.success = false;
    s.failure_mode = *s.truth_outcome;
  }
  s.corridor = corridor_metrics(r.telemetry, r.truth);
  // Corridor wall contact is reported, not a failure (the paper's baseline completed 14/20 with 12 contacts).
  s.line = line_metrics(r.telemetry, r.events);
  return s;
}

nlohmann::json to_json(const TrialSummary& s) {
  nlohmann::json j;
  j["trial"] = to_string(s.trial);
  j["seed"] = s.seed;
  j["success"] = s.success;
  j["duration_s"] = s.duration_s;
  j["transitions"] = s.transitions;
  j["failure_mode"] = s.failure_mode.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.failure_mode);
  auto is = [&](TrialKind k) { return s.trial == k; };
  if (is(TrialKind::stair) || is(TrialKind::e2e)) {
    j["truth_outcome"] = s.truth_outcome ? nlohmann::json(*s.truth_outcome) : nlohmann::json(nullptr);
    j["arrival_t_s"] = s.stair.arrival_t_s >= 0
                           ? nlohmann::json(s.stair.arrival_t_s - s.stair.stair_start_t_s)
                           : nlohmann::json(nullptr);
    j["arrival_rule"] = s.arrival_rule;
    j["min_pitch_deg"] = s.stair.min_pitch_deg;
    j["max_nose_down_deg"] = s.stair.max_nose_down_deg;
    j["four_foot_dwell_s"] = s.stair.four_foot_dwell_s;
    j["watchdog"] = s.watchdog;
    j["peak_events"] = s.peak_events_at_arrival;
    j["overshoot_trace"] = s.stair.overshoot;
    j["overshoot_pitch_only"] = s.stair.overshoot_pitch_only;
  }
  if (is(TrialKind::corridor) || is(TrialKind::e2e)) {
    j["wall_contact"] = s.corridor.wall_contact;
    j["max_penetration_m"] = s.corridor.max_penetration_m;
    j["min_lateral_range_m"] = s.corridor.min_lateral_range_m;
    j["exit_heading_error_deg"] = s.corridor.exit_heading_error_deg;
    j["peak_heading_deviation_deg"] = s.corridor.peak_heading_deviation_deg;
    j["corridor_time_s"] = s.corridor.corridor_time_s;
  }
  if (is(TrialKind::line) || is(TrialKind::e2e)) {
    j["lost_line_events"] = s.line.lost_line_events;
    j["max_recovery_s"] = s.line.max_recovery_s;
    j["traversal_time_s"] = s.line.traversal_time_s;
  }
  return j;
}

}  // namespace s2d::trial
