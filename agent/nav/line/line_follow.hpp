// The line-following module's control half (paper Section 4.1): a PD law on yaw rate at constant
// forward speed, and lost-line recovery that carries the last valid line (intercept and slope) forward
// to extrapolate it during a dropout, up to a timeout. Pure step function: sensor result and time in,
// command and events out; all memory lives in the caller's LineFollowState.
//
// The camera runs at its own rate: a null measurement means "no new frame this iteration", never
// "line lost". A dropout begins at the first fresh frame without a valid line and ends at the first
// fresh frame with one; its duration is the recovery latency.
//
// Why the derivative acts on the offset's rate and the image slope has its own (default zero) gain: with
// the camera pitched 35 deg down the tape's image slope is dominated by perspective convergence toward
// the vanishing point — a tape parallel to the robot but to its left leans RIGHT going up the image —
// so the slope mostly measures the lateral offset, with the opposite sign, and a positive slope gain
// would cancel part of the proportional term (tests/line: geometry-checked slopes).
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/trace/trace.hpp"

namespace s2d {

struct LineFollowParams {
  double forward_speed_mps = 0.375;  // vx while following (constant; trot gait)
  double kp_rps = 1.2;               // yaw rate per unit of normalised offset, rad/s
  double kd_rad = 0.1;               // yaw rate per unit of offset rate (1/s), i.e. rad per unit offset;
                                     // the rate comes from consecutive valid frames
  double k_slope_rps = 0.0;          // yaw rate per unit of image slope (px/px), rad/s (see above)
  double max_yaw_rate_rps = 1.5;     // |vyaw| limit
  double lost_line_timeout_s = 1.0;  // dropouts longer than this stop the robot and report the loss
  double min_confidence = 0.2;       // valid measurements below this confidence count as no line
  double dropout_yaw_gain_per_rad = 1.43;  // normalised offset shift per rad of the robot's own yaw
                                           // during a dropout: 1 / tan(hfov / 2) (70 deg -> 1.43);
                                           // 0 holds the last offset unchanged
};

enum class LineFollowMode : std::uint8_t {
  waiting = 0,        // no valid line seen yet: stand still
  tracking = 1,       // steering on the most recent valid frame
  extrapolating = 2,  // dropout shorter than the timeout: steering on the carried-forward line
  lost = 3,           // dropout longer than the timeout: stopped, the coordinator decides
};
const char* to_string(LineFollowMode m);

struct LineFollowState {
  LineFollowMode mode = LineFollowMode::waiting;  // what the last step did
  bool has_prev_step = false;                     // prev_step_t_s is meaningful
  double prev_step_t_s = 0.0;                     // time of the previous step, s (to integrate the command)
  double cmd_vx_mps = 0.0;                        // command of the previous step, held until a new frame, m/s
  double cmd_vyaw_rps = 0.0;                      // rad/s
  double last_valid_t_s = 0.0;                    // time of the last valid frame, s
  double last_offset = 0.0;                       // its normalised offset (+ left)
  double last_offset_rate_ps = 0.0;      // offset change per second between the last two valid frames, 1/s
  double last_slope = 0.0;               // its image slope, px/px (du/dv)
  double last_intercept_px = 0.0;        // its fitted tape column at the look-ahead row, px
  double yaw_since_valid_rad = 0.0;      // commanded yaw integrated since the last valid frame, rad
  double lost_since_t_s = 0.0;           // first frame without the line in the current dropout, s
  double current_dropout_s = 0.0;        // age of the current dropout, s (0 while tracking)
  int lost_line_events = 0;              // dropouts begun
  int recoveries = 0;                    // dropouts ended by re-acquiring the line
  int timeouts = 0;                      // dropouts that outlived the timeout
  double last_recovery_latency_s = 0.0;  // loss -> re-acquisition of the latest recovery, s
  double max_recovery_latency_s = 0.0;   // largest such latency so far, s
};

struct LineFollowOutput {
  double vx_mps = 0.0;  // Move command, body frame
  double vyaw_rps = 0.0;
  LineFollowMode mode = LineFollowMode::waiting;
  bool fresh = false;              // this step's command came from a new valid frame
  double offset = 0.0;             // the normalised offset the command used (measured or extrapolated)
  double slope = 0.0;              // the image slope the command used (measured or carried)
  std::vector<TrialEvent> events;  // lost_line, line_recovered, info (timeout); almost always empty
};

// One control-loop iteration at time t_s (non-decreasing). `fresh` is this iteration's new camera
// result, or null if no frame arrived since the last step.
LineFollowOutput line_follow_step(const LineFollowParams& params, LineFollowState& state,
                                  const LineMeasurement* fresh, double t_s);

// The control law alone, saturated at max_yaw_rate_rps.
double line_follow_yaw_rate(const LineFollowParams& params, double offset, double offset_rate_ps,
                            double slope);

// Every field required, ranges checked (speeds and rates within the Go2 sport API's limits), unknown
// keys rejected; errors name the field.
LineFollowParams parse_line_follow_params(const JsonObject& o);

}  // namespace s2d
