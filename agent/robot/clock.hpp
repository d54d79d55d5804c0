// The agent's one time base for receive times, ages and loop scheduling: steady_clock seconds since
// the process started (never jumps with the wall clock).
#pragma once
#include <chrono>

namespace s2d::robot {

using SteadyClock = std::chrono::steady_clock;
SteadyClock::time_point agent_epoch();
inline double to_agent_s(SteadyClock::time_point t) {
  return std::chrono::duration<double>(t - agent_epoch()).count();
}
inline double steady_now_s() {
  return to_agent_s(SteadyClock::now());
}

}  // namespace s2d::robot
