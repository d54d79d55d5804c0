// The trial client against a stand-in agent over real Cyclone DDS (domain ids 154-155 belong to this
// file), and the start command's configuration.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "console/dds/trial_client.hpp"
#include "console/dds/trial_request.hpp"
#include "shared/core/error.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"
#include "tests/dds_record/test_util.hpp"

using namespace s2d;
using namespace std::chrono_literals;
namespace topics = s2d::dds::topics;

namespace {

// The agent's side of the command link, enough to answer one start.
struct StandInAgent {
  explicit StandInAgent(int domain)
      : pp(domain),
        commands(pp, s2d_msg_TrialCommand_desc, topics::kTrialCommand, topics::trial_command_qos()),
        heartbeats(pp, s2d_msg_Heartbeat_desc, topics::kHeartbeat, topics::heartbeat_qos()),
        events(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos()),
        status(pp, s2d_msg_AgentStatus_desc, topics::kAgentStatus, topics::agent_status_qos()) {}
  dds::Participant pp;
  dds::Reader<s2d_msg_TrialCommand> commands;
  dds::Reader<s2d_msg_Heartbeat> heartbeats;
  dds::Writer<s2d_msg_TrialEvent> events;
  dds::Writer<s2d_msg_AgentStatus> status;

  void answer(std::uint64_t uid, const msg::TrialCommandWire& c, const std::string& kind,
              const std::string& json) {
    msg::TrialEventWire e;
    e.trial_uid = uid;
    e.console_id = c.console_id;
    e.command_seq = c.command_seq;
    e.stamp_ns = dds::wall_clock_ns();
    e.event = event_from_text(0.0, kind, kind + " by the stand-in");
    e.json = json;
    events.write(msg::to_msg(e));
  }
};

}  // namespace

TEST(TrialClient, StartIsAnsweredAndTheTrialEndIsSeenWhileHeartbeatsFlow) {
  constexpr int kDomain = 154;
  StandInAgent agent(kDomain);
  dds::Participant pp(kDomain);
  console::TrialClient client(pp, "console-under-test");
  ASSERT_TRUE(client.wait_for_agent(10s));
  console::TrialRequest req;
  req.kind = TrialKind::stair;
  req.seed = 11;
  req.rate_hz = 20.0;
  const auto seq = client.send("start", console::start_config_json(req));

  std::optional<msg::TrialCommandWire> got;
  ASSERT_TRUE(test::wait_until(
      [&] {
        agent.commands.take(
            [&](const s2d_msg_TrialCommand& c, const dds_sample_info_t&) { got = msg::from_msg(c); });
        return got.has_value();
      },
      10s));
  EXPECT_EQ(got->console_id, "console-under-test");
  EXPECT_EQ(got->command_seq, seq);
  EXPECT_EQ(got->kind, "start");
  const auto cfg = nlohmann::json::parse(got->config_json);
  EXPECT_EQ(cfg["kind"], "stair");
  EXPECT_EQ(cfg["seed"], 11);
  EXPECT_EQ(cfg["rate_hz"], 20.0);

  // An answer to another console's command with the same seq is not ours.
  msg::TrialCommandWire other = *got;
  other.console_id = "someone-else";
  agent.answer(0, other, "rejected", "");
  agent.answer(77, *got, "accepted", "");
  const auto accepted = client.wait_answer(seq, {"accepted", "rejected"}, 10s);
  ASSERT_TRUE(accepted.has_value());
  EXPECT_EQ(accepted->kind, "accepted");
  EXPECT_EQ(accepted->trial_uid, 77u);

  int beats = 0;
  ASSERT_TRUE(test::wait_until(
      [&] {
        agent.heartbeats.take([&](const s2d_msg_Heartbeat& h, const dds_sample_info_t&) {
          if (std::string(h.console_id) == "console-under-test") ++beats;
        });
        return beats >= 3;
      },
      10s));

  EXPECT_FALSE(client.wait_trial_end(77, 50ms).has_value());
  agent.answer(77, *got, "finished", "{\"trial\":\"stair\",\"success\":true}");
  const auto end = client.wait_trial_end(77, 10s);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->kind, "finished");
  EXPECT_EQ(nlohmann::json::parse(end->json)["success"], true);
}

TEST(TrialClient, RefusesUnknownCommandsAndBadConsoleIds) {
  dds::Participant pp(155);
  EXPECT_THROW(console::TrialClient(pp, ""), ConfigError);
  EXPECT_THROW(console::TrialClient(pp, std::string(64, 'x')), ConfigError);
  console::TrialClient client(pp, "c");
  EXPECT_THROW(client.send("launch"), ConfigError);
}

TEST(TrialRequest, ParameterFileBecomesSettingsAndCommentsAreSkipped) {
  const std::string path = test::fresh_db_path("params") + ".json";
  {
    std::ofstream f(path);
    f << R"({"_what": "x", "stair": {"recovery_margin_deg": 14, "_why": "c", "cadence": "continuous"},
             "loop": {"rate_hz": 30.5}})";
  }
  const auto s = console::settings_from_params_file(path);
  EXPECT_EQ(s, (std::vector<std::string>{"loop.rate_hz=30.5", "stair.cadence=\"continuous\"",
                                         "stair.recovery_margin_deg=14"}));
  console::TrialRequest r;
  r.kind = TrialKind::corridor;
  r.seed = 3;
  r.maneuver = "split";
  r.settings = s;
  r.max_duration_s = 60;
  const auto j = nlohmann::json::parse(console::start_config_json(r));
  EXPECT_EQ(j["set"].size(), 3u);
  EXPECT_EQ(j["maneuver"], "split");
  EXPECT_EQ(j["max_duration_s"], 60.0);
  EXPECT_FALSE(j.contains("rate_hz"));
  {
    std::ofstream f(path);
    f << R"({"stair": {"nested": {"a": 1}}})";
  }
  EXPECT_THROW(console::settings_from_params_file(path), ConfigError);
}
