// The grammar every console script shares (the operator's --actions and the blind coder's): one action
// a line, `at T_S VERB [WORD] [key=value ...]`, `#` to the end of a line is a comment, and
// key="several words" is one value. Each console checks its own verbs' values after this.
#pragma once
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::console {

struct ActionRule {
  std::set<std::string> required, optional;  // the verb's key=value fields
  bool word = false;                         // takes a positional argument
  bool word_optional = false;                // ... which may be left out
};

struct ActionLine {
  double at_s = 0;     // seconds since the script started
  std::string verb;
  std::string word;    // the positional argument (layout name, file)
  std::map<std::string, std::string> args;
  std::string where;   // "file:line" for errors while running
};

// Every line checked against `rules` before anything runs. Throws ConfigError "file:line: field: reason";
// `what` names the script's actions in the unknown-verb message (e.g. "blind-coding action").
std::vector<ActionLine> parse_action_lines(const std::string& text, const std::string& file,
                                           const std::map<std::string, ActionRule>& rules, std::string_view what);
// The file's text; ConfigError naming the file when it cannot be read.
std::string read_action_file(const std::string& path);
// A finite number, or ConfigError "where: key: 'v' is not a number".
double action_number(const std::string& where, const std::string& key, const std::string& v);

}  // namespace s2d::console
