// Stair-trial labels from the recorded streams (Section 5.4, 6.4).
// Trace criterion: overshoot = a nose-down IMU pitch excursion past +12 deg AND a longest
// all-four-feet dwell (every foot_force channel above 24) below 1.0 s. Both are read on the summit
// window: the nose-down from the start of STAIR_TRAVERSAL, the dwell from the moment the robot came
// to rest for the arrival decision (the top-platform dwell), both until the summit turn begins (after it, the deliberate descent pitches
// the nose down by design). Pitch-only variant: the nose-down excursion alone.
// Ground truth (simulation only): what the robot's feet actually did.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "shared/trace/trace.hpp"

namespace s2d {

struct StairCriterion {
  double nose_down_deg = 12.0;      // Section 5.4
  double dwell_s = 1.0;             // Section 5.4
  double contact_threshold = 24.0;  // Table 2
};

struct StairTraceLabel {
  bool stair_seen = false;          // the trace has a STAIR_TRAVERSAL segment
  double stair_start_t_s = -1.0;
  double arrival_t_s = -1.0;        // UP ended (detector or watchdog), -1 if never
  double summit_end_t_s = -1.0;     // SUMMIT_TURN began, or the end of the trace
  double max_nose_down_deg = 0.0;   // largest IMU pitch in the summit window (+ nose down)
  double min_pitch_deg = 0.0;       // deepest IMU pitch during UP
  double four_foot_dwell_s = 0.0;   // longest all-four dwell, s, from the rest before arrival to the summit end
  bool overshoot = false;           // the two-part criterion
  bool overshoot_pitch_only = false;
};

StairTraceLabel stair_trace_label(const std::vector<TelemetrySample>& telemetry, const StairCriterion& c = {});

// Longest interval with every channel above the threshold within [t0, t1], s.
double four_foot_dwell_s(const std::vector<TelemetrySample>& telemetry, double t0, double t1, double threshold);

// safe | overshoot | non_arrival | fall, from the simulator's ground truth.
// overshoot: a front foot came down beyond the top level's far edge before the summit turn;
// fall: the robot fell for any other reason; non_arrival: when the arrival hold ended, not all four
// feet were on the top level; safe otherwise. Empty if the trial never reached the stair.
std::optional<std::string> stair_truth_outcome(const std::vector<TelemetrySample>& telemetry,
                                               const std::vector<TruthSample>& truth);

}  // namespace s2d
