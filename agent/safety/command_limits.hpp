// Every command to the robot passes through here: non-finite values are rejected (the command becomes
// StopMove), finite ones are clamped to the sport API's Move limits (vx [-2.5, 3.8], vy [-1, 1],
// vyaw [-4, 4]). Pure.
#pragma once
#include <string>

#include "shared/robot/robot_io.hpp"

namespace s2d::safety {

struct CheckedCommand {
  SportCommand command;   // what may be sent
  bool rejected = false;  // a value was NaN or infinite: `command` is StopMove
  bool clamped = false;   // a value was outside the API limits and was clamped
  std::string reason;     // names the value when rejected or clamped
};

CheckedCommand check_command(const SportCommand& c);

}  // namespace s2d::safety
