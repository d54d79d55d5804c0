// Open-space avoidance and line re-acquisition (Section 4.2): a constant-radius arc away from the
// side with less clearance until the front range recovers; then LINE_REACQUIRE brings the robot back
// onto the line beyond the obstacle and confirms it with the camera. Pure, both on the sub-controller
// contract (behavior.hpp): avoidance succeeds when its arc is done; re-acquisition succeeds when the
// camera confirms the line and fails at its timeout.
//
// The detour is planned once, at a standstill, from the front range d to the obstacle's face and the
// robot's footprint (length L, width W, plus a clearance), for the largest obstacle it is built for
// (half-width b, depth D: the 1-D ranges measure neither). In the robot's frame at the stop (x along
// the line, y towards the side it leaves to):
//   1. arc away, radius R_A, about C_A = (0, R_A). Every point of the footprint stays within
//      sqrt(L'^2 + (R_A + W')^2) of C_A (L' = L/2 + c, W' = W/2 + c), and the face's nearest point is
//      sqrt(d^2 + (R_A - b)^2) away, so the whole circle clears the obstacle when
//      R_A <= (d^2 + b^2 - L'^2 - W'^2) / (2 (W' + b)).
//   2. straight along the inner tangent to circle B;
//   3. arc back around the obstacle's centre (d + D/2, 0) with radius R_B = its circumradius + W': the
//      footprint's inner side stays R_B - W' from the centre, outside the obstacle;
//   4. the mirror image of 1-2 beyond it (straight, then an arc of radius R_A) lands the robot back on
//      the line heading along it, 2 (d + D/2) beyond the stop.
// Arcs are closed on the IMU yaw, the first straight on odometry distance with the heading held on the
// IMU; the return straight ends on the odometry's lateral offset from the line (in the stop's frame, along
// the line's heading), where the last arc brings the robot onto the line; then it walks on, steering onto
// the line by odometry, until the camera confirms it.
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/behavior.hpp"
#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/nav_params.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

// The planned detour (see above); angles relative to the heading at the stop.
struct AvoidancePlan {
  int side = 0;                  // +1 = leave to the left, -1 = to the right
  double front_m = 0.0;          // front range at the stop (body origin to the face), m
  double away_radius_m = 0.0;    // R_A, m
  double around_radius_m = 0.0;  // R_B, m
  double tangent_deg = 0.0;      // heading of the straights, deg (away from the line)
  double straight_m = 0.0;       // length of each straight, m
  double start_yaw_rad = 0.0;    // the line's heading in the IMU frame (the line follower's leg
                                 // heading if known, else the IMU yaw at the stop), rad
  double start_odom_x_m = 0.0;   // odometry at the stop: the frame the return is closed in, m
  double start_odom_y_m = 0.0;
  bool clearance_guaranteed = true;  // false if R_A had to be clamped up or the tangent does not exist
};

// Pure geometry: the plan for a stop `front_m` from the face, leaving to `side`.
// `start_yaw_rad` is the line's heading, `robot_yaw_rad` the robot's (both IMU frame).
AvoidancePlan plan_avoidance(const AvoidanceParams& p, const ReacquireParams& r, double front_m, int side,
                             double start_yaw_rad, double robot_yaw_rad);

struct AvoidanceState {
  int side = 0;          // +1 arc to the left, -1 to the right (set by the coordinator)
  double front_m = 0.0;  // front range at the standstill the side was chosen on (set by the coordinator), m
  double line_yaw_rad = 0.0;    // the line's heading in the IMU frame (set by the coordinator) ...
  bool line_yaw_known = false;  // ... if the line follower knew it
  AvoidancePlan plan;           // made on entry
  double turned_deg = 0.0;      // heading turned away so far, deg
  double start_t_s = 0.0;
};

// `side`, `front_m` and the line's heading are set by the coordinator when the obstacle is detected;
// on_enter plans the detour from them (reads p.avoidance and p.reacquire).
std::vector<TrialEvent> on_enter(const NavParams& p, AvoidanceState& s, const NavInputs& in);
BehaviorOutput step(const NavParams& p, AvoidanceState& s, const NavInputs& in);

enum class ReacquirePhase : std::uint8_t { PASS, ARC_BACK, SEARCH_STRAIGHT, FOUND, FAILED, RETURN, ALIGN };
inline constexpr NameTable<ReacquirePhase, 7> kReacquirePhaseNames{
    {"PASS", "ARC_BACK", "SEARCH_STRAIGHT", "FOUND", "FAILED", "RETURN", "ALIGN"}};
inline const char* to_string(ReacquirePhase p) { return kReacquirePhaseNames.name(p); }

struct ReacquireState {
  ReacquirePhase phase = ReacquirePhase::PASS;
  bool planned = false;          // returning along an avoidance plan (else: search straight ahead)
  AvoidancePlan plan;            // the detour being completed
  double away_turned_deg = 0.0;  // how far the arc away actually turned, deg
  int turn_sign = 0;             // direction of the arc back (+ left), 0 = no preference (search ahead)
  double start_t_s = 0.0;
  double phase_yaw_rad = 0.0;   // IMU yaw when the phase began
  double target_yaw_rad = 0.0;  // heading the phase closes on or holds
  double phase_odom_x_m = 0.0, phase_odom_y_m = 0.0;
  int confirmed = 0;  // consecutive valid frames
};

// `planned`, `plan`, `away_turned_deg` and `turn_sign` are set by the coordinator (from the avoidance
// it follows, if any). Reads p.avoidance, p.reacquire and p.line_follow.min_confidence.
std::vector<TrialEvent> on_enter(const NavParams& p, ReacquireState& s, const NavInputs& in);
BehaviorOutput step(const NavParams& p, ReacquireState& s, const NavInputs& in);

}  // namespace s2d::nav
