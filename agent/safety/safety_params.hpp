// The safety supervisor's limits. Fixed by the robot's API and the deployment, not
// tuned per trial.
#pragma once

namespace s2d::safety {

struct SafetyParams {
  double lowstate_stale_s = 0.100;     // no accepted rt/lowstate for this long -> StopMove, trial aborted
  double heartbeat_timeout_s = 0.500;  // the lease holder silent this long -> StopMove, trial stopped
  double move_resend_period_s = 0.20;  // an unchanged Move is re-sent at least this often (>= 2 Hz; the
                                       // robot holds a Move for 1 s)
  double min_send_interval_s = 0.01;   // a changed Move goes out at most this often (100 Hz), so a 500 Hz
                                       // loop does not flood the sport service
  double hold_resend_period_s = 0.50;  // StopMove is repeated this often while holding (e-stop, aborts)
};

// What a plausible sensor sample looks like; anything else is hostile (rejected and counted).
struct SampleLimits {
  double max_abs_angle_rad = 3.5;   // rpy beyond +-pi is not an angle the IMU reports
  double max_abs_yaw_rad = 1e4;     // yaw may be unwrapped, but not absurdly
  double max_abs_gyro_rps = 50.0;   // the IMU's range is ~35 rad/s
  double min_foot_force = -100.0;   // raw units; ~30 standing, ~0 in the air
  double max_foot_force = 2000.0;   // ~60x a standing foot: no real contact reads this
  double max_range_m = 100.0;       // range_info beyond this is not a range
  double max_abs_position_m = 1e4;  // odometry
  double max_abs_velocity_mps = 20.0;
  int max_image_side_px = 4096;     // decoded camera images
  long max_image_bytes = 4L << 20;  // encoded camera images (JPEG), 4 MiB
};

}  // namespace s2d::safety
