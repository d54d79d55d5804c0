// `s2d params --list`: every parameter as declared (name, type, unit, default, valid range, meaning),
// the navigation parameters (params.json) and the simulated robot's (robot.json), as text or JSON.
// The declarations are the X-macro tables the structs and the loaders are generated from, so this list
// is what the loaders accept.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "agent/nav/nav_params.hpp"
#include "agent/sim/robot_model.hpp"
#include "console/cli/cli_util.hpp"

namespace s2d::cli {
namespace {

struct ParamsOptions {
  bool list = false;
  bool json = false;
  std::string which = "all";  // nav | robot | all
};

std::string range_text(const ParamInfo& p) {
  switch (p.type) {
    case ParamType::boolean: return "true|false";
    case ParamType::choice: {
      std::string s;
      for (const auto& c : p.choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
    case ParamType::vec3: return fmt::format("[{}, {}] each", p.lo, p.hi);
    default: return fmt::format("[{}, {}]", p.lo, p.hi);
  }
}

nlohmann::ordered_json to_json(const ParamInfo& p, const char* file) {
  nlohmann::ordered_json j{{"key", p.key}, {"file", file}, {"type", to_string(p.type)}, {"unit", p.unit}};
  if (p.type == ParamType::choice) j["default"] = p.default_text;
  else if (p.type == ParamType::real) j["default"] = nlohmann::json::parse(p.default_text).get<double>();
  else j["default"] = nlohmann::ordered_json::parse(p.default_text);
  if (p.type == ParamType::choice) j["choices"] = p.choices;
  if (p.type == ParamType::real || p.type == ParamType::integer || p.type == ParamType::vec3) {
    j["min"] = p.lo;
    j["max"] = p.hi;
  }
  j["meaning"] = p.meaning;
  return j;
}

void print_text(const std::vector<ParamInfo>& list, const char* title) {
  std::size_t key_w = 3, unit_w = 4, def_w = 7, range_w = 5;
  for (const auto& p : list) {
    key_w = std::max(key_w, p.key.size());
    unit_w = std::max(unit_w, p.unit.size());
    def_w = std::max(def_w, p.default_text.size());
    range_w = std::max(range_w, range_text(p).size());
  }
  std::cout << title << " (" << list.size() << " parameters)\n";
  std::cout << fmt::format("  {:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", "key", key_w, "unit", unit_w, "default", def_w,
                           "range", range_w, "meaning");
  for (const auto& p : list)
    std::cout << fmt::format("  {:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", p.key, key_w, p.unit.empty() ? "-" : p.unit,
                             unit_w, p.default_text, def_w, range_text(p), range_w, p.meaning);
}

void run(const ParamsOptions& o) {
  if (!o.list) throw UsageError("s2d params: nothing to do (use --list, optionally with --json)");
  const bool nav = o.which != "robot", robot = o.which != "nav";
  if (o.json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    if (nav)
      for (const auto& p : nav::nav_param_list()) out.push_back(to_json(p, "params.json"));
    if (robot)
      for (const auto& p : sim::robot_param_list()) out.push_back(to_json(p, "robot.json"));
    std::cout << out.dump(2) << "\n";
    return;
  }
  if (nav) print_text(nav::nav_param_list(), "Navigation parameters (assets/params.json, s2d run --params/--set)");
  if (nav && robot) std::cout << "\n";
  if (robot) print_text(sim::robot_param_list(), "Simulated robot (assets/robot.json, s2d run --robot-file)");
}

const CommandRegistration kParams(32, [](CLI::App& app, CommandResult&) {
  auto o = std::make_shared<ParamsOptions>();
  auto* c = app.add_subcommand("params", "List every parameter: name, unit, default, valid range, meaning");
  c->add_flag("--list", o->list, "List the declared parameters");
  c->add_flag("--json", o->json, "As a JSON array (key, file, type, unit, default, min/max or choices, meaning)");
  c->add_option("--of", o->which, "Which: nav (params.json) | robot (robot.json) | all")
      ->check(CLI::IsMember({"nav", "robot", "all"}));
  c->callback([o] { run(*o); });
});

}  // namespace
}  // namespace s2d::cli
