// The safety supervisor does not wait for the navigation loop: s2d-sim killed mid-trial (the robot
// vanishes) at imposed loop rates of 10, 15 and 500 Hz, and each time StopMove goes out as the 100 ms
// stale limit passes, not up to a loop period later. Measured from the agent's own record: the abort's
// reason carries the age of the last rt/lowstate when the StopMove was sent. The same for the lease
// holder's heartbeat at 10 Hz. Domain ids 191-194.
#include <gtest/gtest.h>
#include <signal.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/agent_dds/agent_fixture.hpp"
#include "tests/dds_record/child_process.hpp"

using namespace s2d;
using namespace std::chrono_literals;

namespace {

constexpr double kStaleLimitMs = 100.0;
// The watch wakes 0.2 ms past the limit (and looks every 4 ms besides); allow for a loaded 2-core host
// waking it late (one run in ten in a busy hour: 504 ms for the heartbeat). A check once per loop
// iteration, as before the watch, is up to a period late: 100-200 ms at 10 Hz, 100-167 ms at 15 Hz.
constexpr double kWatchSlackMs = 10.0;

// Kills s2d-sim one second into a stair trial at `rate_hz`; returns the age (ms) of the last
// rt/lowstate when the agent sent StopMove, from its abort reason.
double stop_age_after_robot_vanishes(int domain, double rate_hz) {
  test::ChildProcess sim({test::bin("s2d-sim"), "--domain", std::to_string(domain), "--course", "stair",
                          "--seed", "1"},
                         {}, false);
  test::Child agent({test::bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(domain),
                     "--lowstate-stale-ms", "100", "--heartbeat-timeout-ms", "3000"});
  test::TestConsole c(domain, "console-faults");
  EXPECT_TRUE(c.wait_robot_ready(20.0)) << "no rt/lowstate from s2d-sim reached the agent";
  c.send("start", nlohmann::json{{"kind", "stair"}, {"seed", 1}, {"rate_hz", rate_hz}, {"max_duration_s", 30}}.dump());
  const auto acc = c.wait_kind("accepted", 10.0);
  if (!acc) {
    ADD_FAILURE() << "start not accepted";
    return -1;
  }
  EXPECT_TRUE(c.wait_kind("started", 5.0));
  std::this_thread::sleep_for(1s);
  const auto before = c.wait_end(acc->trial_uid, 0.0);
  if (before) {
    ADD_FAILURE() << "the trial ended before s2d-sim was killed: " << before->event.detail;
    return -1;
  }
  sim.kill(SIGKILL);
  const auto end = c.wait_end(acc->trial_uid, 5.0);
  if (!end) {
    ADD_FAILURE() << "no end of trial after s2d-sim was killed";
    return -1;
  }
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  EXPECT_EQ(nlohmann::json::parse(end->json)["failure_mode"], "stale_sensor") << end->json;
  EXPECT_TRUE(agent.running());
  std::smatch m;
  const std::string& why = end->event.detail;
  if (!std::regex_search(why, m, std::regex("no rt/lowstate for ([0-9.]+) ms"))) {
    ADD_FAILURE() << "abort reason without the stale age: " << why;
    return -1;
  }
  const double age_ms = std::stod(m[1]);
  std::cout << "rate " << rate_hz << " Hz: StopMove " << age_ms << " ms after the last rt/lowstate (" << why
            << ")\n";
  return age_ms;
}

void expect_stop_within_limit(int domain, double rate_hz) {
  const double age = stop_age_after_robot_vanishes(domain, rate_hz);
  if (::testing::Test::HasFailure()) return;
  EXPECT_GT(age, kStaleLimitMs);  // the rule is "older than the limit": never early
  EXPECT_LE(age, kStaleLimitMs + kWatchSlackMs) << "at " << rate_hz << " Hz";
}

}  // namespace

TEST(StopLatency, RobotVanishesAt10Hz) {
  expect_stop_within_limit(191, 10.0);
}

TEST(StopLatency, RobotVanishesAt15Hz) {
  expect_stop_within_limit(192, 15.0);
}

TEST(StopLatency, RobotVanishesAt500Hz) {
  expect_stop_within_limit(193, 500.0);
}

// The console goes silent during a 10 Hz trial: the heartbeat rule fires as its 500 ms pass.
TEST(StopLatency, HeartbeatLostAt10Hz) {
  constexpr int kDomain = 194;
  test::ChildProcess sim({test::bin("s2d-sim"), "--domain", std::to_string(kDomain), "--course", "stair",
                          "--seed", "1"},
                         {}, false);
  test::Child agent({test::bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(kDomain),
                     "--lowstate-stale-ms", "1000", "--heartbeat-timeout-ms", "500"});
  test::TestConsole c(kDomain, "console-faults");
  ASSERT_TRUE(c.wait_robot_ready(20.0));
  c.send("start", R"({"kind":"stair","seed":1,"rate_hz":10,"max_duration_s":30})");
  const auto acc = c.wait_kind("accepted", 10.0);
  ASSERT_TRUE(acc);
  ASSERT_TRUE(c.wait_kind("started", 5.0));
  std::this_thread::sleep_for(1s);
  ASSERT_FALSE(c.wait_end(acc->trial_uid, 0.0));
  c.set_heartbeat(false);
  const auto end = c.wait_end(acc->trial_uid, 5.0);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->event.kind, EventKind::aborted);
  std::smatch m;
  const std::string& why = end->event.detail;
  ASSERT_TRUE(std::regex_search(why, m, std::regex("silent for ([0-9.]+) ms"))) << why;
  const double age_ms = std::stod(m[1]);
  std::cout << "rate 10 Hz: StopMove " << age_ms << " ms after the last heartbeat (" << why << ")\n";
  EXPECT_GT(age_ms, 500.0);
  EXPECT_LE(age_ms, 500.0 + kWatchSlackMs);
}
