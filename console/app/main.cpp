// s2d-console: the operator console. Exit codes: 0 done, 1 a runtime failure, 2 a bad value.
#include <fmt/format.h>

#include <iostream>

#include "console/app/actions.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/run_modes.hpp"
#include "shared/core/error.hpp"

using namespace s2d::console;

int main(int argc, char** argv) {
  std::optional<ConsoleOptions> o;
  try {
    o = parse_options(argc, argv);
    if (!o) return 0;
  } catch (const std::exception& e) {
    std::cerr << "s2d-console: " << e.what() << "\n";
    return 2;
  }
  try {
    if (o->bench) return run_bench(*o);
    if (o->blind) return run_blind(*o);
    if (o->bench_live) return run_bench_live(*o);
    std::optional<ScriptRunner> script;
    if (!o->actions.empty()) script.emplace(load_script(o->actions));
    AppState s = open_app(o->db, o->layout_dir);
    s.labelling.operator_name = o->operator_name;
    if (o->domain) join_domain(s, *o->domain, o->iface, o->console_id);
    if (o->trial) select_trial(s, *o->trial);
    if (!o->layout.empty()) {
      try {
        set_layout(s, o->layout);
      } catch (const s2d::ConfigError& e) {
        throw s2d::ConfigError(fmt::format("--layout: {}", e.what()));
      }
    }
    if (o->at_s) {
      wait_loaded(s);
      const auto ext = trial_extent(s);
      if (*o->at_s < ext.min || *o->at_s > ext.max)
        throw s2d::ConfigError(fmt::format("--at: {} s is outside trial {}'s time {:.3f}..{:.3f} s", *o->at_s,
                                           *o->trial, ext.min, ext.max));
      set_cursor(s, *o->at_s);
    }
    return o->headless ? run_headless(s, *o, std::move(script)) : run_window(s, *o, std::move(script));
  } catch (const s2d::ConfigError& e) {
    std::cerr << "s2d-console: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "s2d-console: " << e.what() << "\n";
    return 1;
  }
}
