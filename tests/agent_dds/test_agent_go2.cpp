// s2d-agent --robot go2 against s2d-sim, both child processes on one domain (Unitree's topics over
// loopback), compared with the same trial in lockstep. Domain ids 130-139 belong to this file; the
// comparisons run alone (RUN_SERIAL) and again on 135-138 when s2d-sim fell behind real time.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"
#include "agent/sim/robot_model.hpp"
#include "shared/go2/go2_api.hpp"
#include "shared/go2/go2_state.hpp"
#include "tests/agent_dds/agent_fixture.hpp"
#include "unitree_api.h"
#include "unitree_go.h"

using namespace s2d;
using namespace s2d::test;

namespace {

struct Pair {
  Child sim;
  Child agent;
  std::string sim_log;  // s2d-sim's stderr
};

// `stale_ms`: the agent's lowstate limit. Tests not about that rule tolerate the scheduling gaps of a
// loaded 2-core host; the stale tests use the default 100 ms. No test here is about the heartbeat rule
// (test_agent_sim is), so the console's heartbeat thread may be starved for up to 3 s.
Pair start_pair(int domain, const std::string& course, std::uint64_t seed,
                std::vector<std::string> sim_extra = {}, int stale_ms = 1000) {
  std::vector<std::string> s{
      bin("s2d-sim"),         "--course",     course, "--seed", std::to_string(seed), "--domain",
      std::to_string(domain), "--time-scale", "1"};
  s.insert(s.end(), sim_extra.begin(), sim_extra.end());
  const std::string log =
      fmt::format("{}/s2d-sim-{}-{}.log", std::filesystem::temp_directory_path().string(), getpid(), domain);
  return Pair{Child(s, log),
              Child({bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(domain),
                     "--lowstate-stale-ms", std::to_string(stale_ms), "--heartbeat-timeout-ms", "3000"}),
              log};
}

// After s2d-sim has stopped: how often it fell >= 250 ms behind real time and re-based its clock (its
// exit line "... resyncs N"). A simulator that lost physics time ran a different trial from the agent's
// point of view: comparing its outcome with lockstep says nothing about the agent.
int sim_resyncs(const std::string& log) {
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  if (std::regex_search(text, m, std::regex("resyncs (\\d+)"))) return std::stoi(m[1]);
  return -1;
}

// Both runs use this loop rate: at the default 15 Hz the stair arrival sits close enough to the
// overshoot boundary that scheduling noise on a loaded machine can flip a real-time run (the paper's
// very point); at 50 Hz the same trial has margin.
constexpr double kRateHz = 50.0;

trial::TrialSummary lockstep(const std::string& kind, std::uint64_t seed) {
  trial::TrialOptions t;
  t.kind = trial::trial_kind(kind);
  t.seed = seed;
  t.rate_hz = kRateHz;
  t.course_file = default_course_file();
  t.robot_file = sim::default_robot_file();
  const auto params = trial::resolve_params(t);
  const auto world = trial::load_sim_world(t.course_file, kind, t.robot_file);
  trial::LockstepOptions lo;
  lo.seed = seed;
  lo.max_duration_s = trial::default_max_duration_s(t.kind);
  lo.camera = trial::kind_uses_camera(t.kind);
  return trial::summarize(trial::run_lockstep_trial(world, params, lo, t.kind));
}

// Runs one trial over DDS and returns its terminal event; `resyncs` = the simulator's clock re-bases.
msg::TrialEventWire run_over_dds(int domain, const std::string& kind, std::uint64_t seed, double timeout_s,
                                 int& resyncs) {
  Pair p = start_pair(domain, kind, seed);
  TestConsole c(domain, "console-go2");
  EXPECT_TRUE(c.wait_robot_ready(20.0)) << "no rt/lowstate from s2d-sim reached the agent";
  c.send("start", nlohmann::json{{"kind", kind}, {"seed", seed}, {"rate_hz", kRateHz}}.dump());
  const auto acc = c.wait_kind("accepted", 10.0);
  EXPECT_TRUE(acc);
  std::optional<msg::TrialEventWire> end;
  if (acc) end = c.wait_end(acc->trial_uid, timeout_s);
  EXPECT_TRUE(end);
  if (::testing::Test::HasFailure() || std::getenv("S2D_TEST_EVENTS"))
    for (const auto& e : c.events())
      std::cerr << e.event.t_s << " " << to_string(e.event.kind) << ": " << e.event.detail << "\n";
  p.sim.stop();
  resyncs = sim_resyncs(p.sim_log);
  std::filesystem::remove(p.sim_log);
  return end ? *end : msg::TrialEventWire{};
}

// The DDS run is compared with lockstep only if s2d-sim kept real time all through it. A run in which
// it fell behind (re-based its clock) is run again on a fresh domain; the test fails, saying so, only
// if every attempt fell behind. It never skips: on a loaded host it takes the time it needs.
msg::TrialEventWire run_in_real_time(const std::vector<int>& domains, const std::string& kind,
                                     std::uint64_t seed, double timeout_s) {
  std::string behind;
  for (const int domain : domains) {
    int resyncs = 0;
    const auto end = run_over_dds(domain, kind, seed, timeout_s, resyncs);
    if (::testing::Test::HasFailure() || resyncs <= 0) return end;
    behind += fmt::format("{}domain {}: {} resyncs", behind.empty() ? "" : ", ", domain, resyncs);
    std::cerr << "s2d-sim fell behind real time " << resyncs << " times on domain " << domain
              << "; running the trial again\n";
  }
  ADD_FAILURE() << "s2d-sim fell behind real time in every one of " << domains.size() << " attempts ("
                << behind << "): the host is too loaded to compare a real-time trial with lockstep";
  return {};
}

}  // namespace

TEST(AgentGo2, StairTrialOverDdsMatchesLockstep) {
  const auto ref = lockstep("stair", 1);
  const auto end = run_in_real_time({130, 135, 137}, "stair", 1, 45.0);
  ASSERT_EQ(end.event.kind, EventKind::finished) << end.event.detail;
  const auto sum = nlohmann::json::parse(end.json);
  EXPECT_EQ(sum["success"].get<bool>(), ref.success) << end.json;
  ASSERT_TRUE(ref.truth_outcome);
  EXPECT_EQ(sum["truth_outcome"], *ref.truth_outcome) << end.json;
  EXPECT_EQ(sum["arrival_rule"], ref.arrival_rule);
  EXPECT_NEAR(sum["duration_s"].get<double>(), ref.duration_s, 0.25 * ref.duration_s) << end.json;
}

TEST(AgentGo2, CorridorTrialOverDdsMatchesLockstep) {
  const auto ref = lockstep("corridor", 1);
  const auto end = run_in_real_time({131, 136, 138}, "corridor", 1, 45.0);
  ASSERT_EQ(end.event.kind, EventKind::finished) << end.event.detail;
  const auto sum = nlohmann::json::parse(end.json);
  EXPECT_EQ(sum["success"].get<bool>(), ref.success) << end.json;
  EXPECT_EQ(sum["wall_contact"].get<bool>(), ref.corridor.wall_contact) << end.json;
  EXPECT_NEAR(sum["duration_s"].get<double>(), ref.duration_s, 0.25 * ref.duration_s) << end.json;
}

TEST(AgentGo2, DroppedLowstateAbortsWithTheStaleReason) {
  // s2d-sim stops publishing rt/lowstate 6 s after it starts, for 2 s.
  Pair p = start_pair(132, "stair", 1, {"--drop", "rt/lowstate:6000:2000"}, 100);
  TestConsole c(132, "console-go2");
  ASSERT_TRUE(c.wait_robot_ready(5.0));
  c.send("start", R"({"kind":"stair","seed":1,"max_duration_s":30})");
  const auto acc = c.wait_kind("accepted", 5.0);
  ASSERT_TRUE(acc);
  const auto end = c.wait_end(acc->trial_uid, 15.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_NE(end->event.detail.find("stale sensor stream: no rt/lowstate"), std::string::npos)
      << end->event.detail;
  EXPECT_EQ(nlohmann::json::parse(end->json)["failure_mode"], "stale_sensor");
}

// A hostile "robot": the test itself publishes rt/lowstate samples with NaN attitude, absurd foot
// forces and out-of-order ticks, and videohub replies with an oversized and an undecodable image.
TEST(AgentGo2, HostileRobotSamplesAreCountedAndNeverCrashTheAgent) {
  const int domain = 133;
  Child agent({bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(domain)});
  TestConsole c(domain, "console-go2");
  ASSERT_TRUE(c.wait_agent(10.0));
  dds::Participant pp(domain);
  dds::Writer<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                 dds::topics::kLowState, dds::topics::robot_state_qos());
  dds::Writer<unitree_api_msg_dds__Response_> video(
      pp, unitree_api_msg_dds__Response__desc, dds::topics::kVideoResponse, dds::topics::sport_request_qos());
  dds::Reader<unitree_api_msg_dds__Request_> video_req(
      pp, unitree_api_msg_dds__Request__desc, dds::topics::kVideoRequest, dds::topics::sport_request_qos());
  RobotSensors good;
  good.foot_force = {30, 30, 30, 30};
  std::uint32_t tick = 1000;
  std::vector<std::uint8_t> huge(5u << 20, 0xff), garbage(1000, 0x42);
  int videohub_replies = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < end) {
    unitree_go_msg_dds__LowState_ m{};
    go2::fill_low_state(good, tick += 2, m);
    low.write(m);  // a good one keeps the stream alive
    m.imu_state.rpy[1] = std::nanf("");
    low.write(m);
    go2::fill_low_state(good, tick, m);
    m.foot_force[2] = 32000;
    low.write(m);
    go2::fill_low_state(good, tick - 500, m);  // out of order
    low.write(m);
    video_req.take([&](const unitree_api_msg_dds__Request_& r, const dds_sample_info_t&) {
      go2::Response resp;
      resp.id = r.header.identity.id;
      resp.api_id = r.header.identity.api_id;
      resp.binary = (videohub_replies++ % 2 == 0) ? huge : garbage;
      unitree_api_msg_dds__Response_ w{};
      go2::to_wire(resp, w);
      video.write(w);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(agent.running());
  ASSERT_TRUE(c.wait_agent(2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  ASSERT_TRUE(c.wait_agent(2.0));
  EXPECT_GT(c.last_status().hostile_samples, 300u);  // ~3 per 5 ms for 3 s, less what best-effort dropped
  EXPECT_GE(c.last_status().lowstate_age_s, 0.0f);   // the good samples were used
  EXPECT_GT(videohub_replies, 2);
  EXPECT_LT(c.last_status().camera_age_s, 0.0f);  // no image was ever accepted
  EXPECT_TRUE(agent.running());
}

TEST(AgentGo2, KilledSimulatorStopsTheTrialWithTheReason) {
  Pair p = start_pair(134, "stair", 1, {}, 100);
  TestConsole c(134, "console-go2");
  ASSERT_TRUE(c.wait_robot_ready(10.0));
  c.send("start", R"({"kind":"stair","seed":1,"max_duration_s":30})");
  const auto acc = c.wait_kind("accepted", 5.0);
  ASSERT_TRUE(acc);
  ASSERT_TRUE(c.wait_kind("started", 5.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  p.sim.stop();  // the robot disappears
  const auto end = c.wait_end(acc->trial_uid, 5.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_NE(end->event.detail.find("stale sensor stream: no rt/lowstate"), std::string::npos)
      << end->event.detail;
  EXPECT_TRUE(p.agent.running());
}
