// The stair traversal state machine (Section 4.4, Figure 6):
// UP -> SUMMIT_STOP -> [SUMMIT_BACK -> SUMMIT_STOP2] -> SUMMIT_SHIFT -> SUMMIT_TURN -> DOWN -> EXIT.
// Pure, on the sub-controller contract (behavior.hpp): on_enter, then step(params, state, inputs) ->
// command + status (succeeded once at EXIT) + events. No clocks, threads or I/O.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "agent/nav/behavior.hpp"
#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/stair_params.hpp"
#include "shared/robot/robot_io.hpp"
#include "shared/trace/sub_states.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

using s2d::StairPhase;
using s2d::to_string;

// Which rule ended UP.
enum class ArrivalReason : std::uint8_t { none, relative, absolute, watchdog };
inline constexpr NameTable<ArrivalReason, 4> kArrivalReasonNames{{"none", "relative", "absolute", "watchdog"}};
inline const char* to_string(ArrivalReason r) { return kArrivalReasonNames.name(r); }

// What the stair machine reads each iteration (all from the robot's own streams).
struct StairInputs {
  double t_s;                       // loop time
  double dt_s;                      // since the machine's previous step (0 on entry)
  double pitch_deg;                 // IMU pitch, + nose down
  double yaw_rad;                   // IMU yaw, unwrapped
  std::array<float, 4> foot_force;  // raw units
  double odom_x_m, odom_y_m;        // odometry position
};

struct StairState {
  StairPhase phase = StairPhase::UP;   // current phase
  double phase_start_t_s = 0.0;        // when the phase began
  double up_start_t_s = 0.0;           // when UP began (minimum climb and watchdog clock)
  // climb cadence
  bool in_burst = true;                // UP: climbing (true) or stopped (false)
  double cadence_start_t_s = 0.0;      // start of the current burst or stop
  // arrival detector
  bool have_filtered = false;          // the pitch low-pass has its first sample
  double filtered_pitch_deg = 0.0;     // deg, the per-iteration low-pass of the IMU pitch the rule reads
  bool have_min = false;               // a settled sample has been seen
  double min_pitch_deg = 0.0;          // deepest settled pitch so far
  double margin_deg = 0.0;             // last settled pitch - min pitch
  bool deep_seen = false;              // min pitch below PITCH_DEEP
  bool in_deep_excursion = false;      // currently below PITCH_DEEP (peak counting)
  int peak_events = 0;                 // deep-pitch excursions counted
  double four_foot_since_t_s = -1.0;   // all four feet above threshold since (gate), -1 = not now
  ArrivalReason arrival = ArrivalReason::none;
  double arrival_t_s = -1.0;           // when UP ended
  int peak_events_at_arrival = 0;
  // stuck guard: odometry samples during climbing time
  std::vector<std::array<double, 3>> climb_track;  // (climbing time s, x, y)
  double climbing_time_s = 0.0;        // time spent in bursts
  bool stuck = false;                  // climb velocity raised
  int stuck_events = 0;
  // after arrival
  double phase_odom_x_m = 0.0, phase_odom_y_m = 0.0;  // odometry at the phase start
  double phase_yaw_rad = 0.0;          // IMU yaw at the phase start
  bool shift_backed_off = false;       // SUMMIT_SHIFT: walked backward (nose-down: front feet over the far edge)
  bool shift_recentring = false;       // SUMMIT_SHIFT: level again after backing off, now re-centring
  double recentre_odom_x_m = 0.0, recentre_odom_y_m = 0.0;  // odometry where re-centring began
  double down_max_pitch_deg = 0.0;     // deepest nose-down in DOWN
  double down_level_since_t_s = -1.0;  // level again since
};

// The stair machine's reading of the robot's streams.
StairInputs stair_inputs(const NavInputs& in);

// Starts UP from here and now.
std::vector<TrialEvent> on_enter(const StairParams& p, StairState& s, const StairInputs& in);
// succeeded on the step after DOWN reached EXIT; never fails (the watchdog forces the summit).
BehaviorOutput step(const StairParams& p, StairState& s, const StairInputs& in);

}  // namespace s2d::nav
