// The start command's config_json: the same options as `s2d run`, validated with the key named.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agent/runtime/trial_config.hpp"
#include "shared/core/error.hpp"

using namespace s2d;
using namespace s2d::runtime;

namespace {
std::string error_of(const std::string& json, const AgentTrialDefaults& d = {}) {
  try {
    parse_trial_request(json, d);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TrialConfig, OptionsBecomeParameters) {
  const auto r = parse_trial_request(
      R"({"kind":"stair","seed":7,"cadence":"continuous","rate_hz":50,"speed_mps":0.4,"margin_deg":16,"maneuver":"inplace"})",
      {});
  EXPECT_EQ(r.options.kind, TrialKind::stair);
  EXPECT_EQ(r.options.seed, 7u);
  EXPECT_DOUBLE_EQ(r.params.loop.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(r.params.stair.climb_speed_mps, 0.4);
  EXPECT_DOUBLE_EQ(r.params.stair.recovery_margin_deg, 16.0);
  EXPECT_EQ(r.params.corridor.maneuver, nav::CorridorManeuver::inplace);
  EXPECT_FALSE(r.course.route.empty());
  const auto j = nlohmann::json::parse(accepted_config_json(r, 99, "sim"));
  EXPECT_EQ(j["trial_uid"], 99);
  EXPECT_EQ(j["cadence"], "continuous");
  EXPECT_EQ(j["loop_rate_hz"], 50.0);
}

TEST(TrialConfig, AgentRateIsTheDefaultAndTheTrialsRateWins) {
  AgentTrialDefaults d;
  d.loop_rate_hz = 200.0;
  EXPECT_DOUBLE_EQ(parse_trial_request(R"({"kind":"line","seed":1})", d).params.loop.rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(parse_trial_request(R"({"kind":"line","seed":1,"rate_hz":30})", d).params.loop.rate_hz,
                   30.0);
  // set k=v is applied last.
  EXPECT_DOUBLE_EQ(
      parse_trial_request(R"({"kind":"line","seed":1,"set":["loop.rate_hz=40"]})", d).params.loop.rate_hz,
      40.0);
}

TEST(TrialConfig, EveryBadValueNamesItsKey) {
  EXPECT_NE(error_of(R"({"seed":1})").find("kind"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair"})").find("seed"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1.5})").find("seed"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1,"rate_hz":5000})").find("rate_hz"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1,"speed_mps":9})").find("speed_mps"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1,"cadence":"fast"})").find("cadence"), std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1,"max_duration_s":0})").find("max_duration_s"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stair","seed":1,"colour":"red"})").find("colour"), std::string::npos);
  EXPECT_NE(error_of(R"([1,2])").find("object"), std::string::npos);
  EXPECT_NE(error_of("{").find("config_json"), std::string::npos);
}
