// Timed scripts for the blind coder's console (`--blind --actions FILE`), in the same line format as
// the console's scripts: `at T_S VERB [key=value ...]`, '#' starts a comment, every line validated
// before anything runs, errors naming file:line and the field. Verbs:
//   play    pause    step [n=1] (negative: back)    seek t=S (since the video's first frame)
//   code outcome=NAME    next (skip)    previous    screenshot FILE.png    quit
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "console/app/action_lines.hpp"
#include "console/app/blind_state.hpp"

namespace s2d::console {

using BlindStep = ActionLine;  // action_lines.hpp

std::vector<BlindStep> parse_blind_script(const std::string& text, const std::string& file);
std::vector<BlindStep> load_blind_script(const std::string& path);

class BlindScriptRunner {
 public:
  using Screenshot = std::function<void(const std::string& path)>;
  explicit BlindScriptRunner(std::vector<BlindStep> steps) : steps_(std::move(steps)) {}
  // Runs every step due at now_s; errors rethrown with the step's file:line.
  void run_due(BlindSession& s, double now_s, const Screenshot& shot);
  bool done() const { return next_ >= steps_.size(); }

 private:
  std::vector<BlindStep> steps_;
  std::size_t next_ = 0;
};

}  // namespace s2d::console
