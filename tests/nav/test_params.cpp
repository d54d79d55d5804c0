// Parameters: the declared defaults are Table 2 exactly and what params.json ships; every declared
// range, type and key is enforced; overrides and --set are validated and name their origin.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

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

// The declared defaults (nav_param_table.hpp), not a file: each beside the paper's Table 2 entry.
TEST(Params, DefaultsAreTableTwo) {
  const NavParams p{};
  // Corridor maneuver, segment sequence: "45 deg yaw -> ~10 cm push -> 45 deg yaw".
  EXPECT_EQ(p.corridor.maneuver, CorridorManeuver::split);
  EXPECT_DOUBLE_EQ(p.corridor.first_yaw_deg, 45.0);   // 45 deg
  EXPECT_DOUBLE_EQ(p.corridor.push_m, 0.10);          // ~10 cm
  EXPECT_DOUBLE_EQ(p.corridor.second_yaw_deg, 45.0);  // 45 deg
  // Corridor maneuver, yaw forward velocity: "vx = 0.02 m/s (suppresses SDK gait switching)".
  EXPECT_DOUBLE_EQ(p.corridor.yaw_forward_mps, 0.02);
  EXPECT_DOUBLE_EQ(p.stair.yaw_forward_mps, 0.02);
  // Stair detector.
  EXPECT_EQ(p.stair.cadence, Cadence::settle);             // climb burst / stop cadence
  EXPECT_DOUBLE_EQ(p.stair.climb_speed_mps, 0.3);          // VX_UP: 0.3 m/s
  EXPECT_DOUBLE_EQ(p.stair.burst_s, 1.0);                  // climb burst: 1.0 s
  EXPECT_DOUBLE_EQ(p.stair.stop_s, 2.0);                   // stop: 2.0 s
  EXPECT_DOUBLE_EQ(p.stair.pitch_deep_deg, -24.5);         // PITCH_DEEP: min pitch < -24.5 deg
  EXPECT_EQ(p.stair.arrival_rule, ArrivalRule::relative);  // "pitch - min pitch > margin"
  EXPECT_DOUBLE_EQ(p.stair.recovery_margin_deg, 12.0);     // PITCH_RECOVERY: 12 deg deployed (16 in the ablation)
  EXPECT_DOUBLE_EQ(p.stair.min_climb_s, 2.0);              // minimum climb time: 2.0 s
  EXPECT_DOUBLE_EQ(p.stair.stuck_displacement_m, 0.05);    // stuck guard: < 5 cm planar displacement ...
  EXPECT_DOUBLE_EQ(p.stair.stuck_window_s, 1.2);           // ... in 1.2 s -> raise climb velocity
  EXPECT_GT(p.stair.stuck_speed_mps, p.stair.climb_speed_mps);
  EXPECT_DOUBLE_EQ(p.stair.watchdog_s, 18.0);              // arrival watchdog: 18 s
  // Foot-force contact threshold: 24 sensor units.
  EXPECT_DOUBLE_EQ(p.stair.contact_threshold, 24.0);
  // Not in Table 2: the integrated stack's ~15 Hz loop (Section 6.4), and the four-foot gate is the
  // paper's future work (v), off.
  EXPECT_DOUBLE_EQ(p.loop.rate_hz, 15.0);
  EXPECT_FALSE(p.stair.four_foot_gate);
}

// The shipped params.json gives every declared key, and gives the declared default for each.
TEST(Params, ShippedFileEqualsTheDeclaredDefaults) {
  EXPECT_EQ(nav_params_json(load_nav_params(params_file())), nav_params_json(NavParams{}));
}

// The one-line list holds every parameter the loader reads: every key of the shipped file, no more.
TEST(Params, ListHasEveryParameter) {
  const auto list = nav_param_list();
  const auto shipped = nlohmann::json::parse(nav_params_json(load_nav_params(params_file())));
  std::set<std::string> keys;
  for (const auto& p : list) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key << " declared twice";
    EXPECT_FALSE(p.meaning.empty()) << p.key;
    EXPECT_FALSE(p.default_text.empty()) << p.key;
  }
  std::size_t n = 0;
  for (auto s = shipped.begin(); s != shipped.end(); ++s)
    for (auto k = s->begin(); k != s->end(); ++k, ++n) EXPECT_TRUE(keys.count(s.key() + "." + k.key())) << k.key();
  EXPECT_EQ(n, list.size());
}

// Every declared range refuses a value just outside each end with an error naming the key, through
// --set (the same generated reader a file goes through).
TEST(Params, EveryRangeRefusesAValueJustOutside) {
  int checked = 0;
  for (const auto& p : nav_param_list()) {
    if (p.type != ParamType::real && p.type != ParamType::integer) continue;
    const double step = p.type == ParamType::integer ? 1.0 : std::max(1e-6, 1e-6 * std::abs(p.hi - p.lo));
    for (const double v : {p.lo - step, p.hi + step}) {
      const std::string set = fmt::format("{}={}", p.key, v);
      const std::string e = error_of({}, {set});
      EXPECT_NE(e.find("--set " + set + ": " + p.key + ": value"), std::string::npos) << e;
      EXPECT_NE(e.find("outside the allowed range"), std::string::npos) << e;
      ++checked;
    }
    // and accepts each end (unless a rule relating two fields refuses it)
    const std::string e = error_of({}, {fmt::format("{}={}", p.key, p.lo)});
    EXPECT_EQ(e.find("outside the allowed range"), std::string::npos) << e;
  }
  EXPECT_GT(checked, 200);
}

TEST(Params, WrongTypesAndUnknownKeysAreRefused) {
  EXPECT_NE(error_of({}, {"stair.burst_s=\"long\""}).find("stair.burst_s: expected a number, found string"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"reacquire.confirm_frames=2.5"}).find("reacquire.confirm_frames: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"stair.four_foot_gate=1"}).find("stair.four_foot_gate: expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"corridor.maneuver=3"}).find("corridor.maneuver: expected a string"), std::string::npos);
  char name[] = "/tmp/s2d_params_XXXXXX";
  FILE* f = fdopen(mkstemp(name), "w");
  std::fputs("{\"stair\": {\"settle_dealy_s\": 1.0}}", f);
  std::fclose(f);
  const std::string e = error_of({name}, {});
  EXPECT_NE(e.find(std::string(name) + ": stair.settle_dealy_s: unknown field (misspelt? the nearest known field is "
                                       "'settle_delay_s')"),
            std::string::npos)
      << e;
  std::remove(name);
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
  EXPECT_NE(error_of({}, {"stair.margin=16"}).find("--set stair.margin=16: stair.margin: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of({}, {"stair.settle_dealy_s=1"}).find("the nearest known field is 'settle_delay_s'"),
            std::string::npos);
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
