#include "agent/sim/sim.hpp"

#include <cmath>

namespace s2d::sim {

SimModel load_sim_model(const std::string& course_file, const std::string& course_name,
                        const std::string& robot_file) {
  return SimModel{load_course(course_file, course_name), load_robot_model(robot_file)};
}

SimState init_state(const SimModel& m, std::uint64_t seed) {
  SimState s;
  s.seed = seed;
  s.rng_gait = Rng(seed, "gait");
  s.rng_sensor = Rng(seed, "sensor");
  s.rng_odom = Rng(seed, "odometry");
  Rng rng_start(seed, "start");

  // Approach offset (perpendicular to the start heading) and heading skew, from the seed only.
  const StartPose& st = m.course.start;
  const double lateral = rng_start.uniform(-1.0, 1.0) * st.jitter_lateral_m;
  const double skew = rng_start.uniform(-1.0, 1.0) * st.jitter_heading_rad;
  s.pose.yaw_rad = st.pose.yaw_rad + skew;
  s.pose.position_m = st.pose.position_m + lateral * unit_from_yaw(st.pose.yaw_rad + kPi / 2);

  const auto nominal = m.robot.nominal_feet_body_m();
  double sum_h = 0.0;
  for (int i = 0; i < 4; ++i) {
    FootState& f = s.feet[i];
    f.position_m = body_to_world(s.pose, {nominal[i][0], nominal[i][1]});
    const TerrainPoint tp = terrain_at(m, f.position_m);
    f.height_m = tp.height_m;
    f.level = tp.level;
    f.edge_distance_m = tp.edge_distance_m;
    f.in_stance = true;
    f.touchdown_t_s = -1.0;
    f.liftoff_height_m = tp.height_m;
    sum_h += tp.height_m;
  }
  s.z_m = m.robot.body.standing_height_m + sum_h / 4.0;
  s.gait_phase = rng_start.uniform();
  s.mode = SportMode::balance_stand;

  s.yaw_bias_rps = deg_to_rad(rng_start.uniform(-1.0, 1.0) * m.robot.imu.yaw_drift_dps);
  s.odom_scale = 1.0 + rng_start.uniform(-1.0, 1.0) * m.robot.odometry.scale_error;
  s.odom_stair_slip_m = rng_start.uniform(-1.0, 1.0) * m.robot.odometry.stair_slip_m_per_step;
  s.est_yaw_rad = 0.0;  // the odometry frame starts at the robot's own start pose

  attitude_update(m, s, 0.0);  // settle the foot plane for the first sample
  s.est_pitch_rad = s.pitch_rad;
  s.est_roll_rad = s.roll_rad;
  sensors_update(m, s, 0.0);
  return s;
}

void send_command(const SimModel& m, SimState& s, const SportCommand& c) {
  s.in_flight.push_back({s.t_s + m.robot.sport.command_latency_s, c});
}

void step(const SimModel& m, SimState& s, double dt_s) {
  const double yaw_before = s.pose.yaw_rad;
  s.t_s += dt_s;
  sport_update(m, s, dt_s);
  base_update(m, s, dt_s);
  contact_update(m, s, dt_s);
  gait_update(m, s, dt_s);
  attitude_update(m, s, dt_s);
  // The reported heading integrates the true rotation plus the gyro bias.
  s.est_yaw_rad += wrap_angle(s.pose.yaw_rad - yaw_before) + s.yaw_bias_rps * dt_s;
  imu_update(m, s, dt_s);
  sensors_update(m, s, dt_s);
}

TruthSample truth(const SimModel& m, const SimState& s) {
  TruthSample t;
  t.t_s = s.t_s;
  t.x_m = static_cast<float>(s.pose.position_m.x);
  t.y_m = static_cast<float>(s.pose.position_m.y);
  t.z_m = static_cast<float>(s.z_m);
  t.yaw_deg = static_cast<float>(rad_to_deg(wrap_angle(s.pose.yaw_rad)));
  t.pitch_deg = static_cast<float>(rad_to_deg(s.pitch_rad));
  t.roll_deg = static_cast<float>(rad_to_deg(s.roll_rad));
  t.vx_mps = static_cast<float>(s.ground_speed_mps);
  bool all_top = m.course.platform.has_value();
  const int top = m.course.platform ? static_cast<int>(m.course.platform->levels.size()) - 1 : -2;
  for (int i = 0; i < 4; ++i) {
    t.foot_level[i] = static_cast<std::int8_t>(s.feet[i].level);
    t.foot_x_m[i] = static_cast<float>(s.feet[i].position_m.x);
    t.foot_y_m[i] = static_cast<float>(s.feet[i].position_m.y);
    t.foot_z_m[i] = static_cast<float>(s.feet[i].height_m);
    if (s.feet[i].level != top) all_top = false;
  }
  t.on_top = all_top ? 1 : 0;
  t.contact = s.in_contact ? 1 : 0;
  t.penetration_m = static_cast<float>(s.penetration_m);
  t.fall = s.fallen ? 1 : 0;
  if (m.course.platform) {
    // Along the climb direction: from the climb side toward the centre.
    const Platform& p = *m.course.platform;
    Vec2 d{0, 0};
    switch (p.climb_side) {
      case Side::north: d = {0, -1}; break;
      case Side::south: d = {0, 1}; break;
      case Side::east: d = {-1, 0}; break;
      case Side::west: d = {1, 0}; break;
    }
    const Vec2 far_edge = p.center_m + p.top_half_size_m() * d;
    const Vec2 front_mid = 0.5 * (s.feet[kFR].position_m + s.feet[kFL].position_m);
    t.far_edge_m = static_cast<float>(dot(far_edge - front_mid, d));
  }
  return t;
}

}  // namespace s2d::sim
