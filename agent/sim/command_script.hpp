// A timed command script for driving the simulator without the agent (`s2d sim`):
// CSV columns t_s,command,vx,vy,vyaw; command one of move, stop, stand, balance, damp; each row
// holds from its time until the next.
#include <string>
#include <vector>

#include "shared/robot/robot_io.hpp"

#pragma once

namespace s2d::sim {

struct ScriptRow {
  double t_s;
  SportCommand command;
};

// Parses and validates a script; throws ConfigError("file:line:column: ...").
std::vector<ScriptRow> load_command_script(const std::string& path);
std::vector<ScriptRow> parse_command_script(const std::string& text, const std::string& origin);

}  // namespace s2d::sim
