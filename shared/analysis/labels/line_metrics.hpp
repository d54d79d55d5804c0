// Line-following and end-to-end metrics from the recorded streams (Sections 5.4, 6.1-6.2).
#pragma once
#include <string>
#include <vector>

#include "shared/trace/trace.hpp"

namespace s2d {

struct LineMetrics {
  int lost_line_events = 0;       // dropouts begun
  int recoveries = 0;             // dropouts ended by re-acquiring the line
  double max_recovery_s = 0.0;    // longest loss -> re-acquisition
  double traversal_time_s = 0.0;  // first forward command -> the final loss of the line at its end (or EXIT)
};

// Reads the events' typed fields: lost_line / line_recovered kinds and the upper transition to EXIT.
LineMetrics line_metrics(const std::vector<TelemetrySample>& telemetry, const std::vector<TrialEvent>& events);

struct EndToEndMetrics {
  bool success = false;
  double completion_time_s = 0.0;  // start to EXIT
  int transitions = 0;             // upper-state transitions
  std::string failure_mode;        // empty on success
};

}  // namespace s2d
