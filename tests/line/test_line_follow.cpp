// The line-following controller on hand-made measurements: the PD law's signs, holding between camera
// frames, dropout extrapolation and recovery latency, the timeout, and parameter validation.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "agent/nav/line/line_follow.hpp"
#include "shared/core/error.hpp"

namespace s2d {
namespace {

LineMeasurement seen(double offset, double slope) {
  LineMeasurement m;
  m.valid = true;
  m.status = LineStatus::ok;
  m.offset = offset;
  m.slope = slope;
  m.confidence = 0.9;
  m.lookahead_u_px = 319.5 - offset * 320.0;
  return m;
}

LineMeasurement unseen() {
  LineMeasurement m;
  m.valid = false;
  m.status = LineStatus::too_few_rows;
  return m;
}

// A robot standing still (the controller's own motion inputs do not change).
const LineFollowMotion kStill{};

LineFollowParams params() {
  LineFollowParams p;
  p.forward_speed_mps = 0.4;
  p.kp_rps = 1.0;
  p.kd_rad = 0.2;
  p.k_slope_rps = 0.5;
  p.max_yaw_rate_rps = 1.2;
  p.lost_line_timeout_s = 1.0;
  p.min_confidence = 0.2;
  p.dropout_yaw_gain_per_rad = 1.4;
  return p;
}

std::vector<TrialEvent> of_kind(const std::vector<TrialEvent>& events, const std::string& kind) {
  std::vector<TrialEvent> out;
  for (const auto& e : events)
    if (to_string(e.kind) == std::string(kind)) out.push_back(e);
  return out;
}

TEST(LineFollow, SteersTowardTheTapeAtConstantSpeed) {
  LineFollowParams p = params();
  p.k_slope_rps = 0.0;
  for (const auto& [offset, sign] : {std::pair{0.3, 1}, std::pair{-0.3, -1}}) {
    SCOPED_TRACE(offset);
    LineFollowState s;
    const LineMeasurement m = seen(offset, 0.0);
    const LineFollowOutput out = line_follow_step(p, s, &m, kStill, 0.0);
    EXPECT_EQ(out.mode, LineFollowMode::tracking);
    EXPECT_TRUE(out.fresh);
    EXPECT_DOUBLE_EQ(out.vx_mps, p.forward_speed_mps);
    EXPECT_EQ(out.vyaw_rps > 0 ? 1 : -1, sign);           // tape left of centre -> turn left (+ vyaw)
    EXPECT_NEAR(out.vyaw_rps, p.kp_rps * offset, 1e-12);  // a first frame has no rate yet
  }
  EXPECT_DOUBLE_EQ(line_follow_yaw_rate(p, 1.0, 1.0, 0.0), p.max_yaw_rate_rps);  // saturates
  EXPECT_DOUBLE_EQ(line_follow_yaw_rate(p, -1.0, -1.0, 0.0), -p.max_yaw_rate_rps);
}

TEST(LineFollow, DerivativeActsOnTheOffsetRateBetweenValidFrames) {
  const LineFollowParams p = params();
  LineFollowState s;
  LineMeasurement m = seen(0.1, 0.0);
  line_follow_step(p, s, &m, kStill, 1.0);
  m = seen(0.2, 0.0);
  line_follow_step(p, s, nullptr, kStill, 1.05);  // no frame in between: no effect on the rate
  const LineFollowOutput out = line_follow_step(p, s, &m, kStill, 1.1);
  const double rate = (0.2 - 0.1) / 0.1;
  EXPECT_NEAR(s.last_offset_rate_ps, rate, 1e-9);
  EXPECT_NEAR(out.vyaw_rps, p.kp_rps * 0.2 + p.kd_rad * rate, 1e-9);
  // The tape drifting right (offset falling) damps a left turn.
  m = seen(0.15, 0.0);
  EXPECT_LT(line_follow_step(p, s, &m, kStill, 1.2).vyaw_rps, p.kp_rps * 0.15);
  // The slope term, when given a gain, adds its own share.
  m = seen(0.15, 0.4);
  LineFollowState fresh_state;
  EXPECT_NEAR(line_follow_step(p, fresh_state, &m, kStill, 0.0).vyaw_rps,
              p.kp_rps * 0.15 + p.k_slope_rps * 0.4, 1e-12);
}

TEST(LineFollow, WaitsForAFirstLineAndHoldsBetweenFrames) {
  const LineFollowParams p = params();
  LineFollowState s;
  const LineMeasurement none = unseen();
  LineFollowOutput out = line_follow_step(p, s, &none, kStill, 0.0);
  EXPECT_EQ(out.mode, LineFollowMode::waiting);
  EXPECT_EQ(out.vx_mps, 0.0);
  EXPECT_TRUE(out.events.empty());  // never seen is not lost
  const LineMeasurement m = seen(0.2, 0.0);
  line_follow_step(p, s, &m, kStill, 0.1);
  // No new frame for a while (camera at 15 Hz, loop at 100 Hz): the command holds, nothing is lost.
  for (double t = 0.11; t < 0.16; t += 0.01) {
    out = line_follow_step(p, s, nullptr, kStill, t);
    EXPECT_EQ(out.mode, LineFollowMode::tracking);
    EXPECT_FALSE(out.fresh);
    EXPECT_NEAR(out.vyaw_rps, 0.2 * p.kp_rps, 1e-12);  // a single frame: no rate term
    EXPECT_TRUE(out.events.empty());
  }
  // Even far past the timeout: a missing frame is not a missing line.
  out = line_follow_step(p, s, nullptr, kStill, 5.0);
  EXPECT_EQ(out.mode, LineFollowMode::tracking);
}

// An ideal robot: it turns and walks exactly as commanded (IMU yaw and odometry follow the command).
void move(LineFollowMotion& robot, const LineFollowOutput& out, double dt) {
  robot.yaw_rad += out.vyaw_rps * dt;
  robot.odom_x_m += out.vx_mps * std::cos(robot.yaw_rad) * dt;
  robot.odom_y_m += out.vx_mps * std::sin(robot.yaw_rad) * dt;
}

// Drives the controller with a 100 Hz loop and a 15 Hz camera; frames in [lost_from, lost_to) see no line.
struct DropoutRun {
  std::vector<LineFollowOutput> outputs;
  std::vector<double> times;
  std::vector<TrialEvent> events;
  double first_unseen_frame_t = -1;
  double first_seen_again_t = -1;
  LineFollowState state;
};

DropoutRun drive(const LineFollowParams& p, double lost_from, double lost_to, double until,
                 double offset = 0.2) {
  DropoutRun r;
  LineFollowMotion robot;
  const double frame_period = 1.0 / 15.0;
  int next_frame = 0;
  for (int i = 0; i * 0.01 <= until + 1e-9; ++i) {
    const double t = i * 0.01;
    std::optional<LineMeasurement> frame;
    if (t + 1e-9 >= next_frame * frame_period) {
      const double ft = next_frame * frame_period;
      ++next_frame;
      const bool in_dropout = ft >= lost_from && ft < lost_to;
      frame = in_dropout ? unseen() : seen(offset, 0.05);
      if (in_dropout && r.first_unseen_frame_t < 0) r.first_unseen_frame_t = t;
      if (!in_dropout && ft >= lost_to && r.first_seen_again_t < 0) r.first_seen_again_t = t;
    }
    LineFollowOutput out = line_follow_step(p, r.state, frame ? &*frame : nullptr, robot, t);
    move(robot, out, 0.01);
    r.events.insert(r.events.end(), out.events.begin(), out.events.end());
    r.outputs.push_back(out);
    r.times.push_back(t);
  }
  return r;
}

TEST(LineFollow, ShortDropoutExtrapolatesThenRecoversWithItsLatency) {
  const LineFollowParams p = params();
  const DropoutRun r = drive(p, 1.0, 1.4, 2.0);
  ASSERT_GT(r.first_unseen_frame_t, 0);
  ASSERT_GT(r.first_seen_again_t, r.first_unseen_frame_t);
  const auto lost = of_kind(r.events, "lost_line"), back = of_kind(r.events, "line_recovered");
  ASSERT_EQ(lost.size(), 1u);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(of_kind(r.events, "info").empty());  // no timeout
  EXPECT_DOUBLE_EQ(lost[0].t_s, r.first_unseen_frame_t);
  EXPECT_DOUBLE_EQ(back[0].t_s, r.first_seen_again_t);
  const double latency = r.first_seen_again_t - r.first_unseen_frame_t;
  EXPECT_NEAR(r.state.last_recovery_latency_s, latency, 1e-9);
  EXPECT_NEAR(r.state.max_recovery_latency_s, latency, 1e-9);
  EXPECT_NE(back[0].detail.find(fmt::format("{:.3f} s", latency)), std::string::npos) << back[0].detail;
  EXPECT_EQ(r.state.lost_line_events, 1);
  EXPECT_EQ(r.state.recoveries, 1);

  // During the dropout it keeps walking and steering on the carried-forward line, which the robot's
  // own left turn moves right in the image: the yaw rate decays toward the slope term alone.
  double previous_vyaw = 1e9;
  int extrapolated = 0;
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    if (r.times[i] < r.first_unseen_frame_t || r.times[i] >= r.first_seen_again_t) continue;
    const LineFollowOutput& o = r.outputs[i];
    EXPECT_EQ(o.mode, LineFollowMode::extrapolating);
    EXPECT_DOUBLE_EQ(o.vx_mps, p.forward_speed_mps);
    EXPECT_GT(o.vyaw_rps, 0.0);
    EXPECT_LT(o.vyaw_rps, previous_vyaw);
    EXPECT_DOUBLE_EQ(o.slope, 0.05);
    previous_vyaw = o.vyaw_rps;
    ++extrapolated;
  }
  EXPECT_GT(extrapolated, 30);
  // And back on the fresh measurement afterwards.
  EXPECT_EQ(r.outputs.back().mode, LineFollowMode::tracking);
  EXPECT_NEAR(r.outputs.back().vyaw_rps, p.kp_rps * 0.2 + p.k_slope_rps * 0.05, 1e-12);
}

TEST(LineFollow, ExtrapolationTurnsTheCarriedLineWithTheRobot) {
  LineFollowParams p = params();
  p.dropout_yaw_gain_per_rad = 0.0;
  const DropoutRun hold = drive(p, 1.0, 1.4, 1.3);
  EXPECT_NEAR(hold.outputs.back().vyaw_rps, p.kp_rps * 0.2 + p.k_slope_rps * 0.05, 1e-12);  // pure hold

  // With the gain, the carried offset moves by gain x the yaw the robot turned since the last valid
  // frame (its IMU; the ideal robot turns as commanded): integrate the commands the run issued.
  p = params();
  const DropoutRun turn = drive(p, 1.0, 1.4, 1.3);
  double last_valid_t = 0, yaw = 0;
  for (std::size_t i = 0; i + 1 < turn.times.size(); ++i) {
    if (turn.outputs[i].fresh) {
      last_valid_t = turn.times[i];
      yaw = 0;
    }
    if (turn.times[i] >= last_valid_t) yaw += turn.outputs[i].vyaw_rps * (turn.times[i + 1] - turn.times[i]);
  }
  const double offset = 0.2 - p.dropout_yaw_gain_per_rad * yaw;
  EXPECT_LT(offset, 0.2 - 0.05);
  EXPECT_NEAR(turn.outputs.back().offset, offset, 1e-9);
  EXPECT_NEAR(turn.outputs.back().vyaw_rps, p.kp_rps * offset + p.k_slope_rps * 0.05, 1e-9);
}

TEST(LineFollow, LongDropoutTimesOutStopsAndStillReportsTheRecovery) {
  const LineFollowParams p = params();
  const DropoutRun r = drive(p, 1.0, 2.5, 3.0);
  const auto lost = of_kind(r.events, "lost_line"), info = of_kind(r.events, "info"),
             back = of_kind(r.events, "line_recovered");
  ASSERT_EQ(lost.size(), 1u);
  ASSERT_EQ(info.size(), 1u);
  ASSERT_EQ(back.size(), 1u);
  // The timeout fires at the first iteration past lost + timeout, whether or not a frame arrived.
  EXPECT_GT(info[0].t_s - r.first_unseen_frame_t, p.lost_line_timeout_s);
  EXPECT_LE(info[0].t_s - r.first_unseen_frame_t, p.lost_line_timeout_s + 0.01 + 1e-9);
  EXPECT_NE(info[0].detail.find("timeout"), std::string::npos);
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    if (r.times[i] < info[0].t_s || r.times[i] >= r.first_seen_again_t) continue;
    EXPECT_EQ(r.outputs[i].mode, LineFollowMode::lost);
    EXPECT_EQ(r.outputs[i].vx_mps, 0.0);
    EXPECT_EQ(r.outputs[i].vyaw_rps, 0.0);
  }
  EXPECT_EQ(r.state.timeouts, 1);
  EXPECT_NEAR(r.state.max_recovery_latency_s, r.first_seen_again_t - r.first_unseen_frame_t, 1e-9);
  EXPECT_EQ(r.outputs.back().mode, LineFollowMode::tracking);
}

TEST(LineFollow, LowConfidenceCountsAsNoLineAndLatenciesKeepTheirMaximum) {
  const LineFollowParams p = params();
  LineFollowState s;
  LineMeasurement m = seen(0.1, 0.0);
  line_follow_step(p, s, &m, kStill, 0.0);
  m.confidence = 0.1;
  LineFollowOutput out = line_follow_step(p, s, &m, kStill, 0.1);
  EXPECT_EQ(out.mode, LineFollowMode::extrapolating);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_NE(out.events[0].detail.find("confidence"), std::string::npos);
  m.confidence = 0.9;
  line_follow_step(p, s, &m, kStill, 0.5);  // 0.4 s
  m.valid = false;
  line_follow_step(p, s, &m, kStill, 1.0);
  m.valid = true;
  line_follow_step(p, s, &m, kStill, 1.2);  // 0.2 s
  EXPECT_NEAR(s.last_recovery_latency_s, 0.2, 1e-9);
  EXPECT_NEAR(s.max_recovery_latency_s, 0.4, 1e-9);
  EXPECT_EQ(s.recoveries, 2);
  EXPECT_EQ(s.lost_line_events, 2);
}

nlohmann::json follow_json() {
  return nlohmann::json::parse(R"({"forward_speed_mps": 0.375, "kp_rps": 1.2, "kd_rad": 0.15,
    "k_slope_rps": 0.0, "max_yaw_rate_rps": 1.5, "lost_line_timeout_s": 1.0, "min_confidence": 0.2,
    "dropout_yaw_gain_per_rad": 1.43, "corner_angle_deg": 90, "corner_turn_in_m": 0.17,
    "corner_speed_mps": 0.05, "corner_yaw_rate_rps": 2.0, "heading_gain_rps_per_rad": 4.0,
    "corner_done_deg": 5.0, "corner_match_m": 0.25, "corner_timeout_s": 5.0})");
}

std::string follow_error(const nlohmann::json& j) {
  try {
    parse_line_follow_params(JsonObject(j, "params.json", "line.follow"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LineFollowParams, ParsedAndValidatedNamingTheField) {
  const LineFollowParams p =
      parse_line_follow_params(JsonObject(follow_json(), "params.json", "line.follow"));
  EXPECT_DOUBLE_EQ(p.forward_speed_mps, 0.375);
  EXPECT_DOUBLE_EQ(p.max_yaw_rate_rps, 1.5);
  const std::pair<const char*, nlohmann::json> bad[] = {{"forward_speed_mps", 4.0},
                                                        {"forward_speed_mps", -0.1},
                                                        {"max_yaw_rate_rps", 4.5},
                                                        {"kp_rps", -1.0},
                                                        {"lost_line_timeout_s", -1.0},
                                                        {"min_confidence", 1.5},
                                                        {"kd_rad", "high"},
                                                        {"dropout_yaw_gain_per_rad", -1.0},
                                                        {"corner_speed_mps", 0.01},
                                                        {"corner_yaw_rate_rps", 5.0},
                                                        {"corner_angle_deg", 0.0},
                                                        {"corner_turn_in_m", 1.0},
                                                        {"heading_gain_rps_per_rad", 0.0},
                                                        {"corner_done_deg", 60.0},
                                                        {"corner_match_m", 0.0},
                                                        {"corner_timeout_s", 0.1}};
  for (const auto& [key, value] : bad) {
    SCOPED_TRACE(key);
    auto j = follow_json();
    j[key] = value;
    EXPECT_NE(follow_error(j).find(std::string("line.follow.") + key), std::string::npos) << follow_error(j);
  }
  const nlohmann::json all = follow_json();
  for (const auto& [key, _] : all.items()) {
    auto j = follow_json();
    j.erase(key);
    EXPECT_NE(follow_error(j).find("missing"), std::string::npos) << key;
  }
  auto j = follow_json();
  j["kp"] = 1.0;
  EXPECT_NE(follow_error(j).find("line.follow.kp"), std::string::npos);
}

}  // namespace
}  // namespace s2d
