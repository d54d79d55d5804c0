// `s2d run`: one trial in lockstep with the simulated Go2; prints its summary.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/trace_csv.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"
#include "agent/sim/robot_model.hpp"
#include "console/cli/cli_util.hpp"

namespace s2d::cli {
namespace {

struct RunOptions {
  trial::TrialOptions trial;
  std::string trace;
  bool json = false;
  bool events = false;
  double max_duration_s = -1;
};

void print_summary(const trial::TrialSummary& s) {
  std::cout << fmt::format("trial {} seed {}: {} in {:.2f} s, {} transitions{}\n", to_string(s.trial), s.seed,
                           s.success ? "SUCCESS" : "FAILURE", s.duration_s, s.transitions,
                           s.failure_mode.empty() ? "" : " (" + s.failure_mode + ")");
  if (s.trial == TrialKind::stair || s.trial == TrialKind::e2e)
    std::cout << fmt::format("  stair: truth {}, arrival {} at {:.2f} s, min pitch {:.1f} deg, max nose-down {:.1f} deg, "
                             "four-foot dwell {:.2f} s, trace criterion {}\n",
                             s.truth_outcome.value_or("-"), s.arrival_rule,
                             s.stair.arrival_t_s >= 0 ? s.stair.arrival_t_s - s.stair.stair_start_t_s : -1.0,
                             s.stair.min_pitch_deg, s.stair.max_nose_down_deg, s.stair.four_foot_dwell_s,
                             s.stair.overshoot ? "overshoot" : "no overshoot");
  if ((s.trial == TrialKind::corridor || s.trial == TrialKind::e2e) && s.corridor.seen)
    std::cout << fmt::format("  corridor: {:.2f} s, contact {}, max penetration {:.3f} m, min lateral {:.3f} m, exit "
                             "heading error {:.2f} deg, peak deviation {:.2f} deg\n",
                             s.corridor.corridor_time_s, s.corridor.wall_contact ? "yes" : "no",
                             s.corridor.max_penetration_m, s.corridor.min_lateral_range_m,
                             s.corridor.exit_heading_error_deg, s.corridor.peak_heading_deviation_deg);
  if (s.trial == TrialKind::line || s.trial == TrialKind::e2e)
    std::cout << fmt::format("  line: traversal {:.2f} s, lost-line events {}, max recovery {:.2f} s\n",
                             s.line.traversal_time_s, s.line.lost_line_events, s.line.max_recovery_s);
}

// The exit code: kExitFailure when the trial did not succeed.
int run(RunOptions& o) {
  auto& t = o.trial;
  if (t.rate_hz) require_range("--rate", *t.rate_hz, 0.5, 1000.0);
  if (t.speed_mps) require_range("--speed", *t.speed_mps, 0.01, 3.8);
  if (t.margin_deg) require_range("--margin", *t.margin_deg, 0.1, 89.0);
  for (const auto& f : t.param_files) require_readable_file("--params", f);
  if (t.course_file.empty()) t.course_file = default_course_file();
  if (t.robot_file.empty()) t.robot_file = sim::default_robot_file();
  require_readable_file("--course-file", t.course_file);
  require_readable_file("--robot-file", t.robot_file);
  if (!o.trace.empty()) require_writable_target("--trace", o.trace);
  const nav::NavParams params = trial::resolve_params(t);
  const trial::SimWorld world = trial::load_sim_world(t.course_file, to_string(t.kind), t.robot_file);
  trial::LockstepOptions lo;
  lo.seed = t.seed;
  lo.max_duration_s = o.max_duration_s > 0 ? o.max_duration_s : trial::default_max_duration_s(t.kind);
  lo.camera = trial::kind_uses_camera(t.kind);
  const trial::TrialRecord rec = trial::run_lockstep_trial(world, params, lo, t.kind);
  const trial::TrialSummary sum = trial::summarize(rec);
  if (!o.trace.empty()) {
    std::ofstream out(o.trace);
    if (!out) throw UsageError(fmt::format("--trace {}: cannot write", o.trace));
    trial::write_trial_trace_csv(out, rec);
  }
  if (o.json) {
    std::cout << trial::to_json(sum).dump() << "\n";
  } else {
    print_summary(sum);
    if (o.events)
      for (const auto& e : rec.events) std::cout << fmt::format("  {:8.3f} {}: {}\n", e.t_s, to_string(e.kind), e.detail);
  }
  return sum.success ? kExitOk : kExitFailure;
}

const CommandRegistration reg(30, [](CLI::App& app, CommandResult& result) {
  auto o = std::make_shared<RunOptions>();
  auto* c = app.add_subcommand("run", "Run one trial in lockstep with the simulated Go2 and print its summary");
  c->add_option_function<std::string>(
       "--trial", [o](const std::string& k) { o->trial.kind = trial::trial_kind(k); },
       "Trial kind: e2e | line | corridor | stair")
      ->required()
      ->check(CLI::IsMember(trial::trial_kinds()));
  c->add_option("--seed", o->trial.seed, "Trial seed")->required();
  c->add_option("--cadence", o->trial.cadence, "Stair climb cadence: settle | continuous")
      ->check(CLI::IsMember({"settle", "continuous"}));
  c->add_option("--rate", o->trial.rate_hz, "Imposed control-loop rate, Hz");
  c->add_option("--speed", o->trial.speed_mps, "Stair climb speed VX_UP, m/s");
  c->add_option("--margin", o->trial.margin_deg, "Stair recovery margin PITCH_RECOVERY, deg");
  c->add_option("--maneuver", o->trial.maneuver, "Corridor maneuver: split | inplace")
      ->check(CLI::IsMember({"split", "inplace"}));
  c->add_option("--params", o->trial.param_files, "Parameter override file (JSON, repeatable)");
  c->add_option("--set", o->trial.settings, "Parameter override section.key=value (repeatable)");
  c->add_option("--base-params", o->trial.base_params_file, "Base parameter file (default: assets/params.json)");
  c->add_option("--course-file", o->trial.course_file, "Course description (default: assets/course.json)");
  c->add_option("--robot-file", o->trial.robot_file, "Robot description (default: assets/robot.json)");
  c->add_option("--max-duration", o->max_duration_s, "Stop the trial after this many simulated seconds");
  c->add_option("--trace", o->trace, "Write every loop iteration and the ground truth to this CSV");
  c->add_flag("--json", o->json, "Print one JSON object");
  c->add_flag("--events", o->events, "Also print every event");
  c->callback([o, &result] { result.exit_code = run(*o); });
});

}  // namespace
}  // namespace s2d::cli
