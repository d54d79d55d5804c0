// The coordinator's transitions on hand-made sensor snapshots: supervisory range checks, the route
// as data, each transition an event with its reason.
#include <gtest/gtest.h>

#include "agent/nav/coordinator.hpp"

namespace s2d::nav {
namespace {

struct Harness {
  NavParams p;
  std::vector<RouteStep> route;
  CoordinatorState s;
  RobotSensors r;
  double t = 0.0;
  std::vector<TrialEvent> events;
  CoordinatorOutput out;
  Harness(std::vector<RouteStep> rt) : route(std::move(rt)) {
    r.lowstate_stamp_s = r.sport_stamp_s = 0.0;
    r.range_stamp_s = 0.0;
    r.range_front_m = r.range_left_m = r.range_right_m = 2.0;
  }
  void tick(const LineMeasurement* line = nullptr) {
    r.range_stamp_s = t;  // a fresh range reading every iteration
    NavInputs in{t, &r, line, false};
    out = coordinator_step(p, route, s, in);
    events.insert(events.end(), out.events.begin(), out.events.end());
    t += 1.0 / 15.0;
  }
  // An upper transition, read from the event's typed fields.
  bool saw(UpperState from, UpperState to, EventReason why) const {
    for (const auto& e : events)
      if (e.kind == EventKind::transition && e.machine == EventMachine::upper &&
          e.from_state == static_cast<std::uint8_t>(from) && is_transition_to(e, to) && e.reason == why)
        return true;
    return false;
  }
};

LineMeasurement line_ahead() {
  LineMeasurement m;
  m.valid = true;
  m.status = LineStatus::ok;
  m.confidence = 0.9;
  return m;
}

TEST(Coordinator, WaitsForEverySensorStream) {
  Harness h({RouteStep::stair});
  h.r.range_stamp_s = -1.0;
  NavInputs in{0.0, &h.r, nullptr, false};
  const auto out = coordinator_step(h.p, h.route, h.s, in);
  EXPECT_FALSE(h.s.sensors_ready);
  EXPECT_EQ(out.command.kind, SportCommandKind::stop_move);
}

TEST(Coordinator, FrontRangeWithAStairNextStartsTheStairTraversal) {
  Harness h({RouteStep::stair});
  h.r.range_front_m = 0.7f;
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::STAIR_TRAVERSAL);
  EXPECT_TRUE(h.saw(UpperState::LINE_FOLLOW, UpperState::STAIR_TRAVERSAL, EventReason::stair_encounter));
}

TEST(Coordinator, ObstacleInOpenSpaceArcsAwayFromTheNearerSide) {
  Harness h({RouteStep::obstacle, RouteStep::stair});
  const auto line = line_ahead();
  h.tick(&line);
  EXPECT_EQ(h.s.upper, UpperState::LINE_FOLLOW);
  h.r.range_front_m = 0.5f;
  h.r.range_left_m = 0.9f;
  h.r.range_right_m = 2.0f;
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::OBSTACLE_DETECTED);
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::AVOIDANCE);
  EXPECT_EQ(h.s.avoid_side, -1);  // more clearance on the right
  EXPECT_TRUE(h.saw(UpperState::OBSTACLE_DETECTED, UpperState::AVOIDANCE, EventReason::open_space));
  EXPECT_DOUBLE_EQ(h.s.avoid_front_m, 0.5f);  // planned from the front range at the standstill
}

TEST(Coordinator, ObstacleDetectedDecidesOnlyAtAStandstill) {
  Harness h({RouteStep::obstacle, RouteStep::stair});
  const auto line = line_ahead();
  h.tick(&line);
  h.r.range_front_m = 0.7f;
  h.r.odom_velocity_mps[0] = 0.4f;  // still braking
  h.tick();
  ASSERT_EQ(h.s.upper, UpperState::OBSTACLE_DETECTED);
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::OBSTACLE_DETECTED);
  EXPECT_EQ(h.out.command.kind, SportCommandKind::stop_move);
  h.r.odom_velocity_mps[0] = 0.0f;
  h.r.range_front_m = 0.62f;  // where it came to rest
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::AVOIDANCE);
  EXPECT_DOUBLE_EQ(h.s.avoid_front_m, 0.62f);
}

TEST(Coordinator, NoObstacleTriggerWhileALineCornerIsTurned) {
  Harness h({RouteStep::obstacle});
  const auto line = line_ahead();
  h.tick(&line);
  h.s.line.mode = LineFollowMode::corner_turn;  // the beam sweeps sideways over the course
  h.r.range_front_m = 0.5f;
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::LINE_FOLLOW);
  h.s.line.mode = LineFollowMode::tracking;
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::OBSTACLE_DETECTED);
}

TEST(Coordinator, CorridorSignatureEntersTheNarrowCorridorManeuver) {
  Harness h({RouteStep::corridor});
  const auto line = line_ahead();
  h.tick(&line);
  h.r.range_left_m = 0.28f;
  h.r.range_right_m = 0.27f;
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::LINE_FOLLOW);  // one reading is not yet a signature
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::NARROW_CORRIDOR);
  EXPECT_TRUE(h.saw(UpperState::LINE_FOLLOW, UpperState::NARROW_CORRIDOR, EventReason::corridor_signature));
  EXPECT_DOUBLE_EQ(h.s.corridor_enter_t_s, h.t - 1.0 / 15.0);  // entry written once, at the transition
}

TEST(Coordinator, FrontTriggerInsideACorridorChoosesTheCorridor) {
  Harness h({RouteStep::obstacle});
  h.r.range_front_m = 0.5f;
  h.r.range_left_m = 0.3f;
  h.r.range_right_m = 0.3f;
  h.tick();
  h.tick();
  EXPECT_EQ(h.s.upper, UpperState::NARROW_CORRIDOR);
}

TEST(Coordinator, LineEndCompletesTheLineRoute) {
  Harness h({RouteStep::line_end});
  const auto line = line_ahead();
  h.tick(&line);
  LineMeasurement none;
  for (int i = 0; i < 40 && h.s.upper != UpperState::EXIT; ++i) h.tick(&none);
  EXPECT_EQ(h.s.upper, UpperState::EXIT);
  EXPECT_TRUE(h.s.finished);
  EXPECT_FALSE(h.s.failed);
  EXPECT_TRUE(h.saw(UpperState::LINE_FOLLOW, UpperState::EXIT, EventReason::route_complete));
}

TEST(Coordinator, LosingTheLineMidRouteFails) {
  Harness h({RouteStep::obstacle});
  const auto line = line_ahead();
  h.tick(&line);
  LineMeasurement none;
  for (int i = 0; i < 40 && h.s.upper != UpperState::EXIT; ++i) h.tick(&none);
  EXPECT_TRUE(h.s.failed);
  EXPECT_EQ(h.s.failure, EventReason::line_lost);
  EXPECT_EQ(h.s.failure_mode, "line lost");
}

TEST(Coordinator, SummitTurnComesFromTheCourse) {
  Platform p;
  p.climb_side = Side::north;
  p.descend_side = Side::west;
  EXPECT_DOUBLE_EQ(summit_turn_deg(p), -90.0);  // heading south, leave westwards: turn right
  p.descend_side = Side::east;
  EXPECT_DOUBLE_EQ(summit_turn_deg(p), 90.0);
}

}  // namespace
}  // namespace s2d::nav
