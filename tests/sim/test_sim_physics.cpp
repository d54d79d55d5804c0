// Static and scripted checks of the simulated Go2's physics on the paper's course.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/sim/sim_fixtures.hpp"

namespace s2d {
namespace {

using test::model;
using test::model_at;
using test::move;
using test::run_for;
using test::stop;

// The stair course's platform: centre (4.3, 0.9), climbed from the north heading south (yaw -90).
// Along the climb axis u = 0 at the L1 riser: y = 1.35 - u; the foot-row midpoint sits at the body origin.
Vec2 on_climb_axis(double u_m) { return {4.3, 1.35 - u_m}; }
double deg(double rad) { return rad_to_deg(rad); }

TEST(SimPhysics, FrontFeetOnL2RearOnFloorPitchesNoseUp) {
  // Foot rows at u = -0.08 +- 0.18: front feet at u = 0.10..0.20 (L2), rear at u = -0.26 (floor).
  const auto m = model_at("stair", on_climb_axis(-0.03), -90);
  sim::SimState s = sim::init_state(m, 1);
  ASSERT_EQ(s.feet[kFR].level, 1);
  ASSERT_EQ(s.feet[kFL].level, 1);
  ASSERT_EQ(s.feet[kRR].level, -1);
  run_for(m, s, 2.0, stop());
  EXPECT_LT(deg(s.pitch_rad), -15.0);                   // nose up = negative (Unitree)
  EXPECT_LT(deg(s.sensors.imu_rpy_rad[1]), -15.0);      // the IMU reports it once settled
  EXPECT_NEAR(deg(s.sensors.imu_rpy_rad[1]), deg(s.pitch_rad), 1.0);
}

TEST(SimPhysics, CentredOnL3IsLevel) {
  const auto m = model_at("stair", {4.3, 0.9}, -90);
  sim::SimState s = sim::init_state(m, 2);
  run_for(m, s, 2.0, stop());
  for (const auto& f : s.feet) EXPECT_EQ(f.level, 2);
  EXPECT_TRUE(sim::truth(m, s).on_top);
  EXPECT_NEAR(deg(s.sensors.imu_rpy_rad[1]), 0.0, 1.0);
  EXPECT_NEAR(deg(s.sensors.imu_rpy_rad[0]), 0.0, 1.0);
}

TEST(SimPhysics, WalkingOffTheFarEdgeOfL3PitchesNoseDownPastTwelve) {
  const auto m = model_at("stair", {4.3, 0.9}, -90);
  sim::SimState s = sim::init_state(m, 3);
  double max_imu = -90.0;
  run_for(m, s, 2.5, move(0.3), [&](const sim::SimState& x) { max_imu = std::max(max_imu, deg(x.sensors.imu_rpy_rad[1])); });
  EXPECT_GT(max_imu, 12.0);
  // A front foot stepped off the top onto a lower level; at 0.3 m/s the trot trips there and falls.
  const auto t = sim::truth(m, s);
  const int top = static_cast<int>(m.course.platform->levels.size()) - 1;
  EXPECT_TRUE(t.foot_level[kFR] < top || t.foot_level[kFL] < top);
  EXPECT_TRUE(s.fallen);
}

bool stumbled(const sim::SimState& s) {
  return std::any_of(s.events.begin(), s.events.end(), [](const auto& e) { return e.kind == EventKind::stumble; });
}

// Below the stumble speed a blind step down off the top trips the trot only while it brakes (robot.json
// attitude.stumble_braking_mps2): a late arrival's stop carries the front feet over the far edge as it
// brakes and falls; walking off at a slow constant speed (the descent's speed) does not trip.
TEST(SimPhysics, SteppingOffTheTopWhileBrakingTripsButASlowConstantWalkDoesNot) {
  const auto m = model_at("stair", {4.3, 0.9}, -90);
  const auto& pf = *m.course.platform;
  const int top = static_cast<int>(pf.levels.size()) - 1;
  const double walk_mps = 0.15;
  ASSERT_LT(walk_mps, m.robot.attitude.stumble_speed_mps);
  // Climbing south from the north side: the far edge of the top is at y = centre - half size. The body
  // origin is the foot rows' midpoint, so the front feet reach the edge at half the foot span before it.
  const double far_edge_y = pf.center_m.y - pf.top_half_size_m();
  const double feet_at_edge_y = far_edge_y + m.robot.body.foot_span_x_m / 2;
  auto front_off = [&](const sim::SimState& s) {
    const auto t = sim::truth(m, s);
    return t.foot_level[kFR] < top || t.foot_level[kFL] < top;
  };
  // Walk towards the far edge and stop with the body 0-6 cm short of where the front feet reach it, in
  // 2.5 mm steps (every phase of the trot): where the stop carries a front foot over the edge early
  // enough, it steps down while still braking.
  const auto behind_centre = model_at("stair", {pf.center_m.x, pf.center_m.y + 0.03}, -90);
  int stepped_off = 0, tripped_and_fell = 0;
  for (int k = 0; k <= 24; ++k) {
    const double stop_y = feet_at_edge_y + 0.06 - 0.0025 * k;
    sim::SimState s = sim::init_state(behind_centre, 5);
    bool tripped = false;
    for (int i = 0; i < 5000 && s.pose.position_m.y > stop_y; ++i) {
      if (i % 50 == 0) sim::send_command(m, s, move(walk_mps));
      sim::step(m, s, sim::kStep_s);
      tripped = tripped || stumbled(s);
    }
    ASSERT_FALSE(tripped) << "a walk below the stumble speed tripped (stop " << k << ")";
    run_for(m, s, 2.0, stop(), [&](const sim::SimState& x) { tripped = tripped || stumbled(x); });
    if (front_off(s)) ++stepped_off;
    if (tripped && s.fallen) ++tripped_and_fell;
  }
  EXPECT_GT(stepped_off, 0);
  EXPECT_GT(tripped_and_fell, 0);
  EXPECT_LT(tripped_and_fell, 25);  // not every stop: the late ones have finished braking
  {
    sim::SimState s = sim::init_state(m, 5);
    bool tripped = false;
    run_for(m, s, 3.0, move(m.robot.attitude.stumble_speed_mps * 0.6),
            [&](const sim::SimState& x) { tripped = tripped || stumbled(x); });
    ASSERT_TRUE(front_off(s)) << "never reached the far edge";
    EXPECT_FALSE(tripped);
    EXPECT_FALSE(s.fallen);
  }
}

// The lift's build-up needs walking without a stop: a stop resets it (each cadence burst starts from
// rest), a longer walk reaches the full build time.
TEST(SimPhysics, ClimbMomentumBuildsOnlyWhileWalkingAndAStopResetsIt) {
  const auto m = model("stair");
  sim::SimState s = sim::init_state(m, 8);
  run_for(m, s, 1.0, move(0.3));
  EXPECT_GT(s.walking_for_s, 0.5);
  run_for(m, s, 2.0, stop());
  EXPECT_EQ(s.walking_for_s, 0.0);
  run_for(m, s, 4.5, move(0.3));
  EXPECT_GE(s.walking_for_s, m.robot.gait.climb_momentum_build_s);
}

// The climb's lift builds with walking time (robot.json gait.climb_momentum_build_s): at the same
// speed and the same height deficit, a trot that has been walking for seconds raises the body faster
// than one that has just started (a climb-settle burst), and the gap closes once the build time passed.
TEST(SimPhysics, ClimbLiftBuildsUpWithWalkingTimeWithoutAStop) {
  const auto m = model_at("stair", {4.3, 0.9}, -90);
  auto lift_after = [&](double walking_for_s) {
    sim::SimState s = sim::init_state(m, 7);
    s.mode = sim::SportMode::locomotion;
    s.target_vx_mps = s.vx_mps = 0.3;
    s.walking_for_s = walking_for_s;
    const double z0 = s.z_m - 0.10;  // the body lags its feet by 10 cm: legs lifting onto a riser
    s.z_m = z0;
    sim::base_update(m, s, 0.01);
    return s.z_m - z0;
  };
  const double build_s = m.robot.gait.climb_momentum_build_s;
  EXPECT_GT(lift_after(2.0 * build_s), 1.5 * lift_after(0.0));
  EXPECT_GT(lift_after(2.0 * build_s), lift_after(0.5 * build_s));
  EXPECT_DOUBLE_EQ(lift_after(2.0 * build_s), lift_after(3.0 * build_s));
}

TEST(SimPhysics, RealClimbGivesOneDeepNoseUpExcursionThenLevelOnL3) {
  auto m = model_at("stair", {4.3, 1.83}, -90);  // the stair course's start, ~0.3 m from the riser
  sim::SimState s = sim::init_state(m, 4);
  double min_imu = 0.0;
  int excursions = 0;
  bool below = false;
  // Climb (at a speed whose trot stride fits the 14 cm four-feet-on-L3 window) until all four feet
  // are on L3, then stop and let it settle.
  for (int k = 0; k < 15000 && !sim::truth(m, s).on_top; ++k) {
    if (k % 50 == 0) sim::send_command(m, s, move(0.2));
    sim::step(m, s, sim::kStep_s);
    const double p = deg(s.sensors.imu_rpy_rad[1]);
    min_imu = std::min(min_imu, p);
    if (!below && p < -24.5) {
      below = true;
      ++excursions;
    } else if (below && p > -20.0) {
      below = false;
    }
  }
  ASSERT_TRUE(sim::truth(m, s).on_top) << "never got all four feet on L3";
  run_for(m, s, 2.5, stop());
  EXPECT_LT(min_imu, -24.5);
  EXPECT_EQ(excursions, 1);  // a single continuous excursion, not one per level (Section 4.4)
  EXPECT_GT(deg(s.sensors.imu_rpy_rad[1]), min_imu + 16.0);  // a definite return toward level
  EXPECT_FALSE(s.fallen);
}

TEST(SimPhysics, StandingFootForcesAboveThresholdAndTrotAlternatesPairs) {
  const auto m = model_at("line", {2.6, 0.47}, 90);
  sim::SimState s = sim::init_state(m, 5);
  run_for(m, s, 1.0, stop());
  for (float f : s.sensors.foot_force) {
    EXPECT_GT(f, 24.0f);  // paper: above ~28 standing, threshold 24
    EXPECT_LT(f, 50.0f);
  }
  // In the trot one diagonal pair carries the load while the other swings (~0 in the air).
  int pair_a = 0, pair_b = 0, samples = 0;
  run_for(m, s, 0.5, move(0.3));
  run_for(m, s, 1.0, move(0.3), [&](const sim::SimState& x) {
    const auto& f = x.sensors.foot_force;
    ++samples;
    if (f[kFR] > 24 && f[kRL] > 24 && f[kFL] < 10 && f[kRR] < 10) ++pair_a;
    if (f[kFL] > 24 && f[kRR] > 24 && f[kFR] < 10 && f[kRL] < 10) ++pair_b;
  });
  EXPECT_GT(pair_a, samples / 4);
  EXPECT_GT(pair_b, samples / 4);
}

TEST(SimPhysics, CorridorRangesMatchTheGeometry) {
  // Leg 1 of the corridor: axis y = 3.5, free width 0.55 m, outer east wall face at x = 4.575.
  const auto m = model_at("corridor", {3.6, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 6);
  run_for(m, s, 0.5, stop());
  EXPECT_NEAR(s.sensors.range_left_m, 0.275, 0.015);
  EXPECT_NEAR(s.sensors.range_right_m, 0.275, 0.015);
  EXPECT_NEAR(s.sensors.range_front_m, 4.575 - 3.6, 0.015);
  // Half a metre before the corridor nothing is beside the robot: the beams read their maximum.
  const auto open = model_at("corridor", {2.6, 3.5}, 0);
  sim::SimState o = sim::init_state(open, 6);
  run_for(open, o, 0.5, stop());
  EXPECT_NEAR(o.sensors.range_left_m, 2.0, 0.015);
}

TEST(SimPhysics, InPlaceYawInTheCorridorTouchesTheWalls) {
  const auto m = model_at("corridor", {4.0, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 7);
  bool contact = false;
  run_for(m, s, 4.0, move(0.0, -0.5), [&](const sim::SimState& x) { contact = contact || x.in_contact; });
  EXPECT_TRUE(contact);  // the 0.83 m swept disc cannot fit a 0.55 m corridor (Section 4.3)
  EXPECT_GT(s.max_penetration_m, 0.0);
}

TEST(SimPhysics, SameSeedIsBitIdenticalAndAnotherSeedDiffers) {
  auto trace = [](std::uint64_t seed) {
    const auto m = test::model("stair");
    sim::SimState s = sim::init_state(m, seed);
    std::vector<float> out;
    run_for(m, s, 6.0, move(0.3), [&](const sim::SimState& x) {
      out.push_back(x.sensors.imu_rpy_rad[1]);
      out.push_back(x.sensors.foot_force[0]);
      out.push_back(x.sensors.range_front_m);
      out.push_back(x.sensors.odom_position_m[0]);
    });
    return out;
  };
  const auto a = trace(11), b = trace(11), c = trace(12);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_FALSE(std::equal(a.begin(), a.end(), c.begin()));
}

TEST(SimPhysics, OdometryDriftsOnTheStairs) {
  // Leg odometry keeps the step-up slips: after the climb its error is centimetres, not zero.
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto m = model_at("stair", {4.3, 1.83}, -90);
    sim::SimState s = sim::init_state(m, seed);
    run_for(m, s, 7.0, move(0.25));
    const double truth_travel = 1.83 - s.pose.position_m.y;
    worst = std::max(worst, std::abs(s.odom_m.x - truth_travel));
  }
  EXPECT_GT(worst, 0.02);
  EXPECT_LT(worst, 0.25);
}

}  // namespace
}  // namespace s2d
