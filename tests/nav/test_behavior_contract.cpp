// Every sub-controller on the one contract (agent/nav/behavior.hpp): entered once, then stepped,
// reporting its end through `status` (and why through `reason`), never through a mode, a flag or a
// phase the caller has to know.
#include <gtest/gtest.h>

#include "agent/nav/avoidance.hpp"
#include "agent/nav/corridor_maneuver.hpp"
#include "agent/nav/stair_traversal.hpp"

namespace s2d::nav {
namespace {

RobotSensors standing() {
  RobotSensors r;
  r.lowstate_stamp_s = r.sport_stamp_s = r.range_stamp_s = 0.0;
  r.range_front_m = r.range_left_m = r.range_right_m = 2.0f;
  r.foot_force = {30, 30, 30, 30};
  return r;
}

// Steps `s` at 15 Hz from t = 0 until it leaves `running` (or `seconds` pass).
template <class P, class S>
BehaviorOutput run_until_done(const P& p, S& s, RobotSensors& r, double seconds, const LineMeasurement* line = nullptr) {
  bool entered = false;
  BehaviorOutput b;
  for (int i = 0; i < static_cast<int>(seconds * 15); ++i) {
    NavInputs in{i / 15.0, &r, line, true, 1.0 / 15.0};
    b = tick_behavior(p, s, in, entered);
    EXPECT_TRUE(entered);
    if (b.status != Status::running) return b;
  }
  return b;
}

TEST(BehaviorContract, LineFollowingFailsWhenTheLineIsLost) {
  const NavParams p;
  LineFollowState s;
  LineMeasurement seen;
  seen.valid = true;
  seen.status = LineStatus::ok;
  seen.confidence = 0.9;
  LineMeasurement none;
  bool entered = false;
  BehaviorOutput b;
  int i = 0;
  for (; i < 10; ++i) {
    b = tick_behavior(p.line_follow, s, LineFollowInputs{i / 15.0, 1.0 / 15.0, &seen, {}}, entered);
    ASSERT_EQ(b.status, Status::running);
    EXPECT_EQ(b.command.kind, SportCommandKind::move);
  }
  for (; i < 60 && b.status == Status::running; ++i)
    b = tick_behavior(p.line_follow, s, LineFollowInputs{i / 15.0, 1.0 / 15.0, &none, {}}, entered);
  EXPECT_EQ(b.status, Status::failed);
  EXPECT_EQ(b.reason, EventReason::line_lost);
  EXPECT_EQ(b.command.kind, SportCommandKind::stop_move);
  EXPECT_NEAR(i / 15.0 - 10 / 15.0, p.line_follow.lost_line_timeout_s, 2.0 / 15.0);
}

TEST(BehaviorContract, ReacquisitionSucceedsOnConfirmedFramesAndFailsAtItsTimeout) {
  const NavParams p;
  RobotSensors r = standing();
  LineMeasurement seen;
  seen.valid = true;
  seen.status = LineStatus::ok;
  seen.confidence = 0.9;
  ReacquireState found;  // unplanned: straight ahead, the line in view
  BehaviorOutput b = run_until_done(p, found, r, 5.0, &seen);
  EXPECT_EQ(b.status, Status::succeeded);
  EXPECT_EQ(found.phase, ReacquirePhase::FOUND);
  ReacquireState lost;
  LineMeasurement none;
  b = run_until_done(p, lost, r, p.reacquire.timeout_s + 2.0, &none);
  EXPECT_EQ(b.status, Status::failed);
  EXPECT_EQ(b.reason, EventReason::late_reacquisition);
  EXPECT_EQ(lost.phase, ReacquirePhase::FAILED);
}

TEST(BehaviorContract, AvoidancePlansOnEntryAndSucceedsWhenTheArcIsDone) {
  const NavParams p;
  RobotSensors r = standing();
  AvoidanceState s;
  s.side = 1;
  s.front_m = 0.6;
  bool entered = false;
  const BehaviorOutput first = tick_behavior(p, s, NavInputs{0.0, &r, nullptr, true}, entered);
  ASSERT_FALSE(first.events.empty());  // on_enter's plan, logged on the entry tick
  EXPECT_EQ(first.events.front().kind, EventKind::info);
  EXPECT_GT(s.plan.away_radius_m, 0.0);
  r.imu_rpy_rad[2] = 1.2f;  // turned well past the tangent, front clear
  const BehaviorOutput b = tick_behavior(p, s, NavInputs{0.1, &r, nullptr, true, 0.1}, entered);
  EXPECT_EQ(b.status, Status::succeeded);
}

TEST(BehaviorContract, TheCorridorManeuverFailsAtItsTimeout) {
  const NavParams p;
  RobotSensors r = standing();
  r.range_left_m = r.range_right_m = 0.3f;  // between walls, the corner never comes
  CorridorState s;
  const BehaviorOutput b = run_until_done(p, s, r, p.corridor.timeout_s + 2.0);
  EXPECT_EQ(b.status, Status::failed);
  EXPECT_EQ(b.reason, EventReason::corridor_timeout);
  EXPECT_EQ(s.phase, CorridorPhase::FAILED);
}

TEST(BehaviorContract, TheCorridorManeuverSucceedsWhenTheSignatureIsGone) {
  const NavParams p;
  RobotSensors r = standing();
  CorridorState s;
  bool entered = false;
  tick_behavior(p, s, NavInputs{0.0, &r, nullptr, true}, entered);
  s.phase = CorridorPhase::EXIT_WALK;  // turned; the new leg's walls seen once, then open space
  s.walls_again = true;
  BehaviorOutput b;
  for (int i = 1; i < 40 && b.status == Status::running; ++i)
    b = tick_behavior(p, s, NavInputs{i / 15.0, &r, nullptr, true, 1.0 / 15.0}, entered);
  EXPECT_EQ(b.status, Status::succeeded);
  EXPECT_EQ(b.reason, EventReason::corridor_complete);
  EXPECT_EQ(s.phase, CorridorPhase::DONE);
}

TEST(BehaviorContract, TheStairTraversalSucceedsOnceDescended) {
  StairParams p;
  StairState s;
  bool entered = false;
  double x = 0.0;
  BehaviorOutput b;
  auto at = [&](double t, double pitch) {
    return StairInputs{t, t > 0 ? 1.0 / 15.0 : 0.0, pitch, 0.0, {30, 30, 30, 30}, x, 0.0};
  };
  b = tick_behavior(p, s, at(0.0, 0.0), entered);
  EXPECT_EQ(s.phase, StairPhase::UP);
  s.phase = StairPhase::DOWN;  // past the summit: nose down over the edge, then level
  int i = 1;
  for (; i < 15 * 20 && b.status == Status::running; ++i) {
    const double t = i / 15.0;
    b = tick_behavior(p, s, at(t, t < 2.0 ? p.down_nose_down_deg + 5.0 : 0.0), entered);
  }
  EXPECT_EQ(b.status, Status::succeeded);
  EXPECT_EQ(s.phase, StairPhase::EXIT);
}

}  // namespace
}  // namespace s2d::nav
