#include "agent/robot/clock.hpp"

namespace s2d::robot {

SteadyClock::time_point agent_epoch() {
  static const SteadyClock::time_point epoch = SteadyClock::now();
  return epoch;
}

}  // namespace s2d::robot
