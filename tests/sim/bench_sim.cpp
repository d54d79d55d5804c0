// Simulated seconds per wall second: the stair-only course without the camera
// (target >= 1000x real time) and the full course with the camera at its rate (target >= 100x).
// Run: build/tests/sim/bench_sim   (counters: sim_s_per_wall_s)
#include <benchmark/benchmark.h>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/sim/sim.hpp"

namespace {

std::string asset(const char* f) { return std::string(S2D_ASSETS_DIR) + "/" + f; }

// The simulator alone, climbing the platform under a held Move, 20 simulated seconds per iteration.
void BM_StairSimulatorNoCamera(benchmark::State& st) {
  const auto m = s2d::sim::load_sim_model(asset("course.json"), "stair", asset("robot.json"));
  double simulated = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    s2d::sim::SimState s = s2d::sim::init_state(m, seed++);
    for (int k = 0; k < 10000; ++k) {
      if (k % 50 == 0) s2d::sim::send_command(m, s, {s2d::SportCommandKind::move, 0.3, 0.0, 0.0});
      s2d::sim::step(m, s, s2d::sim::kStep_s);
    }
    simulated += s.t_s;
    benchmark::DoNotOptimize(s.sensors);
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StairSimulatorNoCamera)->Unit(benchmark::kMillisecond);

// A whole stair trial in lockstep: simulator + coordinator at 15 Hz, no camera.
void BM_StairTrialLockstep(benchmark::State& st) {
  const auto w = s2d::trial::load_sim_world(asset("course.json"), "stair", asset("robot.json"));
  s2d::trial::TrialOptions o;
  const auto p = s2d::trial::resolve_params(o);
  double simulated = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    s2d::trial::LockstepOptions lo;
    lo.seed = seed++;
    lo.camera = false;
    const auto r = s2d::trial::run_lockstep_trial(w, p, lo, s2d::TrialKind::stair);
    simulated += r.telemetry.back().t_s;
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StairTrialLockstep)->Unit(benchmark::kMillisecond);

// The full course in lockstep with the camera rendered and the line pipeline run at 15 Hz.
void BM_FullCourseWithCamera(benchmark::State& st) {
  const auto w = s2d::trial::load_sim_world(asset("course.json"), "e2e", asset("robot.json"));
  s2d::trial::TrialOptions o;
  o.kind = s2d::TrialKind::e2e;
  const auto p = s2d::trial::resolve_params(o);
  double simulated = 0.0;
  std::int64_t frames = 0;
  std::uint64_t seed = 1;
  for (auto _ : st) {
    s2d::trial::LockstepOptions lo;
    lo.seed = seed++;
    lo.camera = true;
    const auto r = s2d::trial::run_lockstep_trial(w, p, lo, s2d::TrialKind::e2e);
    simulated += r.telemetry.back().t_s;
    frames += r.camera_frames;
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.counters["camera_frames_per_wall_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullCourseWithCamera)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
