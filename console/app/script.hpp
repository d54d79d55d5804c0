// Timed scripts of UI actions (`--actions FILE`): one action a line, `at T_S VERB [key=value ...]`,
// '#' starts a comment. Every line is parsed and validated before anything runs; errors name the
// file, the line and the field. Verbs:
//   select trial=ID            cursor t=T            cursor2 t=T | cursor2 off
//   zoom t0=T0 t1=T1           pan dt=DT             fit
//   layout NAME                save-layout NAME|FILE.json
//   panel-y panel=ID min=LO max=HI | panel-y panel=ID auto
//   panel panel=ID visible=true|false
//   filter [campaign= kind= cadence= status= rate= seed= source= outcome=]   (no fields: clear)
//   sort by=KEY [order=asc|desc]
//   screenshot FILE.png        wait (until the opened trial has loaded)      quit
//   filter ... disagreements=true|false
// The labelling verbs (label-prompt, label, annotate, annotate-point, annotate-edit, annotate-remove,
// agreement, open-disagreement) are described and run in label_script.hpp.
// Live (with --domain; refused with "needs --domain" otherwise):
//   start [kind= cadence= rate= margin= maneuver= speed= seed= set=a.b=v,c.d=w campaign= cell=]
//   estop    clear (the script line is the confirm)    stop    follow on|off
//   stall ms=N (the UI thread blocks N ms)    wait-trial [timeout=S] (until the live trial is in the store)
//   wait-agent [timeout=S] (until an agent's status came and it reads our commands)
//   wait-live t=S [timeout=S] (until the live trial on screen reaches trial time S, or ends)
//   overlay-zoom t0= t1=    overlay-pan dt=    overlay-reset   (the overlay's own view)
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "console/app/action_lines.hpp"
#include "console/app/app_state.hpp"

namespace s2d::console {

using ScriptStep = ActionLine;  // action_lines.hpp

// Throws ConfigError "file:line: field: reason".
std::vector<ScriptStep> parse_script(const std::string& text, const std::string& file);
std::vector<ScriptStep> load_script(const std::string& path);

class ScriptRunner {
 public:
  using Screenshot = std::function<void(const std::string& path)>;
  explicit ScriptRunner(std::vector<ScriptStep> steps) : steps_(std::move(steps)) {}
  // Runs every step due at `now_s`. A screenshot waits for the opened trial to load first, then
  // calls `shot` (which renders and writes the frame). Errors rethrown with the step's file:line.
  void run_due(AppState& s, double now_s, const Screenshot& shot);
  bool done() const { return next_ >= steps_.size(); }
  double next_at() const { return done() ? 0 : steps_[next_].at_s; }

 private:
  std::vector<ScriptStep> steps_;
  std::size_t next_ = 0;
};

void run_step(AppState& s, const ScriptStep& step, const ScriptRunner::Screenshot& shot);

}  // namespace s2d::console
