// What a recorded trial's plots need besides its samples: the thresholds its own parameters used
// (resolved from the trial's recorded configuration, not literals), the trial-time sub-state names,
// and the course it ran on. Built once when a trial is opened.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/store/records.hpp"
#include "shared/course/course.hpp"

namespace s2d {
struct LinePipelineParams;  // agent/nav/line/line_detect.hpp (kept out: it includes OpenCV)
}

namespace s2d::console {

struct TrialContext {
  std::string cadence;                // settle | continuous (resolved)
  double rate_hz = 0;                 // imposed loop rate, Hz (resolved)
  // stair (Table 2 / Section 5.4 as this trial ran them)
  double pitch_deep_deg = 0;          // PITCH_DEEP
  double recovery_margin_deg = 0;     // PITCH_RECOVERY, relative to the running minimum
  double nose_down_deg = 0;           // trace criterion's nose-down excursion
  double contact_threshold = 0;       // foot-force contact, sensor units
  double dwell_s = 0;                 // trace criterion's all-four dwell
  // corridor
  double corridor_threshold_m = 0;    // both lateral ranges below this: a corridor
  std::optional<double> corridor_half_width_m;  // wall distance when centred, from the course
  std::optional<Course> course;       // the trial kind's course
  double footprint_length_m = 0;      // the robot's standing footprint (avoidance parameters)
  double footprint_width_m = 0;
  // the line pipeline as this trial ran it: the ROI panel runs it on each decoded frame
  std::shared_ptr<const LinePipelineParams> line_pipeline;
  std::vector<std::string> notes;     // how the values were found (defaults used, files missing)
};

// Never throws for a trial's content: a configuration that cannot be resolved falls back to the
// shipped parameters and says so in `notes` (shown in the console's status line).
TrialContext trial_context(const db::TrialInfo& info);

// Names of the upper states and of the stair / corridor sub-states, indexed by value.
const std::vector<std::string>& upper_state_names();
const std::vector<std::string>& stair_phase_names();
const std::vector<std::string>& corridor_phase_names();

}  // namespace s2d::console
