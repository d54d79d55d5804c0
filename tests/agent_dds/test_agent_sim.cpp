// s2d-agent --robot sim as a child process, driven over DDS by test consoles on loopback.
// Domain ids 120-129 belong to this file, one per test.
#include <nlohmann/json.hpp>

#include "tests/agent_dds/agent_fixture.hpp"

using namespace s2d;
using namespace s2d::test;

namespace {

// Tests not about the stale-stream rule tolerate scheduling gaps of a loaded 2-core host (a 100 ms
// gap in the simulator thread is not rare there); the rule itself is tested with its default 100 ms.
Child start_agent(int domain, std::vector<std::string> extra = {"--lowstate-stale-ms", "1000",
                                                                "--heartbeat-timeout-ms", "3000"}) {
  std::vector<std::string> a{bin("s2d-agent"), "--robot", "sim", "--domain", std::to_string(domain)};
  a.insert(a.end(), extra.begin(), extra.end());
  return Child(a);
}

// A short stair trial: it ends on its duration limit long before the climb.
const std::string kShortStair = R"({"kind":"stair","seed":1,"max_duration_s":2})";

}  // namespace

TEST(AgentSim, StartIsAnsweredAcceptedStartedFinishedWithSummaryAndTelemetry) {
  Child agent = start_agent(120);
  TestConsole a(120, "console-a");
  ASSERT_TRUE(a.wait_robot_ready(15.0));
  const std::uint64_t seq = a.send("start", R"({"kind":"stair","seed":4,"max_duration_s":2,"rate_hz":100})");
  const auto acc = a.wait_event(
      [&](const msg::TrialEventWire& e) { return e.command_seq == seq && e.console_id == "console-a"; },
      10.0);
  ASSERT_TRUE(acc);
  ASSERT_EQ(acc->event.kind, EventKind::accepted) << acc->event.detail;
  const std::uint64_t uid = acc->trial_uid;
  EXPECT_NE(uid, 0u);
  const auto started = a.wait_kind("started", 5.0);
  ASSERT_TRUE(started);
  EXPECT_EQ(started->trial_uid, uid);
  const auto cfg = nlohmann::json::parse(started->json);
  EXPECT_EQ(cfg["kind"], "stair");
  EXPECT_EQ(cfg["seed"], 4);
  EXPECT_EQ(cfg["loop_rate_hz"], 100.0);
  EXPECT_EQ(cfg["backend"], "sim");

  const auto end = a.wait_end(uid, 15.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::finished) << end->event.detail;
  const auto sum = nlohmann::json::parse(end->json);
  for (const char* k : {"trial", "seed", "success", "duration_s", "transitions", "failure_mode",
                        "truth_outcome", "arrival_rule", "min_pitch_deg", "watchdog"})
    EXPECT_TRUE(sum.contains(k)) << k;
  EXPECT_EQ(sum["trial"], "stair");
  EXPECT_FALSE(sum["success"].get<bool>());  // 2 s is not enough to climb
  EXPECT_EQ(sum["failure_mode"], "timeout");
  // ~100 Hz for ~2 s; best-effort on loopback loses little. Telemetry of this trial only.
  const std::size_t n = a.telemetry_for(uid);
  EXPECT_GT(n, 50u);
  EXPECT_GT(sum["iterations"].get<int>(), 50);
  // Every event of the trial names it and answers the start.
  for (const auto& e : a.events())
    if (e.event.kind == EventKind::transition) {
      EXPECT_EQ(e.trial_uid, uid);
      EXPECT_EQ(e.command_seq, seq);
    }
}

TEST(AgentSim, SecondConsoleIsRejectedWhileTheFirstHoldsTheLease) {
  Child agent = start_agent(121);
  TestConsole a(121, "console-a"), b(121, "console-b");
  ASSERT_TRUE(a.wait_robot_ready(15.0));
  a.send("start", R"({"kind":"stair","seed":1,"max_duration_s":20})");
  const auto acc = a.wait_kind("accepted", 10.0);
  ASSERT_TRUE(acc);
  ASSERT_TRUE(a.wait_kind("started", 5.0));
  const std::uint64_t bseq = b.send("start", kShortStair);
  const auto rej = b.wait_event(
      [&](const msg::TrialEventWire& e) { return e.console_id == "console-b" && e.command_seq == bseq; },
      5.0);
  ASSERT_TRUE(rej);
  EXPECT_EQ(rej->event.kind, EventKind::rejected);
  EXPECT_NE(rej->event.detail.find("lease held by console console-a"), std::string::npos)
      << rej->event.detail;
  // B may not stop A's trial either; A may.
  const std::uint64_t bstop = b.send("stop");
  const auto rej2 = b.wait_event(
      [&](const msg::TrialEventWire& e) { return e.console_id == "console-b" && e.command_seq == bstop; },
      5.0);
  ASSERT_TRUE(rej2);
  EXPECT_EQ(rej2->event.kind, EventKind::rejected);
  a.send("stop");
  const auto end = a.wait_end(acc->trial_uid, 5.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_NE(end->event.detail.find("stopped by console console-a"), std::string::npos) << end->event.detail;
  // The lease is free again: B's start is accepted.
  b.send("start", kShortStair);
  const auto acc_b = b.wait_event(
      [&](const msg::TrialEventWire& e) { return e.console_id == "console-b" && e.event.kind == EventKind::accepted; },
      10.0);
  EXPECT_TRUE(acc_b);
}

TEST(AgentSim, EstopAbortsTheTrialAndLatchesUntilCleared) {
  Child agent = start_agent(122);
  TestConsole a(122, "console-a"), b(122, "console-b");
  ASSERT_TRUE(a.wait_robot_ready(15.0));
  a.send("start", R"({"kind":"stair","seed":1,"max_duration_s":20})");
  const auto acc = a.wait_kind("accepted", 10.0);
  ASSERT_TRUE(acc);
  ASSERT_TRUE(a.wait_kind("started", 5.0));
  b.send("estop");  // any console may e-stop
  const auto end = a.wait_end(acc->trial_uid, 5.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_EQ(end->event.detail, "e-stop");
  const auto& evs = a.events();  // the estop event answered B's command before the trial ended
  EXPECT_TRUE(std::any_of(evs.begin(), evs.end(), [](const msg::TrialEventWire& e) {
    return e.event.kind == EventKind::estop && e.console_id == "console-b";
  }));
  // Latched: a start is rejected, now and a while later.
  for (int i = 0; i < 2; ++i) {
    const std::uint64_t s = a.send("start", kShortStair);
    const auto r = a.wait_event(
        [&](const msg::TrialEventWire& e) { return e.console_id == "console-a" && e.command_seq == s; }, 5.0);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->event.kind, EventKind::rejected);
    EXPECT_NE(r->event.detail.find("e-stop latched"), std::string::npos) << r->event.detail;
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
  }
  b.send("clear");
  ASSERT_TRUE(a.wait_kind("cleared", 5.0));
  const std::uint64_t s = a.send("start", kShortStair);
  const auto r = a.wait_event(
      [&](const msg::TrialEventWire& e) { return e.console_id == "console-a" && e.command_seq == s; }, 10.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->event.kind, EventKind::accepted) << r->event.detail;
}

TEST(AgentSim, BadConfigurationIsRejectedWithTheReason) {
  Child agent = start_agent(123);
  TestConsole a(123, "console-a");
  ASSERT_TRUE(a.wait_robot_ready(15.0));
  const struct {
    const char* json;
    const char* names;
  } cases[] = {
      {R"({"kind":"stairs","seed":1})", "kind"},
      {R"({"kind":"stair","seed":1,"rate_hz":0})", "rate_hz"},
      {R"({"kind":"stair","seed":-3})", "seed"},
      {R"({"kind":"stair","seed":1,"speeed_mps":0.3})", "speeed_mps"},
      {R"({"kind":"stair","seed":1,"set":["stair.no_such_key=1"]})", "no_such_key"},
      {R"({"kind":"stair",)", "config_json"},
  };
  for (const auto& c : cases) {
    const std::uint64_t s = a.send("start", c.json);
    const auto r = a.wait_event([&](const msg::TrialEventWire& e) { return e.command_seq == s; }, 5.0);
    ASSERT_TRUE(r) << c.json;
    EXPECT_EQ(r->event.kind, EventKind::rejected) << c.json;
    EXPECT_NE(r->event.detail.find(c.names), std::string::npos) << c.json << " -> " << r->event.detail;
    EXPECT_EQ(r->trial_uid, 0u);
  }
}

TEST(AgentSim, LostHeartbeatStopsTheTrial) {
  Child agent = start_agent(124, {"--lowstate-stale-ms", "1000"});  // the default 500 ms heartbeat rule
  TestConsole a(124, "console-a");
  ASSERT_TRUE(a.wait_robot_ready(15.0));
  a.send("start", R"({"kind":"stair","seed":1,"max_duration_s":20})");
  const auto acc = a.wait_kind("accepted", 10.0);
  ASSERT_TRUE(acc);
  ASSERT_TRUE(a.wait_kind("started", 5.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  a.set_heartbeat(false);
  const auto end = a.wait_end(acc->trial_uid, 5.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_NE(end->event.detail.find("heartbeat lost"), std::string::npos) << end->event.detail;
  const auto sum = nlohmann::json::parse(end->json);
  EXPECT_EQ(sum["failure_mode"], "heartbeat_lost");
}
