// The upper-level coordinator (Section 3.4, Figure 3): seven states, each authorizing exactly one
// sub-controller; transitions come from sub-controller self-completion or supervisory range checks,
// each emitted as an event with its reason. The task chain is data: the course's route.
// Pure: step(params, state, inputs) -> command + events + telemetry. Every sub-controller is ticked on
// one contract (behavior.hpp); coordinator.cpp lays the states out as a table.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "agent/nav/avoidance.hpp"
#include "agent/nav/corridor_maneuver.hpp"
#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/nav_params.hpp"
#include "agent/nav/stair_traversal.hpp"
#include "shared/course/course.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

struct CoordinatorState {
  UpperState upper = UpperState::LINE_FOLLOW;  // current upper state
  std::size_t route_index = 0;                 // next encounter on the route
  bool sensors_ready = false;                  // every stream has delivered once
  double state_start_t_s = 0.0;                // when the upper state was entered
  int transitions = 0;                         // upper-state transitions so far
  bool finished = false;                       // EXIT reached
  bool failed = false;                         // a sub-controller gave up
  EventReason failure = EventReason::none;     // why, when failed
  std::string failure_mode;                    // failure_mode_text(failure)
  int corridor_signature_readings = 0;         // consecutive range readings with the corridor signature
  double last_range_stamp_s = -1.0;            // to tell fresh range readings
  double prev_t_s = -1.0;                      // the previous iteration's time (the behaviours' dt), s
  bool behavior_entered = false;               // the upper state's behaviour has had its on_enter
  LineFollowState line;                        // LINE_FOLLOW
  AvoidanceState avoidance;                    // AVOIDANCE
  ReacquireState reacquire;                    // LINE_REACQUIRE
  CorridorState corridor;                      // NARROW_CORRIDOR
  StairState stair;                            // STAIR_TRAVERSAL
  int avoid_side = 0;                          // side chosen at OBSTACLE_DETECTED
  double avoid_front_m = 0.0;                  // front range it was chosen on (at a standstill), m
  // results kept for the trial summary
  double corridor_enter_t_s = -1.0, corridor_exit_t_s = -1.0;
  double corridor_min_lateral_m = 1e9;
};

struct CoordinatorOutput {
  SportCommand command;
  std::vector<TrialEvent> events;
  std::uint8_t sub_state = 0;  // the active sub-controller's phase
  float line_offset = 0, line_slope = 0;
  bool line_valid = false;
};

// The route's stair turn (+ left) from the platform's climb and descend sides.
double summit_turn_deg(const Platform& p);

CoordinatorOutput coordinator_step(const NavParams& p, const std::vector<RouteStep>& route,
                                   CoordinatorState& s, const NavInputs& in);

}  // namespace s2d::nav
