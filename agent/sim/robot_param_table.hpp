// Every parameter of the simulated Go2, declared once: X(type, name, default, lo, hi, unit, meaning),
// one table per section of assets/robot.json (shared/core/param_table.hpp says what is generated
// from them). The defaults are the values the simulator runs with (robot.json holds the same; a test
// checks it). Where each value comes from, and how the calibrated ones were fitted with the commands
// that reproduce the fit: docs/calibration.md. Ranges bound what the loader accepts; rules relating
// two fields (a hip inside the footprint, ...) are in robot_model.cpp.
#pragma once

#define S2D_BODY_PARAMS(X)                                                                              \
  X(double, mass_kg, 15.2, 1.0, 200.0, "kg", "total mass (base and four legs)")                           \
  X(double, footprint_length_m, 0.75, 0.1, 3.0, "m", "standing body length, head and tail included (Table 3)") \
  X(double, footprint_width_m, 0.35, 0.05, 3.0, "m", "standing body width, legs splayed (Table 3)")       \
  X(double, footprint_corner_radius_m, 0.13, 0.0, 1.5, "m", "calibrated: rounding of the footprint's corners (head and rump taper)") \
  X(double, standing_height_m, 0.32, 0.05, 1.0, "m", "body origin above the feet when standing")          \
  X(double, hip_x_m, 0.1934, 0.01, 1.5, "m", "hip joints ahead of and behind the body origin")             \
  X(double, hip_y_m, 0.0465, 0.0, 1.5, "m", "hip joints either side of the centre line")                  \
  X(double, foot_row_y_m, 0.142, 0.01, 1.5, "m", "feet either side of the centre line")                   \
  X(double, foot_span_x_m, 0.36, 0.05, 3.0, "m", "front-rear foot span")                                   \
  X(double, foot_radius_m, 0.022, 0.001, 0.1, "m", "foot sphere radius")                                  \
  X(double, leg_reach_m, 0.448, 0.05, 2.0, "m", "full leg extension below the hip")                       \
  X(double, damping_height_m, 0.10, 0.0, 1.0, "m", "body origin above the feet in damping mode (lying on its legs)") \
  X(double, fallen_height_m, 0.12, 0.0, 1.0, "m", "a fallen body's origin collapses down to this height") \
  X(double, fall_collapse_speed_mps, 0.8, 0.01, 20.0, "m/s", "how fast a fallen body collapses")

#define S2D_SPORT_PARAMS(X)                                                                             \
  X(double, command_latency_s, 0.03, 0.0, 1.0, "s", "sport request to effect (DDS and the 500 Hz control tick)") \
  X(double, command_hold_s, 1.0, 0.05, 10.0, "s", "the latest Move is held this long, then the robot stops") \
  X(double, velocity_time_constant_s, 0.18, 0.001, 5.0, "s", "first-order response to a velocity step")   \
  X(double, max_accel_mps2, 1.2, 0.05, 50.0, "m/s^2", "calibrated: acceleration and braking limit")       \
  X(double, max_yaw_accel_rps2, 6.0, 0.1, 100.0, "rad/s^2", "yaw acceleration limit of the trot")        \
  X(double, yaw_time_constant_s, 0.12, 0.001, 5.0, "s", "first-order yaw-rate response")                 \
  X(double, gait_switch_speed_mps, 0.015, 0.0, 0.5, "m/s", "below this forward speed a yaw command switches to the turn-in-place gait") \
  X(double, gait_switch_pause_s, 0.45, 0.0, 5.0, "s", "the robot stands this long at each gait switch")   \
  X(double, inplace_yaw_efficiency, 0.8, 0.1, 1.0, "1", "the in-place gait turns at this fraction of the commanded rate") \
  X(double, yaw_pivot_ahead_m, 0.05, -1.5, 1.5, "m", "calibrated: turning slowly, the trot turns the body about this point ahead of its origin") \
  X(double, yaw_pivot_fade_speed_mps, 0.2, 0.01, 3.8, "m/s", "the pivot offset fades out linearly up to this forward speed")

#define S2D_GAIT_PARAMS(X)                                                                              \
  X(double, trot_frequency_hz, 2.6, 0.5, 10.0, "Hz", "trot cycle rate")                                    \
  X(double, stance_duty, 0.55, 0.5, 0.8, "1", "fraction of a cycle a foot is on the ground")              \
  X(double, stand_speed_mps, 0.01, 0.0, 0.2, "m/s", "below this speed with no motion commanded, stepping stops") \
  X(double, stand_yaw_rps, 0.03, 0.0, 0.5, "rad/s", "and below this yaw rate")                            \
  X(double, swing_clearance_m, 0.17, 0.01, 0.4, "m", "foot lift of the trot: taller risers stop the foot") \
  X(double, min_tread_purchase_m, 0.015, 0.0, 0.1, "m", "a foot centre needs this much tread inside an edge, else it slides off") \
  X(double, edge_slip_sigma_m, 0.012, 0.0, 0.1, "m", "seed-drawn scatter of each touchdown on the stairs") \
  X(double, touchdown_sigma_m, 0.006, 0.0, 0.1, "m", "seed-drawn scatter of each touchdown on flat ground") \
  X(double, stairs_zone_m, 0.1, 0.0, 1.0, "m", "a touchdown within this (each axis) of a stair level scatters as on the stairs") \
  X(double, step_up_min_m, 0.05, 0.0, 0.5, "m", "a touchdown this much above its lift-off is a step up (odometry slip)") \
  X(double, climb_rate_mps, 0.28, 0.01, 2.0, "m/s", "calibrated: how fast the legs raise the body onto a riser at full momentum") \
  X(double, climb_reference_speed_mps, 0.3, 0.01, 3.8, "m/s", "walking speed whose momentum gives the full climb rate") \
  X(double, climb_rate_at_rest_fraction, 0.15, 0.01, 1.0, "1", "calibrated: fraction of the climb rate from a standstill (no momentum)") \
  X(double, climb_momentum_build_s, 3.0, 0.01, 30.0, "s", "calibrated: walking time without a stop over which the climb's lift builds to full") \
  X(double, climb_momentum_min_speed_mps, 0.05, 0.0, 1.0, "m/s", "slower than this forward, the build-up restarts") \
  X(double, height_time_constant_s, 0.08, 0.001, 5.0, "s", "the body height follows the feet with this time constant") \
  X(double, max_descent_rate_mps, 0.6, 0.01, 10.0, "m/s", "the body lowers at most this fast")           \
  X(double, height_deficit_stall_m, 0.07, 0.01, 0.5, "m", "the body lagging the feet's rise by this much stalls forward progress") \
  X(double, stall_min_speed_fraction, 0.45, 0.0, 1.0, "1", "calibrated: the stride kept while fully stalled") \
  X(double, free_slope_deg, 25.0, 0.0, 89.0, "deg", "calibrated: full stride while the feet span an incline up to this") \
  X(double, stall_slope_deg, 55.0, 0.1, 90.0, "deg", "calibrated: the stride is down to stall_min_speed_fraction across this foot-plane slope") \
  X(double, gait_pitch_amplitude_deg, 0.6, 0.0, 10.0, "deg", "body pitch oscillation at the trot frequency")

#define S2D_ATTITUDE_PARAMS(X)                                                                          \
  X(double, levelling_factor, 0.50, 0.0, 1.0, "1", "calibrated: body pitch = this x the foot plane's pitch") \
  X(double, natural_frequency_hz, 1.6, 0.1, 50.0, "Hz", "second-order attitude response to foot-plane changes") \
  X(double, damping_ratio, 0.55, 0.05, 5.0, "1", "its damping (a step overshoots ~12%)")                  \
  X(double, accel_pitch_deg_per_mps2, 2.5, 0.0, 30.0, "deg/(m/s^2)", "braking pitches the body nose-down, accelerating nose-up") \
  X(double, blind_drop_tolerance_m, 0.08, 0.0, 1.0, "m", "a front foot landing this much below its lift-off is a blind step down") \
  X(double, stumble_speed_mps, 0.16, 0.0, 5.0, "m/s", "calibrated: faster than this, a blind step down trips the trot") \
  X(double, stumble_braking_mps2, 0.4, 0.01, 20.0, "m/s^2", "calibrated: braking harder than this, a blind step down trips it too") \
  X(double, stumble_max_nose_up_deg, 5.0, 0.0, 89.0, "deg", "a body pitched further nose-up than this does not trip") \
  X(double, stumble_pitch_rate_dps, 650.0, 0.0, 5000.0, "deg/s", "calibrated: nose-down pitch rate a trip gives the body") \
  X(double, tip_pitch_deg, 31.0, 5.0, 89.0, "deg", "nose-down pitch at which the CoM passes over the front feet") \
  X(double, tip_nose_up_factor, 1.6, 1.0, 3.0, "1", "nose-up tipping pitch as a multiple of tip_pitch_deg (the legs hold a climb's lean)") \
  X(double, tip_roll_deg, 35.0, 5.0, 89.0, "deg", "roll at which the CoM passes over the side feet")     \
  X(double, fallen_pitch_deg, 70.0, 0.0, 90.0, "deg", "a body falling forward or backward comes to rest at this pitch") \
  X(double, fallen_roll_deg, 80.0, 0.0, 90.0, "deg", "a body falling sideways comes to rest at this roll") \
  X(double, fall_frequency_fraction, 0.5, 0.01, 10.0, "1", "the tumble's response: this fraction of natural_frequency_hz ...") \
  X(double, fall_damping_ratio, 1.0, 0.05, 5.0, "1", "... critically damped")

#define S2D_IMU_PARAMS(X)                                                                               \
  X(double, moving_natural_frequency_hz, 2.0, 0.05, 50.0, "Hz", "calibrated: the estimator's attitude bandwidth in motion (it lags)") \
  X(double, moving_damping_ratio, 0.8, 0.05, 5.0, "1", "and overshoots")                                  \
  X(double, standing_natural_frequency_hz, 3.0, 0.05, 50.0, "Hz", "standing still, the estimate settles quickly") \
  X(double, standing_damping_ratio, 0.9, 0.05, 5.0, "1", "and without overshoot")                         \
  X(double, moving_speed_mps, 0.03, 0.0, 1.0, "m/s", "above this body speed the estimator is in its moving regime") \
  X(double, noise_deg, 0.15, 0.0, 5.0, "deg", "white noise on each reported angle")                      \
  X(double, gyro_noise_rps, 0.01, 0.0, 1.0, "rad/s", "white noise on each gyro axis")                     \
  X(double, yaw_drift_dps, 0.003, 0.0, 1.0, "deg/s", "seed-drawn yaw bias of the integrated heading, up to this")

#define S2D_FOOT_FORCE_PARAMS(X)                                                                        \
  X(double, units_per_newton, 0.885, 0.01, 100.0, "units/N", "calibrated: sensor reading per newton of load") \
  X(double, air_reading, 1.0, 0.0, 20.0, "units", "reading of a foot in the air")                          \
  X(double, noise_units, 1.5, 0.0, 20.0, "units", "white noise per channel")                                \
  X(double, impact_gain, 0.25, 0.0, 2.0, "1", "extra load fraction just after touchdown (trot impact)")    \
  X(double, edge_contact_fraction, 0.45, 0.0, 1.0, "1", "a foot on an edge reads this fraction plus the rest in proportion to its tread")

#define S2D_RANGE_PARAMS(X)                                                                             \
  X(double, rate_hz, 10.0, 0.5, 1000.0, "Hz", "rt/utlidar/range_info rate")                                \
  X(double, max_range_m, 2.0, 0.2, 50.0, "m", "reported when nothing is in front of a beam")               \
  X(double, sensor_height_m, 0.05, -0.3, 0.5, "m", "beams start this far above the body origin")          \
  X(double, origin_x_m, 0.0, -1.5, 1.5, "m", "the beams' origin ahead of the body origin, on the centre line") \
  X(double, noise_m, 0.004, 0.0, 0.2, "m", "white noise per reading")                                     \
  X(double, latency_s, 0.03, 0.0, 1.0, "s", "driver processing delay")

#define S2D_ODOMETRY_PARAMS(X)                                                                          \
  X(double, rate_hz, 50.0, 1.0, 1000.0, "Hz", "rt/sportmodestate rate")                                    \
  X(double, scale_error, 0.02, 0.0, 0.5, "1", "seed-drawn leg-odometry scale error, up to +- this")       \
  X(double, stair_slip_m_per_step, 0.012, 0.0, 0.2, "m", "calibrated: seed-drawn odometry error per step up a riser")

#define S2D_CONTACT_PARAMS(X)                                                                           \
  X(double, rotational_radius_m, 0.28, 0.05, 2.0, "m", "how much of a wall's push turns the body rather than shoving it") \
  X(double, wall_friction, 0.5, 0.0, 2.0, "1", "Coulomb coefficient between the robot's legs/shell and a wall") \
  X(double, swing_leg_friction, 0.0, 0.0, 2.0, "1", "calibrated: the same for a leg in swing brushing a wall (it slides along)") \
  X(double, shell_half_width_m, 0.06, 0.0, 1.5, "m", "touching points nearer the centre line than this are the shell, not a leg") \
  X(double, jam_depth_m, 0.05, 0.005, 0.5, "m", "a penetration no rigid-wall step can leave: a leg is trapped") \
  X(double, jam_min_yaw_rps, 0.1, 0.0, 4.0, "rad/s", "commanded yaw rates below this never count as a wedge") \
  X(double, jam_stall_fraction, 0.25, 0.0, 1.0, "1", "a yaw made below this fraction of the commanded one is stalled") \
  X(double, jam_time_s, 0.385, 0.01, 60.0, "s", "calibrated: stalled this long by the walls, a foot is caught and the robot falls")
