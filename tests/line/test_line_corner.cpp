// The line follower's corner behaviour on hand-made measurements: a straight leg ending in a 90 deg
// corner, seen the way the camera sees it (the stem from 0.49 m ahead, the corner's sideways run up to
// 0.83 m ahead, nothing closer), with an ideal robot that turns and walks as commanded. Checks the blind
// approach on odometry, the turn closed on the IMU yaw, the events, and the guards (timeout, another
// tape, a line that runs on).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "agent/nav/line/line_follow.hpp"
#include "shared/math/vec2.hpp"

namespace s2d {
namespace {

// What the camera shows of the floor, body frame: from kNear_m to kFar_m ahead.
constexpr double kNear_m = 0.49, kFar_m = 0.83;
constexpr double kLoopDt_s = 0.01, kFramePeriod_s = 1.0 / 15.0;

// A leg along the world x axis from the origin to a corner at x = corner_x_m, then a leg along
// y (side +1: left, -1: right). The measurement of each frame comes from this geometry.
struct CornerWorld {
  double corner_x_m = 1.2;
  int side = 1;
  double heading_bias_rad = 0.0;  // added to the measured heading (a miscalibrated stem direction)
  bool new_leg_visible = true;    // the leg after the corner shows once the robot faces it
};

// A straight tape in view through body point `on` with body direction `heading_rad`: the offset as the
// pipeline reads it at its look-ahead (~0.65 m ahead; the half image width spans ~0.35 m there).
void see_line(LineMeasurement& m, Vec2 on, double heading_rad, double far_m) {
  m.valid = true;
  m.status = LineStatus::ok;
  m.confidence = 0.9;
  m.heading_rad = heading_rad;
  m.lateral_m = on.y - std::tan(heading_rad) * on.x;
  m.offset = std::clamp((m.lateral_m + std::tan(heading_rad) * 0.65) / 0.35, -1.0, 1.0);
  m.stem_far_m = far_m;
  m.stem_length_m = far_m - kNear_m;
}

LineMeasurement observe(const CornerWorld& w, const LineFollowMotion& robot) {
  LineMeasurement m;
  m.status = LineStatus::too_few_rows;
  const Pose2 pose{{robot.odom_x_m, robot.odom_y_m}, robot.yaw_rad};
  const Vec2 corner = world_to_body(pose, {w.corner_x_m, 0.0});
  const double off_new_leg = wrap_angle(robot.yaw_rad - w.side * kPi / 2);
  if (std::abs(off_new_leg) < deg_to_rad(40.0)) {  // turned onto the new leg
    if (w.new_leg_visible) see_line(m, corner, -off_new_leg, kFar_m);
    return m;
  }
  if (std::abs(robot.yaw_rad) > deg_to_rad(40.0)) return m;  // mid-turn: nothing in view
  if (corner.x > kNear_m + 0.06)                             // the stem below the corner
    see_line(m, corner, -robot.yaw_rad + w.heading_bias_rad, std::min(kFar_m, corner.x));
  if (corner.x > kNear_m - 0.05 && corner.x < kFar_m + 0.05) {  // its sideways run
    m.corner = true;
    m.corner_side = w.side;
    m.corner_ahead_m = corner.x;
    m.corner_lateral_m = corner.y;
  }
  return m;
}

void move(LineFollowMotion& robot, const LineFollowOutput& out, double dt) {
  robot.yaw_rad += out.vyaw_rps * dt;
  robot.odom_x_m += out.vx_mps * std::cos(robot.yaw_rad) * dt;
  robot.odom_y_m += out.vx_mps * std::sin(robot.yaw_rad) * dt;
}

struct Step {
  double t_s;
  LineFollowMotion robot;  // before the step
  LineFollowOutput out;
};

struct CornerRun {
  std::vector<Step> steps;
  std::vector<TrialEvent> events;
  LineFollowState state;
  std::optional<std::size_t> first(LineFollowMode m) const {
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (steps[i].out.mode == m) return i;
    return std::nullopt;
  }
  int count(const std::string& kind) const {
    int n = 0;
    for (const auto& e : events) n += to_string(e.kind) == std::string(kind);
    return n;
  }
};

// `stuck` freezes the robot (it never moves, whatever it is told).
CornerRun run(const LineFollowParams& p, const CornerWorld& w, double until_s, bool stuck = false) {
  CornerRun r;
  LineFollowMotion robot;
  int frame = 0;
  for (int i = 0; i * kLoopDt_s <= until_s + 1e-9; ++i) {
    const double t = i * kLoopDt_s;
    std::optional<LineMeasurement> m;
    if (t + 1e-9 >= frame * kFramePeriod_s) {
      m = observe(w, robot);
      ++frame;
    }
    const LineFollowOutput out = line_follow_step(p, r.state, m ? &*m : nullptr, robot, t);
    r.steps.push_back({t, robot, out});
    r.events.insert(r.events.end(), out.events.begin(), out.events.end());
    if (!stuck) move(robot, out, kLoopDt_s);
  }
  return r;
}

TEST(LineCorner, WalksOnBlindThenTurnsOntoTheNewLegClosedOnTheImuYaw) {
  LineFollowParams p;
  p.corner_turn_in_m = 0.04;  // the ideal robot stops dead: no braking distance to allow for
  for (int side : {1, -1}) {
    SCOPED_TRACE(side);
    CornerWorld w;
    w.side = side;
    const CornerRun r = run(p, w, 6.0);
    // The corner is announced as soon as its sideways run is in view, then walked to blind.
    ASSERT_FALSE(r.events.empty());
    EXPECT_EQ(r.events[0].kind, EventKind::sub_transition);
    EXPECT_NE(r.events[0].detail.find(side > 0 ? "turns left" : "turns right"), std::string::npos);
    const auto approach = r.first(LineFollowMode::corner_approach),
               turn = r.first(LineFollowMode::corner_turn), exit = r.first(LineFollowMode::corner_exit);
    ASSERT_TRUE(approach && turn && exit);
    EXPECT_LT(*approach, *turn);
    EXPECT_LT(*turn, *exit);
    for (std::size_t i = *approach; i < *turn; ++i) {
      EXPECT_DOUBLE_EQ(r.steps[i].out.vx_mps, p.forward_speed_mps);  // not a loss: it keeps walking
      EXPECT_NEAR(r.steps[i].out.vyaw_rps, 0.0, 1e-9);               // straight on the leg's heading
    }
    // The turn starts the turn-in distance before the corner (to within one loop step's walk).
    const double to_corner = w.corner_x_m - r.steps[*turn].robot.odom_x_m;
    EXPECT_LE(to_corner, p.corner_turn_in_m + 1e-9);
    EXPECT_GT(to_corner, p.corner_turn_in_m - p.forward_speed_mps * kLoopDt_s - 1e-9);
    for (std::size_t i = *turn; i < *exit; ++i) {
      const LineFollowOutput& o = r.steps[i].out;
      EXPECT_DOUBLE_EQ(o.vx_mps, p.corner_speed_mps);
      EXPECT_GT(o.vyaw_rps * side, 0.0);
      EXPECT_LE(std::abs(o.vyaw_rps), p.corner_yaw_rate_rps + 1e-12);
    }
    // Done within the tolerance of 90 deg, then on the new leg's line.
    const double heading = r.steps[*exit].robot.yaw_rad;
    EXPECT_NEAR(rad_to_deg(heading), side * p.corner_angle_deg, p.corner_done_deg + 1.0);
    EXPECT_EQ(r.steps.back().out.mode, LineFollowMode::tracking);
    EXPECT_EQ(r.state.corners_taken, 1);
    EXPECT_EQ(r.count("lost_line"), 0);
    EXPECT_EQ(r.state.timeouts, 0);
    // The near-pivot leaves the robot close to the corner: the next leg's start is under it.
    const auto& at_exit = r.steps[*exit].robot;
    EXPECT_LT(std::hypot(at_exit.odom_x_m - w.corner_x_m, at_exit.odom_y_m), 0.08);
  }
}

TEST(LineCorner, TheTurnIsMeasuredFromTheLegsHeadingNotTheRobots) {
  // The stem says the tape runs 6 deg left of the robot: the approach and the turn follow the tape.
  LineFollowParams p;
  CornerWorld w;
  w.side = -1;
  w.heading_bias_rad = deg_to_rad(6.0);
  const CornerRun r = run(p, w, 6.0);
  const auto approach = r.first(LineFollowMode::corner_approach), exit = r.first(LineFollowMode::corner_exit);
  ASSERT_TRUE(approach && exit);
  EXPECT_NEAR(rad_to_deg(r.state.turn_target_yaw_rad),
              rad_to_deg(r.steps[*approach].robot.yaw_rad) + 6.0 - 90.0, 1.5);
  EXPECT_GT(r.steps[*approach].out.vyaw_rps, 0.0);  // holds the leg's heading: turns left toward it
}

TEST(LineCorner, NoLineAfterTheTurnIsADropoutThatRecovers) {
  LineFollowParams p;
  CornerWorld w;
  w.new_leg_visible = false;
  const auto exit_at = run(p, w, 4.0).first(LineFollowMode::corner_exit);
  ASSERT_TRUE(exit_at);
  CornerRun r = run(p, w, *exit_at * kLoopDt_s + 0.3);  // stop inside the dropout
  const auto exit = r.first(LineFollowMode::corner_exit);
  ASSERT_TRUE(exit);
  ASSERT_EQ(r.count("lost_line"), 1);
  for (const auto& e : r.events)
    if (e.kind == EventKind::lost_line) {
      EXPECT_NE(e.detail.find("after the corner"), std::string::npos) << e.detail;
      EXPECT_GE(e.t_s, r.steps[*exit].t_s);
      EXPECT_LT(e.t_s, r.steps[*exit].t_s + kFramePeriod_s + 1e-9);
    }
  // Meanwhile it walks on along the new leg's heading (the carried line points straight along it).
  const auto dropout = r.first(LineFollowMode::extrapolating);
  ASSERT_TRUE(dropout);
  EXPECT_DOUBLE_EQ(r.steps[*dropout].out.vx_mps, p.forward_speed_mps);
  // The leg shows up again: recovered, with its latency.
  w.new_leg_visible = true;
  LineFollowMotion robot = r.steps.back().robot;
  const LineMeasurement m = observe(w, robot);
  ASSERT_TRUE(m.valid);
  const double t = r.steps[*dropout].t_s + 0.4;
  const LineFollowOutput out = line_follow_step(p, r.state, &m, robot, t);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].kind, EventKind::line_recovered);
  EXPECT_NEAR(r.state.last_recovery_latency_s, 0.4, 1e-9);
  EXPECT_EQ(out.mode, LineFollowMode::tracking);
}

TEST(LineCorner, ACornerNotReachedInTimeStopsTheRobot) {
  LineFollowParams p;
  CornerWorld w;
  w.corner_x_m = 0.52;  // in view from the start, its stem already too short to be a line
  const CornerRun r = run(p, w, p.corner_timeout_s + 0.5, /*stuck=*/true);
  EXPECT_EQ(r.steps.front().out.mode, LineFollowMode::corner_approach);
  EXPECT_EQ(r.steps.back().out.mode, LineFollowMode::lost);
  EXPECT_EQ(r.steps.back().out.vx_mps, 0.0);
  EXPECT_EQ(r.state.timeouts, 1);
  EXPECT_EQ(r.count("lost_line"), 1);  // a loss, so a later recovery pairs with it
  EXPECT_EQ(r.state.lost_line_events, 1);
  int infos = 0;
  for (const auto& e : r.events)
    if (e.kind == EventKind::info) {
      ++infos;
      EXPECT_NE(e.detail.find("corner"), std::string::npos);
      EXPECT_GT(e.t_s, p.corner_timeout_s);
      EXPECT_LE(e.t_s, p.corner_timeout_s + kLoopDt_s + 1e-9);
    }
  EXPECT_EQ(infos, 1);
}

TEST(LineCorner, AnotherTapeIsNotThePendingCornerAndALineRunningOnCancelsIt) {
  const LineFollowParams p;
  LineFollowState s;
  LineFollowMotion robot;
  LineMeasurement m;
  m.valid = true;
  m.status = LineStatus::ok;
  m.confidence = 0.9;
  m.stem_far_m = 0.7;
  m.stem_length_m = 0.2;
  m.corner = true;
  m.corner_side = 1;
  m.corner_ahead_m = 0.75;
  line_follow_step(p, s, &m, robot, 0.0);
  ASSERT_EQ(s.corner_side, 1);
  EXPECT_NEAR(s.corner_at_m, 0.75, 1e-12);
  // The same corner, a little nearer than predicted: refined.
  robot.odom_x_m = 0.1;
  m.corner_ahead_m = 0.62;
  line_follow_step(p, s, &m, robot, 0.1);
  EXPECT_NEAR(s.corner_at_m, 0.72, 1e-12);
  // A sideways run far from the prediction, or on the other side: another tape, ignored.
  m.corner_ahead_m = 0.62 + p.corner_match_m + 0.05;
  line_follow_step(p, s, &m, robot, 0.2);
  m.corner_ahead_m = 0.62;
  m.corner_side = -1;
  line_follow_step(p, s, &m, robot, 0.3);
  EXPECT_EQ(s.corner_side, 1);
  EXPECT_NEAR(s.corner_at_m, 0.72, 1e-12);
  // The line seen running on well past the expected corner: it was not a corner of this line.
  m.corner = false;
  m.stem_far_m = 0.62 + p.corner_match_m + 0.05;
  const LineFollowOutput out = line_follow_step(p, s, &m, robot, 0.4);
  EXPECT_EQ(s.corner_side, 0);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_NE(out.events[0].detail.find("cancelled"), std::string::npos);
  EXPECT_EQ(out.mode, LineFollowMode::tracking);
}

}  // namespace
}  // namespace s2d
