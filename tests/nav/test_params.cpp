// Parameters: defaults are Table 2 exactly; overrides and --set are validated and name their origin.
#include <gtest/gtest.h>

#include <cstdio>

#include "agent/nav/nav_params.hpp"
#include "shared/core/error.hpp"

namespace s2d::nav {
namespace {

std::string params_file() { return std::string(S2D_ASSETS_DIR) + "/params.json"; }

std::string error_of(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  try {
    load_nav_params(params_file(), files, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, DefaultsAreTableTwo) {
  const NavParams p = load_nav_params(params_file());
  EXPECT_DOUBLE_EQ(p.stair.climb_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(p.stair.burst_s, 1.0);
  EXPECT_DOUBLE_EQ(p.stair.stop_s, 2.0);
  EXPECT_DOUBLE_EQ(p.stair.pitch_deep_deg, -24.5);
  EXPECT_DOUBLE_EQ(p.stair.recovery_margin_deg, 12.0);
  EXPECT_DOUBLE_EQ(p.stair.min_climb_s, 2.0);
  EXPECT_DOUBLE_EQ(p.stair.stuck_window_s, 1.2);
  EXPECT_DOUBLE_EQ(p.stair.stuck_displacement_m, 0.05);
  EXPECT_DOUBLE_EQ(p.stair.watchdog_s, 18.0);
  EXPECT_DOUBLE_EQ(p.stair.contact_threshold, 24.0);
  EXPECT_EQ(p.stair.cadence, Cadence::settle);
  EXPECT_DOUBLE_EQ(p.corridor.first_yaw_deg, 45.0);
  EXPECT_DOUBLE_EQ(p.corridor.push_m, 0.10);
  EXPECT_DOUBLE_EQ(p.corridor.second_yaw_deg, 45.0);
  EXPECT_DOUBLE_EQ(p.corridor.yaw_forward_mps, 0.02);
  EXPECT_EQ(p.corridor.maneuver, CorridorManeuver::split);
  EXPECT_DOUBLE_EQ(p.loop.rate_hz, 15.0);
  EXPECT_FALSE(p.stair.four_foot_gate);
}

TEST(Params, SetOverridesAreAppliedAndValidated) {
  const NavParams p = load_nav_params(params_file(), {}, {"stair.recovery_margin_deg=16", "stair.cadence=continuous"});
  EXPECT_DOUBLE_EQ(p.stair.recovery_margin_deg, 16.0);
  EXPECT_EQ(p.stair.cadence, Cadence::continuous);
  EXPECT_NE(error_of({}, {"loop.rate_hz=0"}).find("--set loop.rate_hz=0: loop.rate_hz: value 0 is outside"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"stair.climb_speed_mps=5"}).find("outside the allowed range"), std::string::npos);
  EXPECT_NE(error_of({}, {"stair.cadence=sometimes"}).find("'sometimes' is not one of: settle, continuous"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"stair.margin=16"}).find("unknown field 'margin' in section 'stair'"), std::string::npos);
  EXPECT_NE(error_of({}, {"rate=16"}).find("must be section.field"), std::string::npos);
  EXPECT_NE(error_of({}, {"stair.settle_delay_s=2.5"}).find("must be shorter than stop_s"), std::string::npos);
  EXPECT_NE(error_of({}, {"stair.pitch_filter_weight=0"}).find("stair.pitch_filter_weight: value 0 is outside"),
            std::string::npos);
}

TEST(Params, OverrideFilesNameThemselves) {
  char name[] = "/tmp/s2d_params_XXXXXX";
  FILE* f = fdopen(mkstemp(name), "w");
  std::fputs("{\"corridor\": {\"yaw_rate_rps\": 9}}", f);
  std::fclose(f);
  const std::string e = error_of({name}, {});
  EXPECT_NE(e.find(std::string(name) + ": corridor.yaw_rate_rps: value 9 is outside"), std::string::npos) << e;
}

}  // namespace
}  // namespace s2d::nav
