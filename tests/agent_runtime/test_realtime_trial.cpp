// The real-time trial on the in-process simulator (real threads, real time): it runs the coordinator,
// streams telemetry, runs the camera pipeline beside the loop, and obeys the supervisor.
#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "agent/robot/clock.hpp"
#include "agent/robot/sim/sim_backend.hpp"
#include "agent/runtime/realtime_trial.hpp"
#include "agent/runtime/trial_config.hpp"

using namespace s2d;
using namespace s2d::runtime;

namespace {

class CollectingSink final : public RuntimeSink {
 public:
  void telemetry(const msg::TelemetryWire&) override { ++telemetry_n; }
  void roi(const msg::RoiImageWire& r) override {
    std::lock_guard lk(m);
    ++roi_n;
    last_roi_bytes = r.data.size();
  }
  void event(const TrialEvent& e) override {
    std::lock_guard lk(m);
    events.push_back(e);
  }
  std::atomic<int> telemetry_n{0};
  std::mutex m;
  int roi_n = 0;
  std::size_t last_roi_bytes = 0;
  std::vector<TrialEvent> events;
};

RealtimeTrialConfig config(const std::string& json) {
  const TrialRequest r = parse_trial_request(json, {});
  RealtimeTrialConfig c;
  c.kind = r.options.kind;
  c.seed = r.options.seed;
  c.params = r.params;
  c.course = r.course;
  c.max_duration_s = r.max_duration_s;
  // These tests are not about the stale-stream rule (tests/agent_safety and the s2d-sim drop test are):
  // tolerate the scheduling gaps of a loaded 2-core host.
  c.safety.lowstate_stale_s = 1.0;
  return c;
}

// Runs the trial while a console heartbeats (unless told not to); returns when it is done.
void run(RealtimeTrial& t, ControlInputs& c, bool heartbeat = true, double estop_after_s = -1) {
  c.heartbeat_rx_s = robot::steady_now_s();
  const double t0 = robot::steady_now_s();
  t.start();
  while (!t.done()) {
    if (heartbeat) c.heartbeat_rx_s = robot::steady_now_s();
    if (estop_after_s >= 0 && robot::steady_now_s() - t0 > estop_after_s) c.estop = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  t.join();
}

}  // namespace

TEST(RealtimeTrial, LineTrialRunsTheCoordinatorAndTheCameraPipeline) {
  robot::SimBackend sim({});
  auto cfg = config(R"({"kind":"line","seed":2,"rate_hz":100,"max_duration_s":2})");
  sim.prepare_trial({cfg.kind, cfg.seed, cfg.params.line_pipeline});
  CollectingSink sink;
  ControlInputs controls;
  RealtimeTrial trial(sim, cfg, sink, controls);
  run(trial, controls);
  const auto& r = trial.record();
  EXPECT_EQ(r.failure_mode, "timeout");
  EXPECT_EQ(r.failure, EventReason::timeout);
  EXPECT_TRUE(trial.abort_reason().empty());
  // Ended by the one runner as the lockstep driver ends it (tests/trial: LockstepTrial): a trial_end
  // event with reason timeout, in the record and sent to the sink.
  auto is_timeout_end = [](const TrialEvent& e) {
    return e.kind == EventKind::trial_end && e.reason == EventReason::timeout;
  };
  EXPECT_EQ(std::count_if(r.events.begin(), r.events.end(), is_timeout_end), 1);
  {
    std::lock_guard lk(sink.m);
    EXPECT_EQ(std::count_if(sink.events.begin(), sink.events.end(), is_timeout_end), 1);
  }
  ASSERT_GT(r.telemetry.size(), 50u);
  EXPECT_EQ(static_cast<std::size_t>(sink.telemetry_n.load()), r.telemetry.size());
  EXPECT_EQ(r.truth.size(), r.telemetry.size());   // the sim backend offers truth at every iteration
  EXPECT_GT(trial.camera_frames_processed(), 5u);  // 15 Hz camera for 2 s
  EXPECT_GT(sink.roi_n, 5);
  EXPECT_GT(sink.last_roi_bytes, 100u);
  // The robot was commanded to walk the line, and it moved.
  const bool moved = std::any_of(r.telemetry.begin(), r.telemetry.end(),
                                 [](const TelemetrySample& s) { return s.cmd_vx_mps > 0.05f; });
  EXPECT_TRUE(moved);
  EXPECT_TRUE(std::any_of(r.telemetry.begin(), r.telemetry.end(),
                          [](const TelemetrySample& s) { return s.line_valid; }));
  // Periods are measured (the first is 0).
  EXPECT_EQ(r.telemetry.front().loop_period_s, 0.0f);
  EXPECT_GT(r.telemetry.back().loop_period_s, 0.0f);
}

TEST(RealtimeTrial, SilentConsoleAbortsWithTheHeartbeatReason) {
  robot::SimBackend sim({});
  auto cfg = config(R"({"kind":"stair","seed":1,"rate_hz":100,"max_duration_s":10})");
  sim.prepare_trial({cfg.kind, cfg.seed, cfg.params.line_pipeline});
  CollectingSink sink;
  ControlInputs controls;
  RealtimeTrial trial(sim, cfg, sink, controls);
  run(trial, controls, /*heartbeat=*/false);
  EXPECT_NE(trial.abort_reason().find("heartbeat lost"), std::string::npos) << trial.abort_reason();
  EXPECT_EQ(trial.record().failure_mode, "heartbeat_lost");
  EXPECT_FALSE(trial.record().finished);
  EXPECT_LT(trial.record().duration_s, 10.0);
}

TEST(RealtimeTrial, EstopAbortsAndTheLastCommandIsAStop) {
  robot::SimBackend sim({});
  auto cfg = config(R"({"kind":"stair","seed":1,"rate_hz":100,"max_duration_s":10})");
  sim.prepare_trial({cfg.kind, cfg.seed, cfg.params.line_pipeline});
  CollectingSink sink;
  ControlInputs controls;
  RealtimeTrial trial(sim, cfg, sink, controls);
  run(trial, controls, true, 0.5);
  EXPECT_EQ(trial.abort_reason(), "e-stop");
  EXPECT_EQ(trial.record().failure_mode, "estop");
  const auto& last = trial.record().telemetry.back();
  EXPECT_EQ(last.cmd_vx_mps, 0.0f);
  EXPECT_EQ(last.cmd_vyaw_rps, 0.0f);
}
