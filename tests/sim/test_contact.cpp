// The rigid-wall contact model (agent/sim/contact.cpp) on the corridor's walls: a wall stops the
// body, one wall deflects a yaw, walls on both sides wedge it, and a sustained wedge is a fall;
// stance legs and the shell grip a wall, swinging legs slide along it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tests/sim/sim_fixtures.hpp"

namespace s2d {
namespace {

using test::model_at;
using test::run_for;

SportCommand move3(double vx, double vy, double vyaw) {
  return {SportCommandKind::move, vx, vy, vyaw};
}

bool has_event(const sim::SimState& s, const std::string& kind, const std::string& text = "") {
  return std::any_of(s.events.begin(), s.events.end(), [&](const TrialEvent& e) {
    return to_string(e.kind) == std::string(kind) && e.detail.find(text) != std::string::npos;
  });
}

// Leg 1 of the corridor: axis y = 3.5, free width 0.55 m (faces at y = 3.225 and 3.775).
TEST(SimContact, RigidWallStopsAStrafingBody) {
  const auto m = model_at("corridor", {3.6, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 3);
  double deepest = 0.0;
  run_for(m, s, 2.5, move3(0.0, 0.2, 0.0),
          [&](const sim::SimState& x) { deepest = std::max(deepest, x.penetration_m); });
  const double half_width = m.robot.body.footprint_width_m / 2;
  EXPECT_NEAR(s.pose.position_m.y, 3.775 - half_width, 1e-3);  // at the wall, not through it
  EXPECT_TRUE(s.in_contact);
  EXPECT_LT(deepest, 1e-3);             // one step's motion at most
  EXPECT_LT(std::abs(s.vy_mps), 0.01);  // the wall took the body's lateral speed
  EXPECT_LT(std::abs(s.sensors.odom_velocity_mps[1]), 0.02);
  EXPECT_FALSE(s.fallen);
  EXPECT_TRUE(has_event(s, "contact_begin", "corridor_outer_north"));
}

TEST(SimContact, WalkingAwayFromAWallEndsTheContact) {
  const auto m = model_at("corridor", {3.6, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 3);
  run_for(m, s, 2.0, move3(0.0, 0.2, 0.0));
  ASSERT_TRUE(s.in_contact);
  run_for(m, s, 1.0, move3(0.0, -0.1, 0.0));
  EXPECT_FALSE(s.in_contact);
  EXPECT_TRUE(has_event(s, "contact_end"));
}

TEST(SimContact, YawWedgedBetweenTheWallsOfAStraightLegStallsAndFalls) {
  // The 0.75 m body cannot turn across a 0.55 m leg: its ends meet both walls at once.
  const auto m = model_at("corridor", {3.6, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 4);
  double stalled_yaw_deg = 0.0;
  double fall_t = -1.0;
  run_for(m, s, 6.0, move3(0.02, 0.0, -0.5), [&](const sim::SimState& x) {
    if (!x.fallen) stalled_yaw_deg = rad_to_deg(x.pose.yaw_rad);
    if (x.fallen && fall_t < 0) fall_t = x.t_s;
  });
  EXPECT_TRUE(s.fallen);
  EXPECT_TRUE(has_event(s, "fall", "wedged"));
  // Stopped well short of the turn, where the diagonal spans the leg.
  EXPECT_LT(std::abs(stalled_yaw_deg), 45.0);
  EXPECT_GT(std::abs(stalled_yaw_deg), 5.0);
  // The fall comes after the stall has lasted jam_time_s, not at the first touch.
  const auto first_touch = std::find_if(s.events.begin(), s.events.end(),
                                        [](const TrialEvent& e) { return e.kind == EventKind::contact_begin; });
  ASSERT_NE(first_touch, s.events.end());
  EXPECT_GE(fall_t - first_touch->t_s, m.robot.contact.jam_time_s);
}

TEST(SimContact, OneWallDeflectsAnInPlaceYawThatThenCompletes) {
  // At the corner, frictionless walls: the rear swings into the outer wall, which shoves the body
  // off it; the turn goes on (slower) and completes.
  auto m = model_at("corridor", {4.114, 3.5}, 0);
  m.robot.contact.wall_friction = 0.0;
  sim::SimState s = sim::init_state(m, 5);
  bool touched = false;
  double deepest = 0.0;
  run_for(m, s, 7.0, move3(0.0, 0.0, -0.5), [&](const sim::SimState& x) {
    touched = touched || x.in_contact;
    deepest = std::max(deepest, x.penetration_m);
  });
  EXPECT_TRUE(touched);
  EXPECT_FALSE(s.fallen);
  EXPECT_LT(rad_to_deg(s.pose.yaw_rad), -85.0);
  EXPECT_GT(std::hypot(s.pose.position_m.x - 4.114, s.pose.position_m.y - 3.5), 0.03);  // shoved
  EXPECT_LT(deepest, 2e-3);
}

TEST(SimContact, LegsThatAllGripTheWallLockTheSameTurnAtTheInnerCorner) {
  // The same turn with every touching part gripping the wall (swinging legs as well): the rear
  // sticks to the outer wall, the body pivots about it into the inner wall's end and jams there, as
  // a drawer pushed off its axis does.
  auto m = model_at("corridor", {4.114, 3.5}, 0);
  ASSERT_GT(m.robot.contact.wall_friction, 0.0);
  m.robot.contact.swing_leg_friction = m.robot.contact.wall_friction;
  sim::SimState s = sim::init_state(m, 5);
  run_for(m, s, 7.0, move3(0.0, 0.0, -0.5));
  EXPECT_TRUE(s.fallen);
  EXPECT_TRUE(has_event(s, "fall", "wedged"));
  EXPECT_GT(rad_to_deg(s.pose.yaw_rad), -80.0);  // the turn did not get round
}

// A body in leg 1 with its rear-left corner (the rear-left leg, robot.json contact.shell_half_width_m)
// at the outer wall, walking east along it at 0.2 m/s while pressing into it at 0.1 m/s, for 0.5 s
// with the feet held in one gait phase (base motion and contact only). Returns the distance walked, m.
double walk_along_the_wall_m(const sim::SimModel& m, bool rear_left_in_stance) {
  sim::SimState s = sim::init_state(m, 9);
  const sim::BodyModel& b = m.robot.body;
  const double yaw = deg_to_rad(-5.0);  // the rear-left corner is the highest point of the footprint
  const double r = b.footprint_corner_radius_m;
  const Vec2 corner = rotate({-(b.footprint_length_m / 2 - r), b.footprint_width_m / 2 - r}, yaw);
  s.pose.yaw_rad = yaw;
  s.pose.position_m = {3.6, 3.775 - corner.y - r};
  s.mode = sim::SportMode::locomotion;
  s.gait_pause_until_s = 0.0;
  s.target_vx_mps = s.vx_mps = 0.2;
  s.target_vy_mps = s.vy_mps = 0.1;  // into the wall (body left)
  s.target_vyaw_rps = s.vyaw_rps = 0.0;
  s.stepping = true;
  for (auto& f : s.feet) f.in_stance = true;
  s.feet[3].in_stance = rear_left_in_stance;  // RL
  const double x0 = s.pose.position_m.x;
  bool touched = false;
  for (int k = 0; k < 250; ++k) {
    sim::base_update(m, s, sim::kStep_s);
    sim::contact_update(m, s, sim::kStep_s);
    s.t_s += sim::kStep_s;
    touched = touched || s.in_contact;
  }
  EXPECT_TRUE(touched);
  EXPECT_LT(s.max_penetration_m, 2e-3);
  return s.pose.position_m.x - x0;
}

TEST(SimContact, AStanceLegHoldsAgainstTheWallAndASwingingLegSlidesAlongIt) {
  const auto m = model_at("corridor", {3.6, 3.5}, 0);
  ASSERT_GT(m.robot.contact.wall_friction, 0.0);
  ASSERT_LT(m.robot.contact.swing_leg_friction, m.robot.contact.wall_friction);
  const double stance = walk_along_the_wall_m(m, true);
  const double swing = walk_along_the_wall_m(m, false);
  // The leg in the air is carried along the wall with the body: the walk goes on at its speed.
  EXPECT_GT(swing, 0.8 * 0.2 * 0.5);
  // The planted leg grips the wall: friction holds the body back.
  EXPECT_LT(stance, 0.8 * swing);
}

TEST(SimContact, TheShellGripsTheWallWhateverTheGaitPhase) {
  // With the shell as wide as the footprint every touching point is the shell: the swinging
  // rear-left leg is held back as a stance leg is.
  auto m = model_at("corridor", {3.6, 3.5}, 0);
  m.robot.contact.shell_half_width_m = m.robot.body.footprint_width_m / 2;
  const double swing = walk_along_the_wall_m(m, false);
  EXPECT_NEAR(swing, walk_along_the_wall_m(m, true), 1e-12);
  EXPECT_LT(swing, 0.8 * 0.2 * 0.5);
}

// The in-place baseline's turn from its stop position on the leg's axis (front range 0.5 m plus
// ~1 cm of stopping travel), from a given gait phase: whether the wedge between the outer wall and
// the inner wall's end releases depends on which legs are planted when the body is pressed.
bool inplace_turn_gets_round(double gait_phase, bool* touched) {
  const auto m = model_at("corridor", {4.086, 3.5}, 0);
  sim::SimState s = sim::init_state(m, 11);
  s.gait_phase = gait_phase;
  *touched = false;
  for (int i = 0; i < 300 && !s.fallen && rad_to_deg(s.pose.yaw_rad) > -85.0; ++i)
    run_for(m, s, 0.05, move3(0.0, 0.0, -0.5),
            [&](const sim::SimState& x) { *touched = *touched || x.in_contact; });
  return !s.fallen && rad_to_deg(s.pose.yaw_rad) <= -85.0;
}

TEST(SimContact, InPlaceTurnAtTheCornerSometimesWorksThroughTheWedgeAndSometimesFalls) {
  int round = 0, fell = 0;
  for (int k = 0; k < 10; ++k) {
    bool touched = false;
    const bool ok = inplace_turn_gets_round(0.1 * k, &touched);
    EXPECT_TRUE(touched) << "gait phase " << 0.1 * k;  // the footprint cannot turn in 0.55 m untouched
    ok ? ++round : ++fell;
  }
  // Geometry and gait decide, not a draw: both outcomes occur across the gait phases.
  EXPECT_GE(round, 1);
  EXPECT_GE(fell, 1);
}

TEST(SimContact, SplitTurnPosesAtTheStopPositionClearTheWalls) {
  // The 45 deg pose at the stop position the split maneuver stands at (params.json: front trigger
  // 0.50 m plus ~1.5 cm of stopping travel, outer range 0.357 m): yawing there, about the trot's
  // forward pivot (robot.json sport.yaw_pivot_ahead_m), touches nothing.
  const auto m = model_at("corridor", {4.575 - 0.485, 3.775 - 0.357}, 0);
  sim::SimState s = sim::init_state(m, 6);
  bool touched = false;
  run_for(m, s, 2.4, move3(0.02, 0.0, -0.5), [&](const sim::SimState& x) {
    if (rad_to_deg(x.pose.yaw_rad) > -45.0) touched = touched || x.in_contact;
  });
  EXPECT_LT(rad_to_deg(s.pose.yaw_rad), -45.0);
  EXPECT_FALSE(touched);
  EXPECT_FALSE(s.fallen);
}

}  // namespace
}  // namespace s2d
