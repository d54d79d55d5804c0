// `s2d sim`: drive the simulated Go2 from a timed command script and write every sensor channel
// and the ground truth, without the agent.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "agent/sim/sim_trace.hpp"
#include "agent/trial/trial_options.hpp"
#include "console/cli/cli_util.hpp"
#include "shared/core/error.hpp"

namespace s2d::cli {
namespace {

struct SimOptions {
  std::string course = "stair";
  std::string commands;
  std::string out;
  std::uint64_t seed = 1;
  double rate_hz = 100.0;
  double duration_s = -1.0;
  double resend_hz = 10.0;
  std::string course_file = default_course_file();
  std::string robot_file = sim::default_robot_file();
};

void run(const SimOptions& o) {
  require_readable_file("--commands", o.commands);
  require_readable_file("--course-file", o.course_file);
  require_readable_file("--robot-file", o.robot_file);
  require_writable_target("--out", o.out);
  require_range("--rate", o.rate_hz, 1.0, 500.0);
  require_range("--resend-hz", o.resend_hz, 0.0, 500.0);
  const auto script = sim::load_command_script(o.commands);
  const double duration = o.duration_s >= 0 ? o.duration_s : script.back().t_s + 2.0;
  require_range("--duration", duration, 0.002, 3600.0);
  const sim::SimModel model = sim::load_sim_model(o.course_file, o.course, o.robot_file);
  std::vector<TrialEvent> events;
  const auto rows = sim::run_script(model, script, {o.rate_hz, duration, o.resend_hz, o.seed}, &events);
  std::ofstream out(o.out);
  if (!out) throw UsageError(fmt::format("--out {}: cannot write", o.out));
  sim::write_trace_csv(out, rows);
  out.close();
  if (!out) throw UsageError(fmt::format("--out {}: write failed", o.out));
  const auto& last = rows.back().truth;
  std::cout << fmt::format("s2d sim: {} rows, {:.2f} s simulated on course '{}' (seed {}) -> {}\n", rows.size(),
                           duration, o.course, o.seed, o.out);
  std::cout << fmt::format("  final pose x={:.3f} y={:.3f} yaw={:.1f} deg, on_top={}, fall={}\n", last.x_m, last.y_m,
                           last.yaw_deg, int(last.on_top), int(last.fall));
  for (const auto& e : events) std::cout << fmt::format("  {:8.3f} s {}: {}\n", e.t_s, to_string(e.kind), e.detail);
}

const CommandRegistration reg(20, [](CLI::App& app, CommandResult&) {
  auto o = std::make_shared<SimOptions>();
  auto* c = app.add_subcommand("sim", "Drive the simulated Go2 from a command script; write sensors and ground truth");
  c->add_option("--course", o->course, "Course: e2e | line | corridor | stair")
      ->required()
      ->check(CLI::IsMember(trial::trial_kinds()));
  c->add_option("--commands", o->commands, "Command script CSV: t_s,command,vx,vy,vyaw (move|stop|stand|balance|damp)")
      ->required();
  c->add_option("--out", o->out, "Trace CSV to write")->required();
  c->add_option("--seed", o->seed, "Trial seed (approach offset, gait phase, slip, noise)");
  c->add_option("--rate", o->rate_hz, "Trace rows per second (1..500, default 100)");
  c->add_option("--duration", o->duration_s, "Simulated seconds (default: last command time + 2 s)");
  c->add_option("--resend-hz", o->resend_hz, "Re-send a held move row at this rate (0 = once; default 10)");
  c->add_option("--course-file", o->course_file, "Course description (default: the shipped assets/course.json)");
  c->add_option("--robot-file", o->robot_file, "Robot description (default: the shipped assets/robot.json)");
  c->callback([o] { run(*o); });
});

}  // namespace
}  // namespace s2d::cli
