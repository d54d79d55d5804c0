// The trot's yaw pivot (robot.json sport.yaw_pivot_ahead_m) and the range beams' origin
// (ranges.origin_x_m): a slow turn swings the body origin about a point ahead of it, a walking turn
// does not, and the beams start where the model says.
#include <gtest/gtest.h>

#include <cmath>

#include "shared/math/geometry.hpp"
#include "tests/sim/sim_fixtures.hpp"

namespace s2d {
namespace {

using test::model_at;
using test::run_for;

// Open floor of the line-only course, away from every wall and the obstacle.
constexpr Vec2 kOpen{1.0, 1.0};

struct TurnResult {
  Vec2 shift_start_frame;  // body origin displacement in the start heading's frame, m
  double turned_rad;       // heading change made
};

// Commands a yaw at `vx` until the heading has changed by ~90 deg to the right, then stops and
// lets the body settle.
TurnResult turn_right(const sim::SimModel& m, double vx) {
  sim::SimState s = sim::init_state(m, 7);
  const Pose2 start = s.pose;
  double turned = 0.0;
  for (int i = 0; i < 200 && turned < deg_to_rad(80.0); ++i) {
    run_for(m, s, 0.05, {SportCommandKind::move, vx, 0.0, -0.5});
    turned = start.yaw_rad - s.pose.yaw_rad;
  }
  run_for(m, s, 1.5, test::stop());
  const Vec2 d = s.pose.position_m - start.position_m;
  return {rotate(d, -start.yaw_rad), start.yaw_rad - s.pose.yaw_rad};
}

TEST(YawPivot, SlowTurnSwingsTheOriginAboutThePivotAhead) {
  sim::SimModel m = model_at("line", kOpen, 0);
  const double d = m.robot.sport.yaw_pivot_ahead_m;
  ASSERT_GT(d, 0.0);  // the shipped model turns about a point ahead of the body origin
  const TurnResult r = turn_right(m, 0.0);
  ASSERT_GT(r.turned_rad, deg_to_rad(80.0));
  // Rotation about P = c0 + d h0 by -theta: c = P - d h(theta), so the shift is d (h0 - h(theta)).
  const double th = r.turned_rad;
  EXPECT_NEAR(r.shift_start_frame.x, d * (1.0 - std::cos(th)), 0.004);
  EXPECT_NEAR(r.shift_start_frame.y, d * std::sin(th), 0.004);  // outwards: to the left of a right turn
}

TEST(YawPivot, PivotAtTheOriginTurnsOnTheSpot) {
  sim::SimModel m = model_at("line", kOpen, 0);
  m.robot.sport.yaw_pivot_ahead_m = 0.0;
  const TurnResult r = turn_right(m, 0.0);
  ASSERT_GT(r.turned_rad, deg_to_rad(80.0));
  EXPECT_LT(norm(r.shift_start_frame), 0.004);
}

TEST(YawPivot, WalkingFasterThanTheFadeSpeedTurnsAboutTheOrigin) {
  sim::SimModel with = model_at("line", kOpen, 0);
  sim::SimModel without = with;
  without.robot.sport.yaw_pivot_ahead_m = 0.0;
  const double vx = 1.5 * with.robot.sport.yaw_pivot_fade_speed_mps;
  // Once up to speed the two walk the same arc: compare the paths after the first half-second.
  sim::SimState a = sim::init_state(with, 5), b = sim::init_state(without, 5);
  run_for(with, a, 0.8, {SportCommandKind::move, vx, 0.0, 0.0});
  run_for(without, b, 0.8, {SportCommandKind::move, vx, 0.0, 0.0});
  const Vec2 a0 = a.pose.position_m, b0 = b.pose.position_m;
  run_for(with, a, 2.0, {SportCommandKind::move, vx, 0.0, -0.5});
  run_for(without, b, 2.0, {SportCommandKind::move, vx, 0.0, -0.5});
  EXPECT_LT(norm((a.pose.position_m - a0) - (b.pose.position_m - b0)), 0.002);
  EXPECT_NEAR(a.pose.yaw_rad, b.pose.yaw_rad, 1e-6);
}

// Corridor leg 1: axis y = 3.5, wall faces at y = 3.225 and 3.775; the outer east wall's face at
// x = 4.575 ends the leg.
TEST(RangeOrigin, BeamsStartAtTheConfiguredPointAhead) {
  sim::SimModel m = model_at("corridor", {3.6, 3.5}, 10.0);
  m.robot.ranges.origin_x_m = 0.0;
  sim::SimState s = sim::init_state(m, 3);
  s.pitch_rad = s.roll_rad = 0.0;
  const auto at_origin = sim::cast_ranges(m, s);
  m.robot.ranges.origin_x_m = 0.2;
  const auto ahead = sim::cast_ranges(m, s);
  const double yaw = s.pose.yaw_rad;
  const Vec2 head = s.pose.position_m + 0.2 * unit_from_yaw(yaw);
  const double left_face = 3.775, right_face = 3.225, east_face = 4.575;
  // Left and right beams (yaw +- 90 deg) to the leg's walls, the front beam to the east wall; the cast
  // takes the wall's half thickness off along the beam, not its normal (0.15 mm at 10 deg).
  constexpr double kTol = 5e-4;
  EXPECT_NEAR(ahead[1], (left_face - head.y) / std::cos(yaw), kTol);
  EXPECT_NEAR(ahead[2], (head.y - right_face) / std::cos(yaw), kTol);
  EXPECT_NEAR(ahead[0], (east_face - head.x) / std::cos(yaw), kTol);
  EXPECT_NEAR(at_origin[1], (left_face - s.pose.position_m.y) / std::cos(yaw), kTol);
  EXPECT_LT(ahead[0], at_origin[0]);
}

}  // namespace
}  // namespace s2d
