// One corridor trial in lockstep on the shipped course, robot and parameters (or another robot
// file): shared by test_corridor_trial and bench_corridor_trial.
#pragma once
#include <cstdint>
#include <string>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"

namespace s2d::test {

struct CorridorRun {
  trial::TrialRecord record;
  trial::TrialSummary summary;
};

// `robot_file`: empty for the shipped assets/robot.json.
inline CorridorRun run_corridor(const std::string& maneuver, std::uint64_t seed,
                               const std::string& robot_file = "") {
  trial::TrialOptions t;
  t.kind = TrialKind::corridor;
  t.seed = seed;
  t.maneuver = maneuver;
  t.course_file = std::string(S2D_ASSETS_DIR) + "/course.json";
  t.robot_file = std::string(S2D_ASSETS_DIR) + "/robot.json";
  if (!robot_file.empty()) t.robot_file = robot_file;
  t.base_params_file = std::string(S2D_ASSETS_DIR) + "/params.json";
  const nav::NavParams params = trial::resolve_params(t);
  const trial::SimWorld world = trial::load_sim_world(t.course_file, to_string(t.kind), t.robot_file);
  trial::LockstepOptions lo;
  lo.seed = seed;
  lo.max_duration_s = trial::default_max_duration_s(t.kind);
  lo.camera = trial::kind_uses_camera(t.kind);
  CorridorRun r;
  r.record = trial::run_lockstep_trial(world, params, lo, t.kind);
  r.summary = trial::summarize(r.record);
  return r;
}

}  // namespace s2d::test
