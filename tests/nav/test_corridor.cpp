// The corridor maneuver on hand-made range and yaw inputs: turn direction from the ranges, yaw
// segments closed on integrated IMU yaw with vx = 0.02 m/s, the push, and the exit when the
// corridor signature disappears (Section 4.3).
#include <gtest/gtest.h>

#include <cmath>

#include "agent/nav/corridor_maneuver.hpp"

namespace s2d::nav {
namespace {

// A kinematic stand-in for the robot: integrates the commanded yaw rate and forward speed.
struct Bench {
  CorridorParams p;
  CorridorState s;
  RobotSensors r;
  double t = 0.0;
  std::vector<std::string> transitions;
  CorridorOutput out;
  void tick(double front, double left, double right, bool fresh = true) {
    r.range_front_m = static_cast<float>(front);
    r.range_left_m = static_cast<float>(left);
    r.range_right_m = static_cast<float>(right);
    NavInputs in{t, &r, nullptr, fresh};
    out = corridor_step(p, 0.45, s, in);
    for (const auto& e : out.events)
      if (e.kind == "sub_transition") transitions.push_back(e.detail.substr(0, e.detail.find(':')));
    const double dt = 1.0 / 15.0;
    if (out.command.kind == SportCommandKind::move) {
      r.imu_rpy_rad[2] += static_cast<float>(out.command.vyaw_rps * dt);
      r.odom_position_m[0] += static_cast<float>(out.command.vx_mps * dt);
    }
    t += dt;
  }
};

TEST(Corridor, SplitManeuverTurnsTowardsTheOpenSideAndExits) {
  Bench b;
  b.tick(1.0, 0.27, 0.28);  // walking leg 1
  EXPECT_EQ(b.s.phase, CorridorPhase::APPROACH);
  b.tick(0.40, 0.27, 1.60);  // corner ahead, leg 2 opens on the right
  EXPECT_EQ(b.s.phase, CorridorPhase::YAW1);
  EXPECT_EQ(b.s.turn_sign, -1);
  int guard = 0;
  while (b.s.phase == CorridorPhase::YAW1 && guard++ < 200) {
    b.tick(0.5, 0.3, 1.0);
    if (b.s.phase == CorridorPhase::YAW1) {
      EXPECT_DOUBLE_EQ(b.out.command.vx_mps, 0.02);  // kept during the yaw (gait switching)
      EXPECT_LT(b.out.command.vyaw_rps, 0.0);
    }
  }
  ASSERT_EQ(b.s.phase, CorridorPhase::PUSH);
  EXPECT_NEAR(b.r.imu_rpy_rad[2], -45.0 * 3.14159265 / 180.0, 0.05);  // closed on integrated yaw
  const float x_before = b.r.odom_position_m[0];
  while (b.s.phase == CorridorPhase::PUSH && guard++ < 400) b.tick(0.5, 0.3, 1.0);
  EXPECT_NEAR(b.r.odom_position_m[0] - x_before, 0.10, 0.015);
  while (b.s.phase == CorridorPhase::YAW2 && guard++ < 600) b.tick(0.5, 0.3, 1.0);
  ASSERT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  EXPECT_NEAR(b.r.imu_rpy_rad[2], -90.0 * 3.14159265 / 180.0, 0.08);
  b.tick(1.5, 2.0, 0.27);
  b.tick(1.5, 2.0, 0.27);
  b.tick(1.5, 2.0, 0.27);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);  // a beam still looks down the old leg: not an exit
  b.tick(1.5, 0.27, 0.27);
  b.tick(1.5, 0.27, 0.27);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);  // in the new leg
  b.tick(1.5, 0.9, 0.27);
  b.tick(1.5, 0.9, 0.27, false);  // not a new range reading: does not count
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  b.tick(1.5, 1.2, 0.3);
  EXPECT_EQ(b.s.phase, CorridorPhase::DONE);
  const std::vector<std::string> expected{"APPROACH -> YAW1", "YAW1 -> PUSH", "PUSH -> YAW2", "YAW2 -> EXIT_WALK",
                                          "EXIT_WALK -> DONE"};
  EXPECT_EQ(b.transitions, expected);
  EXPECT_NEAR(b.s.min_lateral_range_m, 0.27, 1e-6);
}

TEST(Corridor, InPlaceBaselineYawsNinetyWithoutForwardSpeed) {
  Bench b;
  b.p.maneuver = CorridorManeuver::inplace;
  b.tick(0.40, 1.60, 0.27);  // opening on the left
  EXPECT_EQ(b.s.phase, CorridorPhase::INPLACE_YAW);
  EXPECT_EQ(b.s.turn_sign, 1);
  b.tick(0.5, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, 0.0);
  EXPECT_GT(b.out.command.vyaw_rps, 0.0);
  int guard = 0;
  while (b.s.phase == CorridorPhase::INPLACE_YAW && guard++ < 400) b.tick(0.5, 1.0, 0.3);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  EXPECT_NEAR(b.r.imu_rpy_rad[2], 90.0 * 3.14159265 / 180.0, 0.08);
}

TEST(Corridor, GivesUpAfterTheTimeout) {
  Bench b;
  b.p.timeout_s = 2.0;
  for (int i = 0; i < 40; ++i) b.tick(1.0, 0.27, 0.28);  // never reaches a corner
  EXPECT_EQ(b.s.phase, CorridorPhase::FAILED);
  EXPECT_EQ(b.out.command.kind, SportCommandKind::stop_move);
}

}  // namespace
}  // namespace s2d::nav
