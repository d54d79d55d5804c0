#include "agent/agent_app/bench_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "agent/trial/trial_options.hpp"
#include "agent/robot/clock.hpp"
#include "agent/runtime/realtime_trial.hpp"

namespace s2d::agent {

int run_bench_loop(robot::RobotBackend& backend, runtime::RuntimeSink& sink,
                   const runtime::AgentTrialDefaults& d, const BenchLoopOptions& o) {
  nlohmann::json cfg{{"kind", to_string(o.kind)}, {"seed", 1}, {"rate_hz", o.rate_hz}, {"max_duration_s", o.seconds}};
  const runtime::TrialRequest req = runtime::parse_trial_request(cfg.dump(), d);
  backend.prepare_trial({req.options.kind, req.options.seed, req.params.line_pipeline});
  while (backend.snapshot().rx.lowstate_rx_s < 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));

  runtime::ControlInputs controls;
  controls.heartbeat_rx_s = robot::steady_now_s();
  runtime::RealtimeTrialConfig c;
  c.kind = req.options.kind;
  c.seed = req.options.seed;
  c.params = req.params;
  c.course = req.course;
  c.max_duration_s = o.seconds;
  c.camera = true;
  runtime::RealtimeTrial trial(backend, std::move(c), sink, controls);
  trial.start();
  while (!trial.done()) {  // the console's heartbeat, as a console would send it
    controls.heartbeat_rx_s = robot::steady_now_s();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  trial.join();

  const auto& tel = trial.record().telemetry;
  std::vector<double> periods;
  for (std::size_t i = 1; i < tel.size(); ++i) periods.push_back(tel[i].loop_period_s);
  std::sort(periods.begin(), periods.end());
  auto pct = [&](double q) {
    return periods.empty()
               ? 0.0
               : periods[std::min(periods.size() - 1, static_cast<std::size_t>(q * periods.size()))];
  };
  const double span = tel.size() > 1 ? tel.back().t_s - tel.front().t_s : 0.0;
  const double achieved = span > 0 ? (tel.size() - 1) / span : 0.0;
  const double target_period = 1.0 / o.rate_hz;
  const auto late =
      std::count_if(periods.begin(), periods.end(), [&](double p) { return p > 1.5 * target_period; });
  nlohmann::json j;
  j["kind"] = to_string(o.kind);
  j["rate_target_hz"] = o.rate_hz;
  j["rate_achieved_hz"] = achieved;
  j["iterations"] = tel.size();
  j["duration_s"] = span;
  j["period_p50_ms"] = pct(0.50) * 1e3;
  j["period_p99_ms"] = pct(0.99) * 1e3;
  j["period_max_ms"] = periods.empty() ? 0.0 : periods.back() * 1e3;
  j["late_fraction"] = periods.empty() ? 0.0 : static_cast<double>(late) / periods.size();
  j["camera_frames_processed"] = trial.camera_frames_processed();
  j["camera_fps"] = span > 0 ? trial.camera_frames_processed() / span : 0.0;
  j["abort_reason"] = trial.abort_reason();
  j["upper_state_final"] = tel.empty() ? "" : to_string(tel.back().upper_state);
  std::cout << j.dump() << "\n";
  return achieved >= 0.95 * o.rate_hz ? 0 : 1;
}

}  // namespace s2d::agent
