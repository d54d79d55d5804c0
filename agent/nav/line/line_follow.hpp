// The line-following module's control half (paper Section 4.1): a PD law on yaw rate at constant
// forward speed, and lost-line recovery that carries the last valid line (intercept and slope) forward
// to extrapolate it during a dropout, up to a timeout. Pure step function: sensor result, the robot's
// own motion (IMU yaw, odometry) and time in, command and events out; all memory lives in the caller's
// LineFollowState.
//
// The camera runs at its own rate: a null measurement means "no new frame this iteration", never
// "line lost". A dropout begins at the first fresh frame without a valid line and ends at the first
// fresh frame with one; its duration is the recovery latency.
//
// Corners (beyond the paper, which documents no corner behaviour): the camera sees the floor only from
// ~0.48 m ahead of the body origin, so a tape that turns 90 deg leaves the view before the robot reaches
// the corner, and a PD law on the vanishing line would cut the corner by half a metre. The detector
// reports the corner (side, distance ahead); the follower keeps following the stem, then walks the
// remaining distance blind on odometry, holding the incoming leg's heading on the IMU yaw, and turns
// by the corner's angle closed on the IMU yaw at a low forward speed (vx >= 0.02 m/s, so the gait does
// not switch, Section 4.3) — a near-pivot that leaves the camera on the new leg even when that leg is
// shorter than the blind zone (the zigzag's 0.54 m legs). A corner is a planned blind stretch, not a
// dropout: it raises no lost_line event; a frame that still shows no line after the turn does.
//
// Why the derivative acts on the offset's rate and the image slope has its own (default zero) gain: with
// the camera pitched 35 deg down the tape's image slope is dominated by perspective convergence toward
// the vanishing point — a tape parallel to the robot but to its left leans RIGHT going up the image —
// so the slope mostly measures the lateral offset, with the opposite sign, and a positive slope gain
// would cancel part of the proportional term (tests/line: geometry-checked slopes).
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/behavior.hpp"
#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/line/line_param_table.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/trace/trace.hpp"

namespace s2d {

struct LineFollowParams {
  // One member per row of the table, initialised to its declared default.
  S2D_LINE_FOLLOW_PARAMS(S2D_PARAM_MEMBER)
};

enum class LineFollowMode : std::uint8_t {
  waiting = 0,          // no valid line seen yet: stand still
  tracking = 1,         // steering on the most recent valid frame
  extrapolating = 2,    // dropout shorter than the timeout: steering on the carried-forward line
  lost = 3,             // dropout longer than the timeout: stopped, the coordinator decides
  corner_approach = 4,  // the stem has left the view: blind on to the corner, heading held on the IMU
  corner_turn = 5,      // turning onto the new leg, closed on the IMU yaw
  corner_exit = 6,      // turn done, waiting for the first frame on the new leg
};
inline constexpr NameTable<LineFollowMode, 7> kLineFollowModeNames{
    {"waiting", "tracking", "extrapolating", "lost", "corner_approach", "corner_turn", "corner_exit"}};
inline const char* to_string(LineFollowMode m) { return kLineFollowModeNames.name(m); }

// The robot's own motion, as its sensors report it.
struct LineFollowMotion {
  double yaw_rad = 0.0;   // IMU yaw (any fixed origin), CCW, rad
  double odom_x_m = 0.0;  // odometry position (only its increments are used: distance walked), m
  double odom_y_m = 0.0;
};

struct LineFollowState {
  LineFollowMode mode = LineFollowMode::waiting;  // what the last step did
  bool has_prev_step = false;                     // prev_* are meaningful
  double prev_step_t_s = 0.0;                     // time of the previous step, s
  double prev_odom_x_m = 0.0;                     // odometry at the previous step, m
  double prev_odom_y_m = 0.0;
  double travelled_m = 0.0;              // distance walked since the first step (odometry), m
  double cmd_vx_mps = 0.0;               // command of the previous step, held until a new frame, m/s
  double cmd_vyaw_rps = 0.0;             // rad/s
  double last_valid_t_s = 0.0;           // time of the last valid frame, s
  double last_offset = 0.0;              // its normalised offset (+ left)
  double last_offset_rate_ps = 0.0;      // offset change per second between the last two valid frames, 1/s
  double last_slope = 0.0;               // its image slope, px/px (du/dv)
  double last_intercept_px = 0.0;        // its fitted tape column at the look-ahead row, px
  double yaw_at_valid_rad = 0.0;         // IMU yaw when the carried-forward line was valid, rad
  double yaw_since_valid_rad = 0.0;      // the robot's yaw since then, rad
  double lost_since_t_s = 0.0;           // first frame without the line in the current dropout, s
  double current_dropout_s = 0.0;        // age of the current dropout, s (0 while tracking)
  int lost_line_events = 0;              // dropouts begun
  int recoveries = 0;                    // dropouts ended by re-acquiring the line
  int timeouts = 0;                      // dropouts (or corners) that outlived their timeout
  double last_recovery_latency_s = 0.0;  // loss -> re-acquisition of the latest recovery, s
  double max_recovery_latency_s = 0.0;   // largest such latency so far, s
  // The leg being followed and the corner ahead.
  bool leg_yaw_known = false;        // leg_yaw_rad is meaningful
  double leg_yaw_rad = 0.0;          // the tape's direction in the IMU frame (smoothed), rad
  int corner_side = 0;               // pending corner: +1 left, -1 right, 0 none
  double corner_at_m = 0.0;          // travelled_m at which the robot reaches it, m
  double corner_seen_t_s = 0.0;      // when it was first seen, s (timeout)
  double turn_target_yaw_rad = 0.0;  // IMU yaw the turn closes on, rad
  int corners_taken = 0;             // turns completed
  // What the last step steered on (telemetry).
  double used_offset = 0.0;  // normalised offset, measured or extrapolated
  double used_slope = 0.0;   // image slope
  bool used_fresh = false;   // from a new valid frame
};

struct LineFollowOutput {
  double vx_mps = 0.0;  // Move command, body frame
  double vyaw_rps = 0.0;
  LineFollowMode mode = LineFollowMode::waiting;
  bool fresh = false;              // this step's command came from a new valid frame
  double offset = 0.0;             // the normalised offset the command used (measured or extrapolated)
  double slope = 0.0;              // the image slope the command used (measured or carried)
  std::vector<TrialEvent> events;  // lost_line, line_recovered, sub_transition (corners), info (timeout)
};

// One control-loop iteration at time t_s (non-decreasing). `fresh` is this iteration's new camera
// result, or null if no frame arrived since the last step.
LineFollowOutput line_follow_step(const LineFollowParams& params, LineFollowState& state,
                                  const LineMeasurement* fresh, const LineFollowMotion& motion, double t_s);

// The line follower on the sub-controller contract (agent/nav/behavior.hpp).
struct LineFollowInputs {
  double t_s = 0.0;                       // loop time, s
  double dt_s = 0.0;                      // since the previous step (0 on entry), s
  const LineMeasurement* line = nullptr;  // fresh camera result, or null
  LineFollowMotion motion;
};
// Starts from the robot's current odometry (distance walked counts from here).
std::vector<TrialEvent> on_enter(const LineFollowParams& p, LineFollowState& s, const LineFollowInputs& in);
// line_follow_step's command as a Move (StopMove while waiting for the line or after losing it);
// failed once the line is lost (reason line_lost); it never succeeds by itself: the route decides
// where a line ends.
nav::BehaviorOutput step(const LineFollowParams& p, LineFollowState& s, const LineFollowInputs& in);

// The control law alone, saturated at max_yaw_rate_rps.
double line_follow_yaw_rate(const LineFollowParams& params, double offset, double offset_rate_ps,
                            double slope);

// Every field required, ranges checked (speeds and rates within the Go2 sport API's limits), unknown
// keys rejected; errors name the field.
LineFollowParams parse_line_follow_params(const JsonObject& o);

}  // namespace s2d
