// The simulated Go2's physical description, loaded once from assets/robot.json and validated.
// Every field has its unit in its name; the reason for each value is in robot.json beside it.
#pragma once
#include <array>
#include <string>

namespace s2d::sim {

struct BodyModel {
  double mass_kg;
  double footprint_length_m;
  double footprint_width_m;
  double footprint_corner_radius_m;
  double standing_height_m;
  double hip_x_m;
  double hip_y_m;
  double foot_row_y_m;
  double foot_span_x_m;
  double foot_radius_m;
  double leg_reach_m;
};

struct SportModel {
  double command_latency_s;
  double command_hold_s;
  double velocity_time_constant_s;
  double max_accel_mps2;
  double max_yaw_accel_rps2;
  double yaw_time_constant_s;
  double gait_switch_speed_mps;
  double gait_switch_pause_s;
  double inplace_yaw_efficiency;
  double yaw_pivot_ahead_m;         // turning slowly, the trot turns the body about this point, m ahead
  double yaw_pivot_fade_speed_mps;  // the pivot offset fades out linearly up to this forward speed
};

struct GaitModel {
  double trot_frequency_hz;
  double stance_duty;
  double stand_speed_mps;
  double stand_yaw_rps;
  double swing_clearance_m;
  double min_tread_purchase_m;
  double edge_slip_sigma_m;
  double touchdown_sigma_m;
  double climb_rate_mps;
  double climb_reference_speed_mps;
  double climb_rate_at_rest_fraction;
  double climb_momentum_build_s;       // walking time without a stop over which the climb's lift builds to full, s
  double climb_momentum_min_speed_mps; // slower than this forward, the trot is creeping or stopping: the build-up restarts
  double height_deficit_stall_m;
  double stall_min_speed_fraction;
  double free_slope_deg;
  double stall_slope_deg;
  double gait_pitch_amplitude_deg;
};

struct AttitudeModel {
  double levelling_factor;
  double natural_frequency_hz;
  double damping_ratio;
  double accel_pitch_deg_per_mps2;
  double blind_drop_tolerance_m;
  double stumble_speed_mps;
  double stumble_braking_mps2;   // braking harder than this, a blind step down trips the trot too, m/s^2
  double stumble_pitch_rate_dps;
  double tip_pitch_deg;
  double tip_roll_deg;
};

struct ImuModel {
  double moving_natural_frequency_hz;
  double moving_damping_ratio;
  double standing_natural_frequency_hz;
  double standing_damping_ratio;
  double moving_speed_mps;
  double noise_deg;
  double gyro_noise_rps;
  double yaw_drift_dps;
};

struct FootForceModel {
  double units_per_newton;
  double air_reading;
  double noise_units;
  double impact_gain;
  double edge_contact_fraction;
};

struct RangeModel {
  double rate_hz;
  double max_range_m;
  double sensor_height_m;
  double origin_x_m;  // the beams' origin ahead of the body origin: the L1 lidar in the head
  double noise_m;
  double latency_s;
};

struct OdometryModel {
  double rate_hz;
  double scale_error;
  double stair_slip_m_per_step;
};

struct ContactModel {
  double rotational_radius_m;   // legs' resistance to yaw against translation (contact.cpp)
  double wall_friction;         // Coulomb coefficient between the robot's legs/shell and a wall
  double swing_leg_friction;    // the same for a leg in swing brushing a wall (it slides along it)
  double shell_half_width_m;    // touching points nearer the centre line than this are the shell, not a leg
  double jam_depth_m;           // penetration no rigid-wall step can leave: a leg is trapped
  double jam_min_yaw_rps;       // commanded yaw rates below this never count as a wedge
  double jam_stall_fraction;    // a yaw made below this fraction of the commanded one is stalled
  double jam_time_s;            // stalled this long by the walls: a foot is caught, the robot falls
};

struct RobotModel {
  std::string source_file;
  BodyModel body;
  SportModel sport;
  GaitModel gait;
  AttitudeModel attitude;
  ImuModel imu;
  FootForceModel foot_force;
  RangeModel ranges;
  OdometryModel odometry;
  ContactModel contact;

  // Nominal foot positions in the body frame (FR, FL, RR, RL), from the foot span and rows.
  std::array<std::array<double, 2>, 4> nominal_feet_body_m() const;
};

// Loads and validates robot.json; throws ConfigError naming the file and field.
RobotModel load_robot_model(const std::string& path);
std::string default_robot_file();

}  // namespace s2d::sim
