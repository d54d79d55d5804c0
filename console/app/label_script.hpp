// The labelling verbs of an actions script (script.hpp parses the lines; these check and run them):
//   label-prompt trial=ID                         ask the operator (as when a live trial ends)
//   label key=K | label outcome=NAME | label skip  answer the prompt as the keys / clicks do
//   annotate t0=T0 t1=T1 kind=KIND [text=WORDS]   an interval of the opened trial
//   annotate-point kind=KIND [t=T] [text=WORDS]   a point (default: at cursor A)
//   annotate-edit id=ID [t0= t1= kind= text=]     a new revision of annotation ID
//   annotate-remove id=ID                         a revision that removes it
//   agreement                                     recompute the agreement view
//   open-disagreement trial=ID                    open a trial from the agreement view
// A value with spaces is quoted: text="operator caught it".
#pragma once
#include "console/app/script.hpp"

namespace s2d::console {

// Throws ConfigError "file:line: field: reason" for a bad labelling line; ignores other verbs.
void check_label_step(const ScriptStep& st);
// Runs a labelling line; false if `st` is not one.
bool run_label_step(AppState& s, const ScriptStep& st);

}  // namespace s2d::console
