// The live console against the real link: s2d-sim + s2d-agent --robot go2 as child processes, the
// console's own AppState on the domain (its LiveLink: recorder, trial client, live sources), driven
// by the same actions a click or a script line calls. Domains 180-182.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/live_link.hpp"
#include "console/app/layout.hpp"
#include "db/store/trial_store.hpp"
#include "shared/dds/dds.hpp"
#include "tests/console_live/live_fixture.hpp"

namespace s2d::console {
namespace {

using namespace std::chrono_literals;

// Runs frames (on_frame) every 20 ms until pred holds or the timeout passes.
template <class Pred>
bool frames_until(AppState& s, Pred pred, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    on_frame(s);
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

// A climb-settle stair trial started from the console's launcher runs to its end while the console's
// frame loop stalls 1.5 s (the heartbeat is on the trial client's thread: the lease holds); it is
// recorded into the console's store, and every telemetry row the store has is in the live plot
// buffer, on the agent's trial time.
TEST(ConsoleLive, LaunchedTrialSurvivesAStalledFrameAndEveryStoredSampleIsPlotted) {
  const int domain = 180;
  const std::string db = test::fresh_db_path("live_launch");
  AppState s = open_app(db, default_layout_dir());
  join_domain(s, domain, "", "console-live-test");
  test::SimAndAgent robot(domain, 3);
  ASSERT_TRUE(robot.ready(s.live.link->client())) << "the agent's status never showed a fresh lowstate";
  ASSERT_TRUE(s.live.link->client().wait_for_agent(10s));
  LaunchForm f;
  f.kind = "stair";
  f.cadence = "settle";
  f.rate_hz = 15;
  f.seed = 3;
  set_launch(s, f);
  start_trial(s);
  ASSERT_TRUE(frames_until(s, [&] { return s.source && s.source->live() && s.source->data().t_last() > 2.0; }, 20s))
      << s.status;
  EXPECT_EQ(lease_holder(s), "console-live-test");
  stall(s, 1500);  // a hung frame: nothing in this thread runs for 1.5 s
  ASSERT_TRUE(frames_until(s, [&] { return !s.live.finished_trials.empty(); }, 90s)) << s.status;
  const std::int64_t id = s.live.finished_trials.front();
  const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const db::TrialInfo info = store.trial(id);
  EXPECT_EQ(info.status, db::TrialStatus::finished) << info.status_note;
  EXPECT_EQ(info.status_note.find("heartbeat lost"), std::string::npos) << info.status_note;
  ASSERT_EQ(s.live.shown_trial, id);  // the trial drawn live is the one the store closed
  const auto src = std::dynamic_pointer_cast<LiveSource>(s.source);
  ASSERT_NE(src, nullptr);
  ASSERT_TRUE(src->complete());
  const auto stored = store.telemetry(id, {});
  ASSERT_GT(stored.size(), 100u);
  const auto t = src->data().telemetry.time();
  const auto pitch = src->data().telemetry.real("imu_pitch_deg");
  // Every stored row is in the plot buffer, with its value (both are in trial-time order).
  std::size_t j = 0, missing = 0;
  for (const auto& row : stored) {
    while (j < t.size() && t[j] < row.t_s) ++j;
    if (j == t.size() || t[j] != row.t_s || pitch[j] != row.imu_pitch_deg) ++missing;
  }
  EXPECT_EQ(missing, 0u) << "of " << stored.size() << " stored rows, plot buffer " << t.size();
  EXPECT_LT(t.front(), 1.0);  // trial time starts at the trial, never a receive clock
  // The same trial is browsable from the store, whole.
  select_trial(s, id);
  wait_loaded(s);
  EXPECT_EQ(s.source->data().telemetry.ready(), stored.size());
}

// Another console holds the lease: this one watches only, its start is refused with the agent's
// reason; its E-STOP latches on the agent whoever holds the lease and aborts the trial with "e-stop";
// Clear (request + confirm) releases the latch.
TEST(ConsoleLive, RefusalsAreShownAndEstopLatchesUntilCleared) {
  const int domain = 181;
  const std::string db = test::fresh_db_path("live_refusal");
  AppState s = open_app(db, default_layout_dir());
  join_domain(s, domain, "", "console-watching");
  test::SimAndAgent robot(domain, 1);
  ASSERT_TRUE(robot.ready(s.live.link->client()));
  dds::Participant pp(domain);
  TrialClient other(pp, "console-other");
  ASSERT_TRUE(other.wait_for_agent(10s));
  ASSERT_TRUE(s.live.link->client().wait_for_agent(10s));
  const auto seq = other.send("start", R"({"kind":"stair","seed":1,"cadence":"settle","rate_hz":15})");
  const auto ok = other.wait_answer(seq, {"accepted", "rejected"}, 10s);
  ASSERT_TRUE(ok && ok->kind == "accepted") << (ok ? ok->detail : "no answer");
  ASSERT_TRUE(frames_until(s, [&] { return watching_only(s); }, 10s));
  start_trial(s);
  ASSERT_TRUE(frames_until(s, [&] { return !s.live.refusal.empty(); }, 10s));
  EXPECT_NE(s.live.refusal.find("start rejected by the agent"), std::string::npos) << s.live.refusal;
  EXPECT_GT(s.live.refusal.size(), std::string("start rejected by the agent: ").size()) << "no reason given";
  // The other console's trial is drawn live here too (watched).
  ASSERT_TRUE(frames_until(s, [&] { return s.source && s.source->live() && s.source->data().t_last() > 1.0; }, 20s));
  estop(s);
  const auto end = other.wait_trial_end(ok->trial_uid, 10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->kind, "aborted");
  EXPECT_NE(end->detail.find("e-stop"), std::string::npos) << end->detail;
  ASSERT_TRUE(frames_until(s, [&] {
    const auto st = s.live.link->client().latest_status();
    return st && st->estop_latched;
  }, 5s));
  request_clear(s);
  EXPECT_TRUE(s.live.clear_confirm);
  confirm_clear(s);
  EXPECT_TRUE(frames_until(s, [&] {
    const auto st = s.live.link->client().latest_status();
    return st && !st->estop_latched;
  }, 5s));
  // The watched trial is in this console's store, closed as aborted.
  ASSERT_TRUE(frames_until(s, [&] { return !s.live.finished_trials.empty(); }, 10s));
  const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  EXPECT_EQ(store.trial(s.live.finished_trials.front()).status, db::TrialStatus::aborted);
}

// kill -9 of the console mid-trial: its heartbeat stops with it, and the agent stops the robot by its
// 500 ms rule. Measured from the agent's own aborted event (its wall-clock stamp) against the kill.
TEST(ConsoleLive, KilledConsoleStopsTheAgentWithin500ms) {
  const int domain = 182;
  const std::string db = test::fresh_db_path("live_kill");
  dds::Participant pp(domain);
  TrialClient watcher(pp, "watcher");
  test::SimAndAgent robot(domain, 2);
  ASSERT_TRUE(robot.ready(watcher));
  const std::string script = test::fresh_db_path("kill") + ".actions";
  {
    FILE* f = std::fopen(script.c_str(), "w");
    std::fprintf(f, "at 0 wait-agent timeout=20\nat 0 start kind=stair cadence=settle rate=15 seed=2\n"
                    "at 0.1 wait-trial timeout=120\n");
    std::fclose(f);
  }
  test::ChildProcess console({test::bin("s2d-console"), "--db", db, "--headless", "--domain", std::to_string(domain),
                              "--console-id", "console-to-kill", "--actions", script},
                             {}, false);
  std::uint64_t uid = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto st = watcher.latest_status();
        if (!st || st->lease_holder != "console-to-kill" || st->trial_uid == 0) return false;
        uid = st->trial_uid;
        return true;
      },
      30s));
  std::this_thread::sleep_for(2s);  // mid-trial
  const std::int64_t kill_ns = dds::wall_clock_ns();
  console.kill(SIGKILL);
  const auto end = watcher.wait_trial_end(uid, 5s);
  ASSERT_TRUE(end.has_value()) << "the agent did not end the trial after the console died";
  EXPECT_EQ(end->kind, "aborted");
  EXPECT_NE(end->detail.find("heartbeat lost"), std::string::npos) << end->detail;
  const double stop_ms = static_cast<double>(end->stamp_ns - kill_ns) * 1e-6;
  std::printf("console killed -> agent stopped (its aborted event) after %.0f ms: %s\n", stop_ms, end->detail.c_str());
  // The last heartbeat left at most ~100 ms before the kill, so the 500 ms of silence end by 500 ms
  // after it; the agent checks the rule once per loop iteration (15 Hz: 67 ms).
  EXPECT_LE(stop_ms, 500.0 + 67.0);
  EXPECT_GT(stop_ms, 300.0);  // the rule, not something else, stopped it
}

}  // namespace
}  // namespace s2d::console
