// Open-space avoidance and line re-acquisition (Section 4.2): a constant-radius arc away from the
// side with less clearance until the front range recovers; then LINE_REACQUIRE walks past the
// obstacle and arcs back towards the line until the camera confirms it. Pure step functions.
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

struct AvoidanceState {
  bool started = false;
  int side = 0;                 // +1 arc to the left, -1 to the right
  double start_yaw_rad = 0.0;   // IMU yaw at the start
  double start_t_s = 0.0;
  bool done = false;
};

struct AvoidanceOutput {
  SportCommand command;
  std::vector<TrialEvent> events;
  bool done = false;
};

// `side` is chosen by the coordinator from the ranges when the obstacle is detected.
AvoidanceOutput avoidance_step(const AvoidanceParams& p, AvoidanceState& s, const NavInputs& in);

enum class ReacquirePhase : std::uint8_t { PASS, ARC_BACK, SEARCH_STRAIGHT, FOUND, FAILED };
const char* to_string(ReacquirePhase p);

struct ReacquireState {
  bool started = false;
  ReacquirePhase phase = ReacquirePhase::PASS;
  int turn_sign = 0;            // direction of the arc back (+ left), 0 = no preference (search ahead)
  double start_t_s = 0.0;
  double phase_yaw_rad = 0.0;
  double phase_odom_x_m = 0.0, phase_odom_y_m = 0.0;
  int confirmed = 0;            // consecutive valid frames
};

struct ReacquireOutput {
  SportCommand command;
  std::vector<TrialEvent> events;
  bool found = false;
  bool failed = false;
};

ReacquireOutput reacquire_step(const ReacquireParams& p, ReacquireState& s, const NavInputs& in, double min_confidence);

}  // namespace s2d::nav
