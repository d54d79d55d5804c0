// Corridor metrics from the recorded streams (Section 6.3). The corridor segment is the stretch of
// iterations in NARROW_CORRIDOR. Headings are the IMU's: the corridor axes are the entry heading and
// the entry heading plus the turn actually made, rounded to the nearest 90 deg.
// exit heading error: |heading - exit axis| when the robot clears the corridor (leaves the state);
// peak heading deviation: the largest |heading - axis| while walking the legs (before the turn,
// against the entry axis; after it, against the exit axis); minimum lateral range: the smallest left
// or right 1-D range in the corridor; wall contact and penetration: ground truth (simulation) only.
#pragma once
#include <vector>

#include "shared/trace/trace.hpp"

namespace s2d {

struct CorridorMetrics {
  bool seen = false;
  double enter_t_s = -1.0, exit_t_s = -1.0;
  bool completed = false;  // left the corridor walking the new leg (not by failure, timeout or fall)
  double corridor_time_s = 0.0;
  double turn_deg = 0.0;  // heading change made (signed)
  double exit_heading_error_deg = 0.0;
  double peak_heading_deviation_deg = 0.0;
  double min_lateral_range_m = 0.0;
  bool truth_available = false;
  bool wall_contact = false;       // any footprint contact in the segment (truth)
  double max_penetration_m = 0.0;  // deepest (truth)
};

CorridorMetrics corridor_metrics(const std::vector<TelemetrySample>& telemetry,
                                 const std::vector<TruthSample>& truth);

}  // namespace s2d
