// Everything one trial produced: per-iteration telemetry and ground truth, events, and optionally
// the camera ROI frames. Produced by the loop driver; recorded, labelled and summarized elsewhere.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "shared/trace/trace.hpp"
#include "shared/trace/trial_kind.hpp"

namespace s2d::trial {

struct RoiFrame {
  double t_s = 0.0;  // frame time
  int width_px = 0, height_px = 0;
  std::string encoding;  // "jpeg"
  std::vector<std::uint8_t> bytes;
};

struct TrialRecord {
  TrialKind kind = TrialKind::stair;
  std::uint64_t seed = 0;
  std::vector<TelemetrySample> telemetry;  // one per loop iteration
  std::vector<TruthSample> truth;          // same instants
  std::vector<TrialEvent> events;          // coordinator, sub-controllers and simulator, in time order
  std::vector<RoiFrame> roi_frames;        // if requested
  bool finished = false;                   // the coordinator reached EXIT by completing the route
  bool failed = false;                     // a sub-controller gave up
  EventReason failure = EventReason::none;  // why it failed
  std::string failure_mode;                // failure_mode_text(failure): "fall", "timeout", "line lost", ...
  double duration_s = 0.0;                 // start to EXIT (or to the end of the run)
  int transitions = 0;                     // upper-state transitions
  double corridor_enter_t_s = -1.0, corridor_exit_t_s = -1.0;
  double corridor_turn_deg = 0.0;  // heading change the corridor demanded (signed)
  double corridor_min_lateral_m = -1.0;
  // the stair machine's arrival (from its state)
  std::string arrival_rule = "none";  // relative | absolute | watchdog | none
  int peak_events_at_arrival = 0;     // deep-pitch excursions counted when UP ended
  bool watchdog = false;              // the 18 s watchdog forced the transition
  // a route ending at the tape's end: the true arc length reached at EXIT minus the track's end, m
  double line_end_progress_m = 0.0;
  int lost_line_events = 0;
  double max_recovery_s = 0.0;
  std::int64_t camera_frames = 0;
};

}  // namespace s2d::trial
