// Sampling the robot's state streams as the Go2 publishes them: rt/lowstate every step (IMU rpy
// and gyro, foot_force), rt/sportmodestate at its rate (odometry), rt/utlidar/range_info at its
// rate after the driver's latency. Noise comes from the seed's sensor stream only.
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {
namespace {

// Static load sharing among the stance feet: the least-norm vertical forces that carry the weight
// with no net moment about the centre of mass (two feet in a trot cannot cancel every moment; the
// least-squares solution is what the gait's dynamics average to).
std::array<double, 4> stance_loads(const SimModel& m, const SimState& s) {
  std::array<double, 4> f{};
  const double weight = m.robot.body.mass_kg * 9.81;
  int idx[4], n = 0;
  for (int i = 0; i < 4; ++i)
    if (s.feet[i].in_stance) idx[n++] = i;
  if (n == 0) return f;
  if (n == 1) {
    f[idx[0]] = weight;
    return f;
  }
  // Rows: sum f = W; sum f x = 0; sum f y = 0 (body frame about the origin).
  double A[3][4] = {};
  for (int k = 0; k < n; ++k) {
    const Vec2 b = world_to_body(s.pose, s.feet[idx[k]].position_m);
    A[0][k] = 1.0;
    A[1][k] = b.x;
    A[2][k] = b.y;
  }
  const double rhs[3] = {weight, 0.0, 0.0};
  std::array<double, 4> sol{};
  if (n == 2) {
    // Least squares: (A^T A) f = A^T rhs.
    double M[2][2] = {{0, 0}, {0, 0}}, v[2] = {0, 0};
    for (int r = 0; r < 3; ++r)
      for (int i = 0; i < 2; ++i) {
        v[i] += A[r][i] * rhs[r];
        for (int j = 0; j < 2; ++j) M[i][j] += A[r][i] * A[r][j];
      }
    const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    if (std::abs(det) < 1e-12) {
      sol[0] = sol[1] = weight / 2;
    } else {
      sol[0] = (v[0] * M[1][1] - v[1] * M[0][1]) / det;
      sol[1] = (v[1] * M[0][0] - v[0] * M[1][0]) / det;
    }
  } else {
    // Least norm: f = A^T (A A^T)^-1 rhs.
    double G[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < n; ++k) G[i][j] += A[i][k] * A[j][k];
    // Solve G y = rhs by Cramer's rule (3x3).
    auto det3 = [](const double X[3][3]) {
      return X[0][0] * (X[1][1] * X[2][2] - X[1][2] * X[2][1]) - X[0][1] * (X[1][0] * X[2][2] - X[1][2] * X[2][0]) +
             X[0][2] * (X[1][0] * X[2][1] - X[1][1] * X[2][0]);
    };
    const double d = det3(G);
    double y[3] = {weight / n, 0, 0};
    if (std::abs(d) > 1e-12) {
      for (int c = 0; c < 3; ++c) {
        double X[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) X[i][j] = j == c ? rhs[i] : G[i][j];
        y[c] = det3(X) / d;
      }
      for (int k = 0; k < n; ++k) sol[k] = A[0][k] * y[0] + A[1][k] * y[1] + A[2][k] * y[2];
    } else {
      for (int k = 0; k < n; ++k) sol[k] = weight / n;
    }
  }
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += std::max(0.0, sol[k]);
  for (int k = 0; k < n; ++k) f[idx[k]] = total > 0 ? std::max(0.0, sol[k]) * weight / total : weight / n;
  return f;
}

}  // namespace

void sensors_update(const SimModel& m, SimState& s, double /*dt_s*/) {
  const RobotModel& rm = m.robot;
  RobotSensors& out = s.sensors;
  Rng& rng = s.rng_sensor;
  out.t_s = s.t_s;

  // rt/lowstate
  out.lowstate_stamp_s = s.t_s;
  const double n_rad = deg_to_rad(rm.imu.noise_deg);
  out.imu_rpy_rad = {static_cast<float>(s.est_roll_rad + rng.normal(n_rad)),
                     static_cast<float>(s.est_pitch_rad + rng.normal(n_rad)),
                     static_cast<float>(s.est_yaw_rad + rng.normal(n_rad))};
  out.gyro_rps = {static_cast<float>(s.roll_rate_rps + rng.normal(rm.imu.gyro_noise_rps)),
                  static_cast<float>(s.pitch_rate_rps + rng.normal(rm.imu.gyro_noise_rps)),
                  static_cast<float>(s.vyaw_rps + rng.normal(rm.imu.gyro_noise_rps))};
  const std::array<double, 4> load = stance_loads(m, s);
  const FootForceModel& ff = rm.foot_force;
  const double r = rm.body.foot_radius_m;
  for (int i = 0; i < 4; ++i) {
    const FootState& f = s.feet[i];
    double reading = ff.air_reading;
    if (s.fallen && (s.fall_direction != 0)) {
      // Tumbling: the legs flail; only the feet the body falls onto carry anything, erratically.
      const bool front = i == kFR || i == kFL;
      reading = (s.fall_direction == 1) == front ? ff.air_reading + std::abs(rng.normal(12.0)) : ff.air_reading;
    } else if (f.in_stance) {
      double units = load[i] * ff.units_per_newton;
      const double since = s.t_s - f.touchdown_t_s;
      if (f.touchdown_t_s >= 0 && since >= 0) units *= 1.0 + ff.impact_gain * std::exp(-since / 0.05);
      if (f.level >= 0 && f.edge_distance_m < r) {
        units *= ff.edge_contact_fraction + (1.0 - ff.edge_contact_fraction) * std::max(0.0, f.edge_distance_m) / r;
      }
      reading = units;
    }
    out.foot_force[i] = static_cast<float>(std::max(0.0, reading + rng.normal(ff.noise_units)));
  }

  // rt/sportmodestate
  if (s.t_s + 1e-12 >= s.next_sport_t_s) {
    s.next_sport_t_s += 1.0 / rm.odometry.rate_hz;
    out.sport_stamp_s = s.t_s;
    out.odom_position_m = {static_cast<float>(s.odom_m.x), static_cast<float>(s.odom_m.y),
                           static_cast<float>(s.z_m)};
    out.odom_velocity_mps = {static_cast<float>(s.ground_speed_mps), static_cast<float>(s.vy_mps), 0.0f};
    out.odom_yaw_speed_rps = static_cast<float>(s.vyaw_rps);
  }

  // rt/utlidar/range_info: measured now, delivered after the driver's latency.
  if (s.t_s + 1e-12 >= s.next_range_t_s) {
    s.next_range_t_s += 1.0 / rm.ranges.rate_hz;
    const auto d = cast_ranges(m, s);
    std::array<float, 3> reading{};
    for (int i = 0; i < 3; ++i)
      reading[i] = static_cast<float>(std::clamp(d[i] + rng.normal(rm.ranges.noise_m), 0.0, rm.ranges.max_range_m));
    s.ranges_in_flight.push_back({s.t_s + rm.ranges.latency_s, reading});
  }
  while (!s.ranges_in_flight.empty() && s.ranges_in_flight.front().first <= s.t_s + 1e-12) {
    const auto& r3 = s.ranges_in_flight.front().second;
    out.range_stamp_s = s.t_s;
    out.range_front_m = r3[0];
    out.range_left_m = r3[1];
    out.range_right_m = r3[2];
    s.ranges_in_flight.pop_front();
  }
}

}  // namespace s2d::sim
