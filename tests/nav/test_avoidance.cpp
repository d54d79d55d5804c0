// Open-space avoidance (Section 4.2) on hand-made inputs: the planned detour's geometry checked by
// sampling the footprint along it, and the avoidance + re-acquisition steps driven on an ideal
// unicycle (commands followed exactly) around a box: the footprint never enters it and the robot
// comes back onto the line beyond it, heading along it.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/nav/avoidance.hpp"
#include "agent/nav/nav_params.hpp"
#include "shared/math/vec2.hpp"

namespace s2d::nav {
namespace {

struct Box {
  double x0, x1, y0, y1;  // axis-aligned, robot stop frame (x along the line, y left)
  bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
};

// Does the footprint rectangle (half-length hl, half-width hw) at pose (x, y, yaw) overlap the box?
// Sampled on its outline and interior grid (fine enough for centimetre clearances).
bool overlaps(const Box& b, double x, double y, double yaw, double hl, double hw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int i = 0; i <= 30; ++i)
    for (int j = 0; j <= 14; ++j) {
      const double u = -hl + 2 * hl * i / 30.0, v = -hw + 2 * hw * j / 14.0;
      if (b.contains(x + c * u - s * v, y + s * u + c * v)) return true;
    }
  return false;
}

TEST(Avoidance, TheArcAwayCircleClearsTheDesignObstacleFromTheStopRange) {
  const NavParams p = load_nav_params(default_params_file());
  const AvoidanceParams& a = p.avoidance;
  for (const double front : {0.62, 0.75, 0.9}) {
    for (const int side : {1, -1}) {
      SCOPED_TRACE(front);
      const AvoidancePlan plan = plan_avoidance(a, p.reacquire, front, side, 0.0, 0.0);
      EXPECT_TRUE(plan.clearance_guaranteed);
      EXPECT_GT(plan.tangent_deg, 0.0);
      // The design obstacle: face at `front`, half-width b, depth D, centred on the line.
      const Box design{front, front + a.obstacle_depth_m, -a.obstacle_half_width_m, a.obstacle_half_width_m};
      // A whole turn on circle A (centre (0, side R)), the footprint grown by the clearance.
      const double hl = a.footprint_length_m / 2 + a.clearance_m - 1e-3,
                   hw = a.footprint_width_m / 2 + a.clearance_m - 1e-3;
      for (int k = 0; k < 360; ++k) {
        const double turned = deg_to_rad(k), r = plan.away_radius_m;
        const double x = r * std::sin(turned), y = side * r * (1 - std::cos(turned));
        ASSERT_FALSE(overlaps(design, x, y, side * turned, hl, hw)) << "at " << k << " deg";
      }
      // The straight is tangent to circle A at heading phi and to circle B (around the centre).
      const double phi = deg_to_rad(side * plan.tangent_deg), ra = plan.away_radius_m;
      const double p1x = ra * std::sin(std::abs(phi)), p1y = side * ra * (1 - std::cos(phi));
      const double p2x = p1x + plan.straight_m * std::cos(phi), p2y = p1y + plan.straight_m * std::sin(phi);
      const double cx = front + a.obstacle_depth_m / 2;
      EXPECT_NEAR(std::hypot(p2x - cx, p2y), plan.around_radius_m, 1e-6);
      EXPECT_NEAR((p2x - cx) * std::cos(phi) + p2y * std::sin(phi), 0.0, 1e-6);  // radius ⟂ heading
    }
  }
}

TEST(Avoidance, TooCloseAStopIsFlaggedAsNotGuaranteed) {
  const NavParams p = load_nav_params(default_params_file());
  const AvoidancePlan plan = plan_avoidance(p.avoidance, p.reacquire, 0.30, -1, 0.0, 0.0);
  EXPECT_FALSE(plan.clearance_guaranteed);
  EXPECT_GE(plan.away_radius_m, p.avoidance.min_arc_radius_m);
}

// The two step functions on an ideal unicycle (no lag): the whole detour around a box.
struct Detour {
  bool found = false, hit = false;
  double x = 0, y = 0, yaw = 0, max_lateral = 0;
};

Detour drive_detour(NavParams p, double front, int side, double box_half, double box_depth) {
  p.avoidance.yaw_lead_s = 0.0;  // the unicycle follows every command at once
  const Box box{front, front + box_depth, -box_half, box_half};
  RobotSensors r;
  r.lowstate_stamp_s = r.sport_stamp_s = r.range_stamp_s = 0.0;
  Detour run;
  AvoidanceState av;
  av.side = side;
  av.front_m = front;
  ReacquireState rq;
  bool avoiding = true;
  bool av_entered = false, rq_entered = false;
  const double dt = 1.0 / 15.0;
  double speed = 0.0;  // the last command's forward speed, as odometry reports it
  for (int i = 0; i < 15 * 40 && !run.found; ++i) {
    // The front beam: distance along the heading to the box (2 m if it misses).
    double hit = 2.0;
    for (double d = 0; d < 2.0; d += 0.005)
      if (box.contains(run.x + d * std::cos(run.yaw), run.y + d * std::sin(run.yaw))) {
        hit = d;
        break;
      }
    r.range_front_m = static_cast<float>(hit);
    r.range_left_m = r.range_right_m = 2.0f;
    r.imu_rpy_rad[2] = static_cast<float>(run.yaw);
    r.odom_position_m[0] = static_cast<float>(run.x);
    r.odom_position_m[1] = static_cast<float>(run.y);
    r.odom_velocity_mps[0] = static_cast<float>(speed * std::cos(run.yaw));
    r.odom_velocity_mps[1] = static_cast<float>(speed * std::sin(run.yaw));
    // A camera that sees the line (y = 0) when it lies 0.48-0.80 m ahead within the view.
    LineMeasurement m;
    const double ly = run.y + 0.64 * std::sin(run.yaw);
    m.valid = std::abs(ly) < 0.1 && std::abs(run.yaw) < 0.5;
    m.confidence = m.valid ? 0.9 : 0.0;
    NavInputs in{i * dt, &r, &m, true, dt};
    SportCommand c;
    if (avoiding) {
      const BehaviorOutput o = tick_behavior(p, av, in, av_entered);
      c = o.command;
      if (o.status == Status::succeeded) {
        avoiding = false;
        rq.planned = true;
        rq.plan = av.plan;
        rq.away_turned_deg = std::max(av.turned_deg, av.plan.tangent_deg);
      }
    } else {
      const BehaviorOutput o = tick_behavior(p, rq, in, rq_entered);
      c = o.command;
      run.found = o.status == Status::succeeded;
      if (o.status == Status::failed) break;
    }
    speed = c.vx_mps;
    run.yaw += c.vyaw_rps * dt;
    run.x += c.vx_mps * std::cos(run.yaw) * dt;
    run.y += c.vx_mps * std::sin(run.yaw) * dt;
    run.max_lateral = std::max(run.max_lateral, std::abs(run.y));
    run.hit = run.hit || overlaps(box, run.x, run.y, run.yaw, p.avoidance.footprint_length_m / 2,
                                  p.avoidance.footprint_width_m / 2);
  }
  return run;
}

TEST(Avoidance, TheDetourClearsTheBoxAndReturnsOntoTheLineBeyondIt) {
  const NavParams p = load_nav_params(default_params_file());
  for (const int side : {1, -1}) {
    SCOPED_TRACE(side);
    const Detour run = drive_detour(p, 0.62, side, 0.125, 0.25);  // the course's 0.25 m box
    EXPECT_TRUE(run.found);
    EXPECT_FALSE(run.hit);
    EXPECT_GT(run.x, 0.62 + 0.25 + p.avoidance.footprint_length_m / 2);     // beyond the box
    EXPECT_LT(std::abs(run.y), 0.08);                                       // back on the line
    EXPECT_LT(std::abs(run.yaw), 0.2);                                      // heading along it
    EXPECT_GT(run.max_lateral, 0.125 + p.avoidance.footprint_width_m / 2);  // it went round, not through
  }
}

TEST(Avoidance, TheArcAwayWaitsForTheFrontToClear) {
  const NavParams p = load_nav_params(default_params_file());
  RobotSensors r;
  r.range_front_m = 0.6f;  // still blocked
  r.odom_velocity_mps[0] = 0.3f;
  AvoidanceState s;
  s.side = -1;
  s.front_m = 0.6;
  bool entered = false;
  for (int i = 0; i < 10; ++i) {
    r.imu_rpy_rad[2] = static_cast<float>(-0.1 * i);  // turning right, well past the tangent
    NavInputs in{i / 15.0, &r, nullptr, true};
    const BehaviorOutput o = tick_behavior(p, s, in, entered);
    if (s.turned_deg < p.avoidance.max_turn_deg - 15.0) {
      EXPECT_EQ(o.status, Status::running) << i;
      EXPECT_LT(o.command.vyaw_rps, 0.0);  // arcing right
    }
  }
  r.range_front_m = 2.0f;
  r.imu_rpy_rad[2] = -0.8f;
  s = AvoidanceState{};
  s.side = -1;
  s.front_m = 0.6;
  NavInputs first{0.0, &r, nullptr, true};
  r.imu_rpy_rad[2] = 0.0f;
  entered = false;
  tick_behavior(p, s, first, entered);
  r.imu_rpy_rad[2] = -0.8f;  // 46 deg: past the ~40 deg tangent, front clear
  NavInputs in{0.1, &r, nullptr, true, 0.1};
  const BehaviorOutput done = tick_behavior(p, s, in, entered);
  EXPECT_EQ(done.status, Status::succeeded);
  EXPECT_EQ(done.reason, EventReason::front_recovered);
}

}  // namespace
}  // namespace s2d::nav
