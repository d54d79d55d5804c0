// The sport service as the simulated Go2 implements it: latency, limits, the 1 s command hold,
// gait switching at very low speed, and stepping that stops when standing.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/sim_fixtures.hpp"

namespace s2d {
namespace {

using test::move;
using test::stop;

sim::SimModel open_floor() { return test::model_at("line", {2.0, 2.0}, 0); }

void step_for(const sim::SimModel& m, sim::SimState& s, double seconds) {
  for (long k = 0; k < std::lround(seconds / sim::kStep_s); ++k) sim::step(m, s, sim::kStep_s);
}

TEST(SimSport, OneMoveIsHeldForOneSecondThenTheRobotStops) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 1);
  sim::send_command(m, s, move(0.4));
  step_for(m, s, 0.9);
  EXPECT_GT(s.ground_speed_mps, 0.3);
  EXPECT_EQ(s.mode, sim::SportMode::locomotion);
  step_for(m, s, 1.5);  // hold runs out 1 s after the command acted
  EXPECT_LT(std::abs(s.ground_speed_mps), 0.01);
  EXPECT_EQ(s.mode, sim::SportMode::balance_stand);
  EXPECT_FALSE(s.stepping);  // stepping stops with the robot standing still
  for (const auto& f : s.feet) EXPECT_TRUE(f.in_stance);
}

TEST(SimSport, ReSentMovesKeepItWalking) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 2);
  test::run_for(m, s, 3.0, move(0.4));
  EXPECT_GT(s.ground_speed_mps, 0.35);
}

TEST(SimSport, CommandsActAfterTheLatency) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 3);
  sim::send_command(m, s, move(0.4));
  step_for(m, s, m.robot.sport.command_latency_s * 0.5);
  EXPECT_EQ(s.mode, sim::SportMode::balance_stand);
  step_for(m, s, m.robot.sport.command_latency_s);
  EXPECT_EQ(s.mode, sim::SportMode::locomotion);
}

TEST(SimSport, MoveIsClampedToTheApiLimitsAndNonFiniteIsIgnored) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 4);
  sim::send_command(m, s, {SportCommandKind::move, 9.0, -3.0, 10.0});
  step_for(m, s, 0.1);
  EXPECT_DOUBLE_EQ(s.target_vx_mps, 3.8);
  EXPECT_DOUBLE_EQ(s.target_vy_mps, -1.0);
  EXPECT_DOUBLE_EQ(s.target_vyaw_rps, 4.0);
  sim::send_command(m, s, {SportCommandKind::move, std::nan(""), 0.0, 0.0});
  step_for(m, s, 0.1);
  EXPECT_DOUBLE_EQ(s.target_vx_mps, 3.8);  // unchanged
}

TEST(SimSport, VelocityRisesAsAFirstOrderResponseWithLimitedAcceleration) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 5);
  double prev = 0.0, max_acc = 0.0;
  test::run_for(m, s, 1.5, move(1.0), [&](const sim::SimState& x) {
    max_acc = std::max(max_acc, (x.vx_mps - prev) / sim::kStep_s);
    prev = x.vx_mps;
  });
  EXPECT_LE(max_acc, m.robot.sport.max_accel_mps2 + 1e-6);
  EXPECT_NEAR(s.vx_mps, 1.0, 0.02);
}

TEST(SimSport, YawWithoutForwardSpeedSwitchesGaitAndTwoCentimetresPerSecondDoesNot) {
  const auto m = open_floor();
  sim::SimState a = sim::init_state(m, 6);
  test::run_for(m, a, 2.0, move(0.0, 0.8));
  sim::SimState b = sim::init_state(m, 6);
  test::run_for(m, b, 2.0, move(0.02, 0.8));
  EXPECT_TRUE(a.inplace_gait);
  EXPECT_FALSE(b.inplace_gait);
  // The switch pauses the robot and its in-place gait turns slower: less yaw in the same time.
  EXPECT_LT(a.pose.yaw_rad, b.pose.yaw_rad - 0.3);
}

TEST(SimSport, StandUpLocksAndDampLiesDown) {
  const auto m = open_floor();
  sim::SimState s = sim::init_state(m, 7);
  sim::send_command(m, s, {SportCommandKind::stand_up, 0, 0, 0});
  step_for(m, s, 0.1);
  sim::send_command(m, s, move(0.5));
  step_for(m, s, 0.5);
  EXPECT_EQ(s.mode, sim::SportMode::locked_stand);
  EXPECT_LT(std::abs(s.ground_speed_mps), 1e-9);
  sim::send_command(m, s, {SportCommandKind::balance_stand, 0, 0, 0});
  sim::send_command(m, s, move(0.5));
  step_for(m, s, 0.5);
  EXPECT_EQ(s.mode, sim::SportMode::locomotion);
  sim::send_command(m, s, {SportCommandKind::damp, 0, 0, 0});
  step_for(m, s, 1.5);
  EXPECT_EQ(s.mode, sim::SportMode::damping);
  EXPECT_LT(s.z_m, 0.2);
}

}  // namespace
}  // namespace s2d
