// Per-iteration cost of the coordinator. The line pipeline's cost on a
// rendered 640x480 frame is measured by tests/line/bench_line.
// Run: build/tests/nav/bench_nav
#include <benchmark/benchmark.h>

#include <cmath>

#include "agent/nav/coordinator.hpp"

namespace {

void BM_CoordinatorStairIteration(benchmark::State& st) {
  const auto p = s2d::nav::load_nav_params(std::string(S2D_ASSETS_DIR) + "/params.json");
  const std::vector<s2d::RouteStep> route{s2d::RouteStep::stair};
  s2d::RobotSensors r;
  r.lowstate_stamp_s = r.sport_stamp_s = r.range_stamp_s = 0.0;
  r.range_front_m = 0.7f;
  r.range_left_m = r.range_right_m = 2.0f;
  r.foot_force = {30, 30, 30, 30};
  s2d::nav::CoordinatorState s;
  double t = 0.0;
  for (auto _ : st) {
    r.imu_rpy_rad[1] = static_cast<float>(-0.4 * std::sin(t));  // a climb-like pitch swing
    r.odom_position_m[0] = static_cast<float>(0.05 * t);
    r.range_stamp_s = t;
    s2d::nav::NavInputs in{t, &r, nullptr, false};
    auto out = s2d::nav::coordinator_step(p, route, s, in);
    benchmark::DoNotOptimize(out);
    t += 1.0 / 500.0;
    if (t > 15.0) {  // restart the traversal so every iteration is UP-like work
      s = s2d::nav::CoordinatorState{};
      t = 0.0;
    }
  }
}
BENCHMARK(BM_CoordinatorStairIteration);

}  // namespace

BENCHMARK_MAIN();
