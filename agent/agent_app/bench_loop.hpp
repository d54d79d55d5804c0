// `s2d-agent --bench-loop`: one real-time trial on the in-process simulator with the camera pipeline
// running, reporting whether the loop held its imposed rate (achieved rate, period percentiles).
#pragma once
#include <string>

#include "agent/robot/robot_backend.hpp"
#include "agent/runtime/runtime_sink.hpp"
#include "agent/runtime/trial_config.hpp"

namespace s2d::agent {

struct BenchLoopOptions {
  double seconds = 20.0;
  TrialKind kind = TrialKind::e2e;  // a kind that follows the line, so the camera pipeline runs
  double rate_hz = 500.0;
};

// Prints one JSON object on stdout; returns the process exit code (0 if the rate held within 5%).
int run_bench_loop(robot::RobotBackend& backend, runtime::RuntimeSink& sink,
                   const runtime::AgentTrialDefaults& d, const BenchLoopOptions& o);

}  // namespace s2d::agent
