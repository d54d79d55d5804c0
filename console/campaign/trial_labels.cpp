#include "console/campaign/trial_labels.hpp"

#include <fmt/format.h>

namespace s2d::campaign {
namespace {

std::string trace_note(const StairTraceLabel& l) {
  if (!l.stair_seen) return "no STAIR_TRAVERSAL segment in the trace: the criterion is undefined";
  return fmt::format("max nose-down {:.2f} deg, longest four-foot dwell {:.2f} s", l.max_nose_down_deg,
                     l.four_foot_dwell_s);
}

std::string trace_outcome(const StairTraceLabel& l, bool overshoot) {
  if (!l.stair_seen) return "unscorable";
  return overshoot ? "overshoot" : "safe";
}

}  // namespace

std::string trial_end_note(const trial::TrialSummary& s) {
  return s.success ? "completed" : s.failure_mode;
}

std::vector<TrialLabel> trial_labels(const trial::TrialSummary& s, const std::string& software_version) {
  const std::string trace_coder = "s2d " + software_version;
  const std::string sim = "simulator";
  std::vector<TrialLabel> out;
  if (s.trial == TrialKind::stair) {
    out.push_back(
        {"trace_criterion", trace_coder, trace_outcome(s.stair, s.stair.overshoot), trace_note(s.stair)});
    out.push_back({"trace_pitch_only", trace_coder, trace_outcome(s.stair, s.stair.overshoot_pitch_only),
                   trace_note(s.stair)});
    if (s.truth_outcome)
      out.push_back({"ground_truth", sim, *s.truth_outcome, trial_end_note(s)});
    else
      out.push_back(
          {"ground_truth", sim, "unscorable", "the robot never reached the stair: " + trial_end_note(s)});
  } else if (s.trial == TrialKind::corridor) {
    std::string outcome = "failure";
    if (s.failure_mode == "fall")
      outcome = "fall";
    else if (s.success)
      outcome = s.corridor.wall_contact ? "contact" : "success";
    out.push_back(
        {"ground_truth", sim, outcome,
         fmt::format("{}; max wall penetration {:.3f} m", trial_end_note(s), s.corridor.max_penetration_m)});
  } else if (s.trial == TrialKind::line) {
    out.push_back({"ground_truth", sim, s.success ? "success" : "failure", trial_end_note(s)});
  } else if (s.trial == TrialKind::e2e) {
    std::string outcome = "failure";
    if (s.truth_outcome && *s.truth_outcome == "overshoot")
      outcome = "overshoot";
    else if (s.failure_mode == "fall")
      outcome = "fall";
    else if (s.success)
      outcome = "success";
    out.push_back({"ground_truth", sim, outcome, trial_end_note(s)});
  }
  return out;
}

}  // namespace s2d::campaign
