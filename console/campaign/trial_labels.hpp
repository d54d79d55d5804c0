// The labels a simulated trial gets when it is recorded, one per source, in the store's outcome
// vocabulary for its kind (db/README.md): for stair trials the trace criterion (Section 5.4, two-part),
// its pitch-only variant and the simulator's ground truth; for corridor, line and end-to-end trials the
// ground truth's success / failure outcome. A trace criterion that is undefined (the trace never
// entered STAIR_TRAVERSAL) is labelled `unscorable` with the reason, as the paper omits such trials.
#pragma once
#include <string>
#include <vector>

#include "agent/trial/trial_summary.hpp"

namespace s2d::campaign {

struct TrialLabel {
  std::string source;   // trace_criterion | trace_pitch_only | ground_truth
  std::string coder;    // what labelled it (criterion and software version, or the simulator)
  std::string outcome;  // one of the kind's outcomes
  std::string note;     // the figures the label rests on
};

std::vector<TrialLabel> trial_labels(const trial::TrialSummary& s, const std::string& software_version);

// The trial's end note in the store: "completed" or the failure mode (Table 5's failure modes).
std::string trial_end_note(const trial::TrialSummary& s);

}  // namespace s2d::campaign
