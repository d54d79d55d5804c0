// The corridor maneuver on hand-made range and yaw inputs: the creep to the stop position, turn
// direction from the ranges, yaw segments closed on integrated IMU yaw with vx = 0.02 m/s and
// anticipating the rate response, the push, and the exit when the corridor signature disappears
// (Section 4.3).
#include <gtest/gtest.h>

#include <cmath>

#include "agent/nav/corridor_maneuver.hpp"
#include "shared/math/vec2.hpp"

namespace s2d::nav {
namespace {

// A stand-in for the robot: the yaw rate follows the command after a latency with a first-order
// response (as a trot does), and the forward speed integrates into odometry x.
struct Bench {
  CorridorParams p;
  CorridorState s;
  RobotSensors r;
  double t = 0.0;
  double latency_s = 0.03, yaw_tau_s = 0.12;
  double yaw_rad = 0.0, rate_rps = 0.0;
  double pending_rate = 0.0, pending_at = 0.0;
  std::vector<std::string> transitions;
  BehaviorOutput out;
  bool entered = false;
  double prev_t = 0.0;
  void physics(double dt) {
    const int n = 50;
    for (int i = 0; i < n; ++i) {
      const double h = dt / n;
      if (t + i * h >= pending_at) rate_rps += (pending_rate - rate_rps) * h / yaw_tau_s;
      yaw_rad += rate_rps * h;
    }
    r.imu_rpy_rad[2] = static_cast<float>(yaw_rad);
    r.gyro_rps[2] = static_cast<float>(rate_rps);
  }
  void tick(double front, double left, double right, bool fresh = true) {
    r.range_front_m = static_cast<float>(front);
    r.range_left_m = static_cast<float>(left);
    r.range_right_m = static_cast<float>(right);
    NavInputs in{t, &r, nullptr, fresh, t - prev_t};
    prev_t = t;
    NavParams np;
    np.corridor = p;
    np.obstacle.corridor_threshold_m = 0.45;
    out = tick_behavior(np, s, in, entered);
    for (const auto& e : out.events)
      if (e.kind == EventKind::sub_transition && e.machine == EventMachine::corridor)
        transitions.push_back(std::string(to_string(static_cast<CorridorPhase>(e.from_state))) + " -> " +
                              to_string(static_cast<CorridorPhase>(e.to_state)));
    const double dt = 1.0 / 15.0;
    pending_rate = out.command.kind == SportCommandKind::move ? out.command.vyaw_rps : 0.0;
    pending_at = t + latency_s;
    if (out.command.kind == SportCommandKind::move)
      r.odom_position_m[0] += static_cast<float>(out.command.vx_mps * dt);
    physics(dt);
    t += dt;
  }
  // Runs until the phase changes (or a guard), with constant ranges.
  void until_not(CorridorPhase ph, double front, double left, double right) {
    for (int guard = 0; s.phase == ph && guard < 600; ++guard) tick(front, left, right);
  }
  // The yaw the body settles at once the rate has decayed.
  double settled_yaw_deg() {
    pending_rate = 0.0;
    physics(1.5);
    return rad_to_deg(yaw_rad);
  }
};

TEST(Corridor, YawClosureStopsWhenTheRemainingAngleIsWithinTheBrakingAngle) {
  // 10 deg left at 0.5 rad/s with a 0.17 s lead: 4.9 deg still to come after the stop; not yet.
  EXPECT_FALSE(yaw_closed(deg_to_rad(10), 0.5, 0.17, 1.0 / 15));
  // 5.5 deg left: stopping now ends 0.6 deg short, one period later would end 1.3 deg over.
  EXPECT_TRUE(yaw_closed(deg_to_rad(5.5), 0.5, 0.17, 1.0 / 15));
  EXPECT_FALSE(yaw_closed(deg_to_rad(7.0), 0.5, 0.17, 1.0 / 15));
  // Not turning yet: only a reached target closes; past the target always closes.
  EXPECT_FALSE(yaw_closed(deg_to_rad(1), 0.0, 0.17, 1.0 / 15));
  EXPECT_TRUE(yaw_closed(deg_to_rad(-0.5), 0.0, 0.17, 1.0 / 15));
  // No lead: closes on the nearest tick to the target.
  EXPECT_FALSE(yaw_closed(deg_to_rad(2.0), 0.5, 0.0, 1.0 / 15));
  EXPECT_TRUE(yaw_closed(deg_to_rad(0.9), 0.5, 0.0, 1.0 / 15));
}

TEST(Corridor, CreepsToTheStopPositionAndStandsOffTheOuterWall) {
  Bench b;
  b.tick(1.0, 0.27, 0.28);
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, b.p.approach_speed_mps);
  b.tick(0.65, 0.27, 0.28);  // within corner_slow_m: creep
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, b.p.corner_speed_mps);
  EXPECT_EQ(b.s.turn_sign, 0);
  b.tick(0.55, 0.27, 1.60);  // the opening shows on the right: shift right, away from the outer wall
  EXPECT_EQ(b.s.turn_sign, -1);
  EXPECT_LT(b.out.command.vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, b.p.corner_speed_mps);
  b.tick(0.47, 0.31, 1.60);  // the front trigger: stop, keep shifting
  EXPECT_TRUE(b.s.at_corner);
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, 0.0);
  EXPECT_LT(b.out.command.vy_mps, 0.0);
  EXPECT_EQ(b.s.phase, CorridorPhase::APPROACH);
  // At the outer-range set-point the lateral command ends; the yaw waits for the settle time.
  b.tick(0.46, b.p.corner_outer_range_m, 1.60);
  EXPECT_EQ(b.out.command.vy_mps, 0.0);
  EXPECT_EQ(b.s.phase, CorridorPhase::APPROACH);
  b.until_not(CorridorPhase::APPROACH, 0.46, b.p.corner_outer_range_m, 1.60);
  EXPECT_EQ(b.s.phase, CorridorPhase::YAW1);
  EXPECT_GE(b.t - b.s.corner_t_s, b.p.corner_settle_s);
}

TEST(Corridor, InPlaceBaselineTurnsWhereItWalkedWithoutTheShift) {
  Bench b;
  b.p.maneuver = CorridorManeuver::inplace;
  b.tick(0.55, 1.60, 0.27);  // opening on the left
  EXPECT_EQ(b.s.turn_sign, 1);
  EXPECT_DOUBLE_EQ(b.out.command.vy_mps, 0.0);
  b.tick(0.46, 1.60, 0.27);
  b.until_not(CorridorPhase::APPROACH, 0.46, 1.60, 0.27);
  ASSERT_EQ(b.s.phase, CorridorPhase::INPLACE_YAW);
  b.tick(0.5, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(b.out.command.vx_mps, 0.0);  // no forward speed: the in-place gait
  EXPECT_GT(b.out.command.vyaw_rps, 0.0);
  b.until_not(CorridorPhase::INPLACE_YAW, 0.5, 1.0, 0.3);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  EXPECT_NEAR(b.settled_yaw_deg(), 90.0, 1.5);
}

TEST(Corridor, SplitManeuverTurnsTowardsTheOpenSideAndExits) {
  Bench b;
  b.tick(1.0, 0.27, 0.28);  // walking leg 1
  EXPECT_EQ(b.s.phase, CorridorPhase::APPROACH);
  b.tick(0.46, 0.27, 1.60);  // corner ahead, leg 2 opens on the right
  b.until_not(CorridorPhase::APPROACH, 0.46, b.p.corner_outer_range_m, 1.60);
  ASSERT_EQ(b.s.phase, CorridorPhase::YAW1);
  EXPECT_EQ(b.s.turn_sign, -1);
  for (int guard = 0; b.s.phase == CorridorPhase::YAW1 && guard < 200; ++guard) {
    b.tick(0.5, 0.3, 1.0);
    if (b.s.phase == CorridorPhase::YAW1) {
      EXPECT_DOUBLE_EQ(b.out.command.vx_mps, 0.02);  // kept during the yaw (gait switching)
      EXPECT_LT(b.out.command.vyaw_rps, 0.0);
    }
  }
  ASSERT_EQ(b.s.phase, CorridorPhase::PUSH);
  const float x_before = b.r.odom_position_m[0];
  b.until_not(CorridorPhase::PUSH, 0.5, 0.3, 1.0);
  EXPECT_NEAR(b.r.odom_position_m[0] - x_before, 0.10, 0.015);
  // The push held the first yaw's heading: the residual turn after its closure is gone.
  EXPECT_NEAR(rad_to_deg(b.yaw_rad), -45.0, 1.5);
  b.until_not(CorridorPhase::YAW2, 0.5, 0.3, 1.0);
  ASSERT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  b.tick(1.5, 2.0, 0.27);
  b.tick(1.5, 2.0, 0.27);
  b.tick(1.5, 2.0, 0.27);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);  // a beam still looks down the old leg: not an exit
  EXPECT_NEAR(rad_to_deg(b.yaw_rad), -90.0, 1.5);  // closed against the entry heading
  b.tick(1.5, 0.27, 0.27);
  b.tick(1.5, 0.27, 0.27);
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);  // in the new leg
  b.tick(1.5, 0.9, 0.27);
  b.tick(1.5, 0.9, 0.27, false);  // not a new range reading: does not count
  EXPECT_EQ(b.s.phase, CorridorPhase::EXIT_WALK);
  b.tick(1.5, 1.2, 0.3);
  EXPECT_EQ(b.s.phase, CorridorPhase::DONE);
  const std::vector<std::string> expected{"APPROACH -> YAW1", "YAW1 -> PUSH", "PUSH -> YAW2",
                                          "YAW2 -> EXIT_WALK", "EXIT_WALK -> DONE"};
  EXPECT_EQ(b.transitions, expected);
  EXPECT_NEAR(b.s.min_lateral_range_m, 0.27, 1e-6);
}

TEST(Corridor, AnticipatedClosureLandsOnTheAngleWhereAPlainOneOvershoots) {
  auto settle_after_yaw1 = [](double lead_s) {
    Bench b;
    b.p.yaw_stop_lead_s = lead_s;
    b.tick(0.46, 0.35, 1.60);
    b.until_not(CorridorPhase::APPROACH, 0.46, 0.35, 1.60);
    b.until_not(CorridorPhase::YAW1, 0.5, 0.3, 1.0);
    return -b.settled_yaw_deg();  // the push's heading hold is not applied: the yaw alone
  };
  const double anticipated = settle_after_yaw1(0.17);
  const double plain = settle_after_yaw1(0.0);
  EXPECT_NEAR(anticipated, 45.0, 1.5);
  EXPECT_GT(plain, 47.5);  // the rate's lag carries it on by ~rate x (latency + tau) = 4.3 deg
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
