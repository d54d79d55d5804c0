// Body attitude and what the IMU reports.
// The locomotion controller levels the body only partly: body pitch ~ k x the pitch of the plane
// through the feet (k: robot.json attitude.levelling_factor), reached through a lightly damped
// second-order response, plus pitching under acceleration and the trot's oscillation. The robot tips
// over when the nose-down pitch carries the centre of mass past the front feet.
// The IMU's rpy comes from the Go2's state estimator: in motion it lags and overshoots the body, at
// rest it settles (Section 4.4) — modelled as a second-order tracker whose bandwidth and damping
// depend on whether the robot is moving.
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {
namespace {

// Least-squares plane z = a + b x + c y through the feet, in the yaw-aligned body frame.
void foot_plane(const SimState& s, double* pitch, double* roll) {
  double sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0;
  for (const auto& f : s.feet) {
    const Vec2 b = world_to_body(s.pose, f.position_m);
    sx += b.x;
    sy += b.y;
    sz += f.height_m;
    sxx += b.x * b.x;
    syy += b.y * b.y;
    sxy += b.x * b.y;
    sxz += b.x * f.height_m;
    syz += b.y * f.height_m;
  }
  const double n = 4.0;
  // Centred normal equations for (b, c).
  const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  const double cxz = sxz - sx * sz / n, cyz = syz - sy * sz / n;
  const double det = cxx * cyy - cxy * cxy;
  double b = 0, c = 0;
  if (std::abs(det) > 1e-12) {
    b = (cxz * cyy - cyz * cxy) / det;
    c = (cyz * cxx - cxz * cxy) / det;
  }
  *pitch = -std::atan(b);  // front higher -> nose up -> negative (Unitree convention)
  *roll = std::atan(c);    // left higher -> right side down -> positive
}

void second_order(double& x, double& v, double target, double omega, double zeta, double dt) {
  const double a = omega * omega * (target - x) - 2.0 * zeta * omega * v;
  v += a * dt;
  x += v * dt;
}

}  // namespace

void attitude_update(const SimModel& m, SimState& s, double dt) {
  const AttitudeModel& a = m.robot.attitude;
  foot_plane(s, &s.plane_pitch_rad, &s.plane_roll_rad);
  if (dt <= 0.0) {
    s.pitch_rad = a.levelling_factor * s.plane_pitch_rad;
    s.roll_rad = a.levelling_factor * s.plane_roll_rad;
    return;
  }
  const double omega = 2.0 * kPi * a.natural_frequency_hz;
  if (s.fallen) {
    // Tumbling: the body keeps rotating towards lying on the lower terrain.
    const double rest_pitch = deg_to_rad(a.fallen_pitch_deg), rest_roll = deg_to_rad(a.fallen_roll_deg);
    const double target = s.fall_direction == 1 ? rest_pitch : s.fall_direction == -1 ? -rest_pitch : s.pitch_rad;
    second_order(s.pitch_rad, s.pitch_rate_rps, target, omega * a.fall_frequency_fraction, a.fall_damping_ratio, dt);
    const double roll_target = s.fall_direction == 2 ? rest_roll : s.fall_direction == -2 ? -rest_roll : s.roll_rad;
    second_order(s.roll_rad, s.roll_rate_rps, roll_target, omega * a.fall_frequency_fraction, a.fall_damping_ratio, dt);
    return;
  }
  double pitch_target = a.levelling_factor * s.plane_pitch_rad - deg_to_rad(a.accel_pitch_deg_per_mps2) * s.ax_mps2;
  if (s.stepping) {
    pitch_target += deg_to_rad(m.robot.gait.gait_pitch_amplitude_deg) * std::sin(4.0 * kPi * s.gait_phase);
  }
  const double roll_target = a.levelling_factor * s.plane_roll_rad;
  second_order(s.pitch_rad, s.pitch_rate_rps, pitch_target, omega, a.damping_ratio, dt);
  second_order(s.roll_rad, s.roll_rate_rps, roll_target, omega, a.damping_ratio, dt);

  // Tipping: nose-down past the front feet, or sideways past the side feet. Climbing nose-up is
  // held by the legs (the controller leans into the climb), so the backward limit is wider.
  const double tip = deg_to_rad(a.tip_pitch_deg);
  std::int8_t dir = 0;
  if (s.pitch_rad > tip) dir = 1;
  else if (s.pitch_rad < -a.tip_nose_up_factor * tip) dir = -1;
  else if (s.roll_rad > deg_to_rad(a.tip_roll_deg)) dir = 2;
  else if (s.roll_rad < -deg_to_rad(a.tip_roll_deg)) dir = -2;
  if (dir != 0) {
    s.fallen = true;
    s.fall_direction = dir;
    s.mode = SportMode::fallen;
    s.stepping = false;
    const char* what = dir == 1 ? "forward (nose down)" : dir == -1 ? "backward" : dir == 2 ? "to the right" : "to the left";
    s.events.push_back({s.t_s, EventKind::fall,
                        std::string("tipped over ") + what + " at pitch " +
                            std::to_string(rad_to_deg(s.pitch_rad)) + " deg, roll " +
                            std::to_string(rad_to_deg(s.roll_rad)) + " deg"});
  }
}

void imu_update(const SimModel& m, SimState& s, double dt) {
  if (dt <= 0.0) return;
  const ImuModel& im = m.robot.imu;
  const bool moving = s.stepping || std::abs(s.ground_speed_mps) > im.moving_speed_mps;
  const double f = moving ? im.moving_natural_frequency_hz : im.standing_natural_frequency_hz;
  const double zeta = moving ? im.moving_damping_ratio : im.standing_damping_ratio;
  const double omega = 2.0 * kPi * f;
  second_order(s.est_pitch_rad, s.est_pitch_rate_rps, s.pitch_rad, omega, zeta, dt);
  second_order(s.est_roll_rad, s.est_roll_rate_rps, s.roll_rad, omega, zeta, dt);
}

}  // namespace s2d::sim
