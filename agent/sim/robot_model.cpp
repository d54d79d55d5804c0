#include "agent/sim/robot_model.hpp"

#include <nlohmann/json.hpp>

#include "shared/core/json_reader.hpp"
#include "shared/course/course.hpp"

namespace s2d::sim {

std::array<std::array<double, 2>, 4> RobotModel::nominal_feet_body_m() const {
  const double x = body.foot_span_x_m / 2, y = body.foot_row_y_m;
  return {{{x, -y}, {x, y}, {-x, -y}, {-x, y}}};  // FR, FL, RR, RL
}

std::string default_robot_file() { return assets_dir() + "/robot.json"; }

RobotModel load_robot_model(const std::string& path) {
  const auto j = load_json_file(path);
  const JsonObject top(j, path, "");
  top.only_keys({"body", "sport", "gait", "attitude", "imu", "foot_force", "ranges", "odometry", "contact", "camera"});
  RobotModel m;
  m.source_file = path;
  {
    const auto o = top.object("body");
    o.only_keys({"mass_kg", "footprint_length_m", "footprint_width_m", "footprint_corner_radius_m",
                 "standing_height_m", "hip_x_m", "hip_y_m", "foot_row_y_m", "foot_span_x_m", "foot_radius_m",
                 "leg_reach_m"});
    auto& b = m.body;
    b.mass_kg = o.number("mass_kg", 1.0, 200.0);
    b.footprint_length_m = o.number("footprint_length_m", 0.1, 3.0);
    b.footprint_width_m = o.number("footprint_width_m", 0.05, b.footprint_length_m);
    b.footprint_corner_radius_m = o.number("footprint_corner_radius_m", 0.0, b.footprint_width_m / 2);
    b.standing_height_m = o.number("standing_height_m", 0.05, 1.0);
    b.hip_x_m = o.number("hip_x_m", 0.01, b.footprint_length_m / 2);
    b.hip_y_m = o.number("hip_y_m", 0.0, b.footprint_width_m / 2);
    b.foot_row_y_m = o.number("foot_row_y_m", 0.01, b.footprint_width_m / 2);
    b.foot_span_x_m = o.number("foot_span_x_m", 0.05, b.footprint_length_m);
    b.foot_radius_m = o.number("foot_radius_m", 0.001, 0.1);
    b.leg_reach_m = o.number("leg_reach_m", b.standing_height_m, 2.0);
  }
  {
    const auto o = top.object("sport");
    o.only_keys({"command_latency_s", "command_hold_s", "velocity_time_constant_s", "max_accel_mps2",
                 "max_yaw_accel_rps2", "yaw_time_constant_s", "gait_switch_speed_mps", "gait_switch_pause_s",
                 "inplace_yaw_efficiency", "yaw_pivot_ahead_m", "yaw_pivot_fade_speed_mps"});
    auto& s = m.sport;
    s.command_latency_s = o.number("command_latency_s", 0.0, 1.0);
    s.command_hold_s = o.number("command_hold_s", 0.05, 10.0);
    s.velocity_time_constant_s = o.number("velocity_time_constant_s", 0.001, 5.0);
    s.max_accel_mps2 = o.number("max_accel_mps2", 0.05, 50.0);
    s.max_yaw_accel_rps2 = o.number("max_yaw_accel_rps2", 0.1, 100.0);
    s.yaw_time_constant_s = o.number("yaw_time_constant_s", 0.001, 5.0);
    s.gait_switch_speed_mps = o.number("gait_switch_speed_mps", 0.0, 0.5);
    s.gait_switch_pause_s = o.number("gait_switch_pause_s", 0.0, 5.0);
    s.inplace_yaw_efficiency = o.number("inplace_yaw_efficiency", 0.1, 1.0);
    s.yaw_pivot_ahead_m = o.number("yaw_pivot_ahead_m", -m.body.hip_x_m, m.body.hip_x_m);
    s.yaw_pivot_fade_speed_mps = o.number("yaw_pivot_fade_speed_mps", 0.01, 3.8);
  }
  {
    const auto o = top.object("gait");
    o.only_keys({"trot_frequency_hz", "stance_duty", "stand_speed_mps", "stand_yaw_rps", "swing_clearance_m",
                 "min_tread_purchase_m", "edge_slip_sigma_m", "touchdown_sigma_m", "climb_rate_mps", "climb_reference_speed_mps", "climb_rate_at_rest_fraction", "climb_momentum_build_s", "climb_momentum_min_speed_mps",
                 "height_deficit_stall_m", "stall_min_speed_fraction", "free_slope_deg", "stall_slope_deg", "gait_pitch_amplitude_deg"});
    auto& g = m.gait;
    g.trot_frequency_hz = o.number("trot_frequency_hz", 0.5, 10.0);
    g.stance_duty = o.number("stance_duty", 0.5, 0.8);
    g.stand_speed_mps = o.number("stand_speed_mps", 0.0, 0.2);
    g.stand_yaw_rps = o.number("stand_yaw_rps", 0.0, 0.5);
    g.swing_clearance_m = o.number("swing_clearance_m", 0.01, 0.4);
    g.min_tread_purchase_m = o.number("min_tread_purchase_m", 0.0, 0.1);
    g.edge_slip_sigma_m = o.number("edge_slip_sigma_m", 0.0, 0.1);
    g.touchdown_sigma_m = o.number("touchdown_sigma_m", 0.0, 0.1);
    g.climb_rate_mps = o.number("climb_rate_mps", 0.01, 2.0);
    g.climb_reference_speed_mps = o.number("climb_reference_speed_mps", 0.01, 3.8);
    g.climb_rate_at_rest_fraction = o.number("climb_rate_at_rest_fraction", 0.01, 1.0);
    g.climb_momentum_build_s = o.number("climb_momentum_build_s", 0.01, 30.0);
    g.climb_momentum_min_speed_mps = o.number("climb_momentum_min_speed_mps", 0.0, 1.0);
    g.height_deficit_stall_m = o.number("height_deficit_stall_m", 0.01, 0.5);
    g.stall_min_speed_fraction = o.number("stall_min_speed_fraction", 0.0, 1.0);
    g.free_slope_deg = o.number("free_slope_deg", 0.0, 89.0);
    g.stall_slope_deg = o.number("stall_slope_deg", g.free_slope_deg + 0.1, 90.0);
    g.gait_pitch_amplitude_deg = o.number("gait_pitch_amplitude_deg", 0.0, 10.0);
  }
  {
    const auto o = top.object("attitude");
    o.only_keys({"levelling_factor", "natural_frequency_hz", "damping_ratio", "accel_pitch_deg_per_mps2",
                 "blind_drop_tolerance_m", "stumble_speed_mps", "stumble_braking_mps2", "stumble_pitch_rate_dps", "tip_pitch_deg", "tip_roll_deg"});
    auto& a = m.attitude;
    a.levelling_factor = o.number("levelling_factor", 0.0, 1.0);
    a.natural_frequency_hz = o.number("natural_frequency_hz", 0.1, 50.0);
    a.damping_ratio = o.number("damping_ratio", 0.05, 5.0);
    a.accel_pitch_deg_per_mps2 = o.number("accel_pitch_deg_per_mps2", 0.0, 30.0);
    a.blind_drop_tolerance_m = o.number("blind_drop_tolerance_m", 0.0, 1.0);
    a.stumble_speed_mps = o.number("stumble_speed_mps", 0.0, 5.0);
    a.stumble_braking_mps2 = o.number("stumble_braking_mps2", 0.01, 20.0);
    if (a.stumble_braking_mps2 >= m.sport.max_accel_mps2)
      o.fail("stumble_braking_mps2", "must be below sport.max_accel_mps2 (" + std::to_string(m.sport.max_accel_mps2) +
                                         " m/s^2): the robot never brakes harder than that");
    a.stumble_pitch_rate_dps = o.number("stumble_pitch_rate_dps", 0.0, 5000.0);
    a.tip_pitch_deg = o.number("tip_pitch_deg", 5.0, 89.0);
    a.tip_roll_deg = o.number("tip_roll_deg", 5.0, 89.0);
  }
  {
    const auto o = top.object("imu");
    o.only_keys({"moving_natural_frequency_hz", "moving_damping_ratio", "standing_natural_frequency_hz",
                 "standing_damping_ratio", "moving_speed_mps", "noise_deg", "gyro_noise_rps", "yaw_drift_dps"});
    auto& i = m.imu;
    i.moving_natural_frequency_hz = o.number("moving_natural_frequency_hz", 0.05, 50.0);
    i.moving_damping_ratio = o.number("moving_damping_ratio", 0.05, 5.0);
    i.standing_natural_frequency_hz = o.number("standing_natural_frequency_hz", 0.05, 50.0);
    i.standing_damping_ratio = o.number("standing_damping_ratio", 0.05, 5.0);
    i.moving_speed_mps = o.number("moving_speed_mps", 0.0, 1.0);
    i.noise_deg = o.number("noise_deg", 0.0, 5.0);
    i.gyro_noise_rps = o.number("gyro_noise_rps", 0.0, 1.0);
    i.yaw_drift_dps = o.number("yaw_drift_dps", 0.0, 1.0);
  }
  {
    const auto o = top.object("foot_force");
    o.only_keys({"units_per_newton", "air_reading", "noise_units", "impact_gain", "edge_contact_fraction"});
    auto& f = m.foot_force;
    f.units_per_newton = o.number("units_per_newton", 0.01, 100.0);
    f.air_reading = o.number("air_reading", 0.0, 20.0);
    f.noise_units = o.number("noise_units", 0.0, 20.0);
    f.impact_gain = o.number("impact_gain", 0.0, 2.0);
    f.edge_contact_fraction = o.number("edge_contact_fraction", 0.0, 1.0);
  }
  {
    const auto o = top.object("ranges");
    o.only_keys({"rate_hz", "max_range_m", "sensor_height_m", "origin_x_m", "noise_m", "latency_s"});
    auto& r = m.ranges;
    r.rate_hz = o.number("rate_hz", 0.5, 1000.0);
    r.max_range_m = o.number("max_range_m", 0.2, 50.0);
    r.sensor_height_m = o.number("sensor_height_m", -0.3, 0.5);
    r.origin_x_m = o.number("origin_x_m", -m.body.footprint_length_m / 2, m.body.footprint_length_m / 2);
    r.noise_m = o.number("noise_m", 0.0, 0.2);
    r.latency_s = o.number("latency_s", 0.0, 1.0);
  }
  {
    const auto o = top.object("odometry");
    o.only_keys({"rate_hz", "scale_error", "stair_slip_m_per_step"});
    auto& d = m.odometry;
    d.rate_hz = o.number("rate_hz", 1.0, 1000.0);
    d.scale_error = o.number("scale_error", 0.0, 0.5);
    d.stair_slip_m_per_step = o.number("stair_slip_m_per_step", 0.0, 0.2);
  }
  {
    const auto o = top.object("contact");
    o.only_keys({"rotational_radius_m", "wall_friction", "swing_leg_friction", "shell_half_width_m", "jam_depth_m",
                 "jam_min_yaw_rps", "jam_stall_fraction", "jam_time_s"});
    auto& c = m.contact;
    c.rotational_radius_m = o.number("rotational_radius_m", 0.05, 2.0);
    c.wall_friction = o.number("wall_friction", 0.0, 2.0);
    c.swing_leg_friction = o.number("swing_leg_friction", 0.0, 2.0);
    c.shell_half_width_m = o.number("shell_half_width_m", 0.0, 0.5 * m.body.footprint_width_m);
    c.jam_depth_m = o.number("jam_depth_m", 0.005, 0.5);
    c.jam_min_yaw_rps = o.number("jam_min_yaw_rps", 0.0, 4.0);
    c.jam_stall_fraction = o.number("jam_stall_fraction", 0.0, 1.0);
    c.jam_time_s = o.number("jam_time_s", 0.01, 60.0);
  }
  return m;
}

}  // namespace s2d::sim
