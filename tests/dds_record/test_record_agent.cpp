// The whole link, as deployed but on loopback: s2d-sim (the Go2 on DDS) + s2d-agent --robot go2 +
// the DDS recorder (+ `s2d trial start --wait`), each its own process. Domain ids 164-167 belong to
// this file. Each case runs one trial in real time (a stair trial takes ~30 s).
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include "console/dds/agent_status.hpp"
#include "console/dds/dds_recorder.hpp"
#include "console/dds/trial_client.hpp"
#include "console/dds/trial_request.hpp"
#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "shared/dds/dds.hpp"
#include "tests/dds_record/child_process.hpp"
#include "tests/dds_record/test_util.hpp"

using namespace s2d;
using namespace std::chrono_literals;
using test::ChildProcess;

namespace {

std::string bin(const std::string& name) {
  return std::string(S2D_BINARY_DIR) + "/bin/" + name;
}

// s2d-sim serving `course` and s2d-agent --robot go2 driving it, both on `domain`; ready once the
// agent's status shows a fresh lowstate stream.
struct SimAndAgent {
  SimAndAgent(int domain, const std::string& course, int seed)
      : sim({bin("s2d-sim"), "--domain", std::to_string(domain), "--course", course, "--seed",
             std::to_string(seed)},
            {}, false),
        agent({bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(domain), "--agent-id",
               "agent-under-test"},
              {}, false) {}
  bool ready(const dds::Participant& pp) {
    return test::wait_until(
        [&] {
          const auto s = console::read_agent_status(pp, 500ms);
          return s && s->lowstate_age_s >= 0 && s->lowstate_age_s < 0.5;
        },
        20s);
  }
  ChildProcess sim;
  ChildProcess agent;
};

console::DdsRecorderOptions options(const std::string& db) {
  console::DdsRecorderOptions o;
  o.db_path = db;
  o.agent_silence_s = 1.5;
  return o;
}

std::vector<std::string> event_kinds(const std::vector<TrialEvent>& ev) {
  std::vector<std::string> k;
  for (const auto& e : ev) k.push_back(to_string(e.kind));
  return k;
}

// A trial run by `s2d trial start --wait` is in the store whole: every iteration the agent reports,
// its events from started to finished, its frames and the simulator's truth.
void expect_captured_whole(const std::string& kind, int domain, int seed) {
  const std::string db = test::fresh_db_path("whole_" + kind);
  dds::Participant pp(domain);
  console::DdsRecorder rec(pp, options(db));
  SimAndAgent robot(domain, kind, seed);
  ASSERT_TRUE(robot.ready(pp));
  ChildProcess cli({bin("s2d"), "trial", "start", "--domain", std::to_string(domain), "--kind", kind,
                    "--seed", std::to_string(seed), "--wait", "--timeout-s", "50"});
  const auto line = cli.read_line(55s);
  const auto rc = cli.wait(5s);
  ASSERT_TRUE(line.has_value()) << "no summary from s2d trial start";
  ASSERT_TRUE(rc.has_value());
  // Finished (0 success, 1 failure) or aborted (4: on a loaded machine the agent's 100 ms stale-sensor
  // guard may fire); either way the trial must be in the store whole, ending as the agent said.
  ASSERT_TRUE(*rc == 0 || *rc == 1 || *rc == 4) << "exit " << *rc << ": " << *line;
  const auto summary = nlohmann::json::parse(*line);
  EXPECT_EQ(summary["trial"], kind);
  if (*rc != 4) {
    EXPECT_EQ(*rc == 0, summary["success"].get<bool>());
  }
  const std::string end_kind = *rc == 4 ? "aborted" : "finished";
  const auto end_status = *rc == 4 ? db::TrialStatus::aborted : db::TrialStatus::finished;
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();

  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.status, end_status);
  EXPECT_EQ(tr.trial_uid, summary["trial_uid"].get<std::uint64_t>());
  const auto iterations = summary["iterations"].get<std::int64_t>();
  ASSERT_GT(iterations, 0);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto info = store.trial(tr.trial_id);
  EXPECT_EQ(info.kind, kind);
  EXPECT_EQ(info.seed, seed);
  EXPECT_EQ(info.origin, db::TrialOrigin::simulation);
  EXPECT_EQ(info.status, end_status);
  // Best-effort telemetry on loopback: every iteration arrives (allow 1% for a loaded CI machine).
  EXPECT_LE(info.rows.telemetry, iterations);
  EXPECT_GE(info.rows.telemetry, iterations * 99 / 100) << "of " << iterations;
  EXPECT_EQ(info.rows.telemetry + tr.telemetry_seq_gaps, iterations);
  EXPECT_GT(info.rows.truth, 0);  // s2d-sim's truth, aligned to the trial
  const auto frames = summary["camera_frames"].get<std::int64_t>();
  EXPECT_LE(info.rows.frames, frames);
  EXPECT_GE(info.rows.frames, frames * 95 / 100);
  const auto events = store.events(tr.trial_id);
  const auto kinds = event_kinds(events);
  ASSERT_FALSE(kinds.empty());
  EXPECT_EQ(kinds.front(), "started");
  EXPECT_EQ(kinds.back(), end_kind);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), "transition"), summary["transitions"].get<int>());
  // The agent stamps its end event with its last iteration's time: that iteration is in the store.
  EXPECT_EQ(store.telemetry(tr.trial_id).back().t_s, events.back().t_s);
  EXPECT_TRUE(db::check_store(db).ok());
}

}  // namespace

TEST(RecordAgent, StairTrialOverDdsIsCapturedWhole) {
  expect_captured_whole("stair", 164, 3);
}

TEST(RecordAgent, CorridorTrialOverDdsIsCapturedWhole) {
  expect_captured_whole("corridor", 165, 3);
}

TEST(RecordAgent, AgentKilledMidTrialIsRecordedAsInterrupted) {
  constexpr int kDomain = 166;
  const std::string db = test::fresh_db_path("agent_killed");
  dds::Participant pp(kDomain);
  console::DdsRecorder rec(pp, options(db));
  SimAndAgent robot(kDomain, "stair", 3);
  ASSERT_TRUE(robot.ready(pp));
  console::TrialClient client(pp, "console-kill-agent");
  console::TrialRequest req;
  req.kind = s2d::TrialKind::stair;
  req.seed = 3;
  const auto seq = client.send("start", console::start_config_json(req));
  ASSERT_TRUE(client.wait_answer(seq, {"started"}, 10s).has_value());
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto t = rec.trials();
        return !t.empty() && t[0].committed.telemetry >= 30;
      },
      20s));
  robot.agent.kill(SIGKILL);
  ASSERT_TRUE(robot.agent.wait(5s).has_value());
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 15s));
  rec.stop();
  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.status, db::TrialStatus::interrupted);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto info = store.trial(tr.trial_id);
  EXPECT_EQ(info.status, db::TrialStatus::interrupted);
  EXPECT_NE(info.status_note.find("interrupted"), std::string::npos) << info.status_note;
  EXPECT_EQ(info.rows.telemetry, tr.received.telemetry);
  EXPECT_GE(store.telemetry(tr.trial_id).size(), 30u);
  const auto kinds = event_kinds(store.events(tr.trial_id));
  EXPECT_EQ(kinds.front(), "started");
  EXPECT_EQ(
      std::count(kinds.begin(), kinds.end(), "finished") + std::count(kinds.begin(), kinds.end(), "aborted"),
      0);
  EXPECT_TRUE(db::check_store(db).ok());
}

TEST(RecordAgent, SimKilledMidTrialRecordsTheAgentsAbortWithItsReason) {
  constexpr int kDomain = 167;
  const std::string db = test::fresh_db_path("sim_killed");
  dds::Participant pp(kDomain);
  console::DdsRecorder rec(pp, options(db));
  SimAndAgent robot(kDomain, "stair", 3);
  ASSERT_TRUE(robot.ready(pp));
  console::TrialClient client(pp, "console-kill-sim");
  console::TrialRequest req;
  req.kind = s2d::TrialKind::stair;
  req.seed = 3;
  const auto seq = client.send("start", console::start_config_json(req));
  const auto started = client.wait_answer(seq, {"started"}, 10s);
  ASSERT_TRUE(started.has_value());
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto t = rec.trials();
        return !t.empty() && t[0].committed.telemetry >= 30;
      },
      20s));
  robot.sim.kill(SIGKILL);
  const auto end = client.wait_trial_end(started->trial_uid, 10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->kind, "aborted");
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();
  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.status, db::TrialStatus::aborted);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto info = store.trial(tr.trial_id);
  EXPECT_EQ(info.status, db::TrialStatus::aborted);
  EXPECT_EQ(info.status_note, end->detail);  // the agent's reason, as the console saw it
  const auto events = store.events(tr.trial_id);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().kind, EventKind::aborted);
  EXPECT_EQ(events.back().detail.rfind(end->detail, 0), 0u) << events.back().detail;
  EXPECT_TRUE(db::check_store(db).ok());
}
