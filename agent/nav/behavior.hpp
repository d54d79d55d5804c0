// The one contract of every sub-controller (line following, avoidance, re-acquisition, the corridor
// maneuver, the stair traversal), after BehaviorTree.CPP's StatefulActionNode:
//   on_enter(params, state, inputs) -> events   the first tick of the behaviour: initialise its
//                                           state from what the robot reads now (then step is
//                                           called on the same tick);
//   step(params, state, inputs) -> output   one tick: command, status, events.
// inputs.dt_s is the time since the behaviour's previous step (0 on the tick it is entered): no
// sub-controller keeps its own clock or a `started` flag. The coordinator enters a behaviour once
// per upper state and reads only the status to decide what follows.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/core/name_table.hpp"
#include "shared/robot/robot_io.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

enum class Status : std::uint8_t { running, succeeded, failed };
inline constexpr NameTable<Status, 3> kStatusNames{{"running", "succeeded", "failed"}};
inline const char* to_string(Status s) { return kStatusNames.name(s); }

struct BehaviorOutput {
  SportCommand command;
  Status status = Status::running;
  EventReason reason = EventReason::none;  // why it succeeded or failed (the coordinator's transition reason)
  std::vector<TrialEvent> events;
};

// One tick of a behaviour on the contract: on_enter first (with dt 0) unless `entered`, then step; the
// output's events are on_enter's followed by step's.
template <class Params, class State, class Inputs>
BehaviorOutput tick_behavior(const Params& p, State& s, Inputs in, bool& entered) {
  std::vector<TrialEvent> entry;
  if (!entered) {
    entered = true;
    in.dt_s = 0.0;
    entry = on_enter(p, s, in);
  }
  BehaviorOutput b = step(p, s, in);
  if (!entry.empty()) b.events.insert(b.events.begin(), entry.begin(), entry.end());
  return b;
}

}  // namespace s2d::nav
