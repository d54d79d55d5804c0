// Base motion: the locomotion controller's velocity response (first order with acceleration
// limits), the body height following the feet with a limited climb rate, and the forward stall
// that makes stepping up 15 cm risers slow (Section 4.4: arrivals took up to 17 s).
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {
namespace {

double approach(double v, double target, double tau_s, double max_rate, double dt) {
  double dv = (target - v) * std::min(1.0, dt / tau_s);
  dv = std::clamp(dv, -max_rate * dt, max_rate * dt);
  return v + dv;
}

}  // namespace

void base_update(const SimModel& m, SimState& s, double dt) {
  const SportModel& sp = m.robot.sport;
  const GaitModel& g = m.robot.gait;
  if (s.mode == SportMode::fallen) {
    s.vx_mps = s.vy_mps = s.vyaw_rps = s.ax_mps2 = s.ground_speed_mps = 0.0;
    s.z_m = std::max(s.z_m - m.robot.body.fall_collapse_speed_mps * dt, m.robot.body.fallen_height_m);
    return;
  }
  const bool walking = s.mode == SportMode::locomotion && s.t_s >= s.gait_pause_until_s;
  const double tvx = walking ? s.target_vx_mps : 0.0;
  const double tvy = walking ? s.target_vy_mps : 0.0;
  const double tvyaw = walking ? s.target_vyaw_rps * (s.inplace_gait ? sp.inplace_yaw_efficiency : 1.0) : 0.0;
  const double vx_before = s.vx_mps;
  s.vx_mps = approach(s.vx_mps, tvx, sp.velocity_time_constant_s, sp.max_accel_mps2, dt);
  s.vy_mps = approach(s.vy_mps, tvy, sp.velocity_time_constant_s, sp.max_accel_mps2, dt);
  s.vyaw_rps = approach(s.vyaw_rps, tvyaw, sp.yaw_time_constant_s, sp.max_yaw_accel_rps2, dt);
  s.ax_mps2 = dt > 0 ? (s.vx_mps - vx_before) / dt : 0.0;

  // Body height follows the mean foot height; the legs raise it at most climb_rate.
  double mean_h = 0.0;
  for (const auto& f : s.feet) mean_h += f.height_m;
  mean_h /= 4.0;
  const double stand = s.mode == SportMode::damping ? m.robot.body.damping_height_m : m.robot.body.standing_height_m;
  const double z_target = stand + mean_h;
  // Walking momentum carries the body up a riser; from a standstill the legs lift it slowly. The
  // lift grows with the walk's kinetic energy (the trot's forward speed before stalls, squared) and
  // builds up over the first climb_momentum_build_s of walking forward without a stop (the stance's
  // rhythm and push-off; below climb_momentum_min_speed_mps the trot is creeping or stopping). A
  // climb that restarts on the risers (each 1 s climb-settle burst) stays slow, so it is still lifting
  // the body when its rear feet reach the top and stops there; a climb that keeps walking lifts the
  // body as its feet rise and crosses the top near the commanded speed (Section 6.4: it walks off).
  s.walking_for_s = s.vx_mps > g.climb_momentum_min_speed_mps ? s.walking_for_s + dt : 0.0;
  const double speed_ratio = std::clamp(s.vx_mps / g.climb_reference_speed_mps, 0.0, 1.0);  // backward: no lift
  const double momentum = speed_ratio * speed_ratio * std::min(1.0, s.walking_for_s / g.climb_momentum_build_s);
  const double climb_rate =
      g.climb_rate_mps * (g.climb_rate_at_rest_fraction + (1.0 - g.climb_rate_at_rest_fraction) * momentum);
  const double dz = std::clamp((z_target - s.z_m) * std::min(1.0, dt / g.height_time_constant_s),
                               -g.max_descent_rate_mps * dt, climb_rate * dt);
  s.z_m += dz;
  const double deficit = z_target - s.z_m;
  const double lift = deficit > 0 ? 1.0 - deficit / g.height_deficit_stall_m : 1.0;
  // Climbing across a steep foot plane the legs are near their reach limits (front legs folded,
  // rear legs at full extension) and the stride shrinks; walking down it, gravity does the work.
  const double slope_deg = rad_to_deg(std::max(0.0, -s.plane_pitch_rad));
  const double stride =
      1.0 - std::max(0.0, slope_deg - g.free_slope_deg) / (g.stall_slope_deg - g.free_slope_deg);
  s.stall_fraction = std::clamp(std::min(lift, stride), g.stall_min_speed_fraction, 1.0);

  s.ground_speed_mps = s.vx_mps * s.stall_fraction;
  s.pose.yaw_rad += s.vyaw_rps * dt;
  // Turning slowly, the trot turns the body about a point yaw_pivot_ahead_m ahead of its origin (the
  // loaded front feet hold, the rear ones scuff round): the origin swings sideways at -pivot x yaw
  // rate, so a 90 deg turn moves it by the pivot distance forward and outward. Walking faster, the
  // planted strides carry the body and the offset fades out (same expression in contact.cpp).
  const double pivot_m =
      sp.yaw_pivot_ahead_m * std::max(0.0, 1.0 - std::abs(s.ground_speed_mps) / sp.yaw_pivot_fade_speed_mps);
  const double vy_body = s.vy_mps * s.stall_fraction - pivot_m * s.vyaw_rps;
  const Vec2 v_world = rotate({s.ground_speed_mps, vy_body}, s.pose.yaw_rad);
  s.pose.position_m = s.pose.position_m + dt * v_world;

  // Leg odometry: the body's motion with a scale error, integrated along the reported heading.
  const Vec2 v_odom = rotate({s.ground_speed_mps * s.odom_scale, vy_body * s.odom_scale}, s.est_yaw_rad);
  s.odom_m = s.odom_m + dt * v_odom;
}

}  // namespace s2d::sim
