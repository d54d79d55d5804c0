// The line-following module's parameters, declared once: X(type, name, default, lo, hi, unit,
// meaning), the "line_pipeline" and "line_follow" sections of assets/params.json
// (shared/core/param_table.hpp says what is generated from them). The paper gives none of them
// ("provided with the reference implementation"); the defaults are this project's, for its course.
#pragma once

#define S2D_LINE_PIPELINE_PARAMS(X)                                                                      \
  X(double, roi_top_fraction, 0.5, 0.0, 0.95, "1", "ROI = rows [fraction x height, height): the lower half") \
  X(int, sample_rows, 24, 2, 4096, "rows", "rows scanned, evenly spaced over the ROI")                    \
  X(double, lookahead_fraction, 0.5, 0.0, 1.0, "1", "where the offset is read: 0 = ROI top row, 1 = ROI bottom row") \
  X(double, dark_ratio, 0.5, 0.05, 0.95, "1", "tape pixels are darker than this fraction of the ROI's median") \
  X(int, min_contrast_gray, 50, 1, 254, "gray", "... and at least this many grey levels below it")       \
  X(int, min_run_px, 4, 1, 4096, "px", "narrower dark runs are noise")                                    \
  X(double, max_run_fraction, 0.8, 0.01, 1.0, "1", "wider runs (fraction of the image width) are not tape") \
  X(int, min_rows, 6, 2, 4096, "rows", "sampled rows that must show the tape for a valid line")         \
  X(int, max_gap_rows, 4, 0, 4096, "rows", "sampled rows without tape tolerated inside the band")         \
  X(double, tape_width_m, 0.10, 0.005, 1.0, "m", "the tape's width (Table 3)")                            \
  X(double, sideways_width_ratio, 2.0, 1.2, 20.0, "1", "a band row wider than this many tape widths is the tape crossing the view: a corner") \
  X(int, min_corner_rows, 2, 1, 4096, "rows", "sideways rows needed to report a corner")                  \
  X(double, camera_height_m, 0.37, 0.05, 2.0, "m", "floor model: optical centre above the floor")         \
  X(double, camera_ahead_m, 0.30, -1.0, 1.0, "m", "floor model: optical centre ahead of the body origin")   \
  X(double, camera_pitch_down_deg, 35.0, 1.0, 89.0, "deg", "floor model: optical axis below the horizontal") \
  X(double, camera_hfov_deg, 70.0, 10.0, 170.0, "deg", "floor model: horizontal field of view (square pixels)")

// Speeds and rates within the Go2 sport API's limits (vx up to 3.8 m/s, vyaw +-4 rad/s).
#define S2D_LINE_FOLLOW_PARAMS(X)                                                                        \
  X(double, forward_speed_mps, 0.55, 0.0, 3.8, "m/s", "vx while following (constant; trot gait)")          \
  X(double, kp_rps, 1.2, 0.0, 20.0, "rad/s", "yaw rate per unit of normalised offset")                    \
  X(double, kd_rad, 0.15, 0.0, 20.0, "rad", "yaw rate per unit of offset rate (1/s), from consecutive valid frames") \
  X(double, k_slope_rps, 0.0, -20.0, 20.0, "rad/s", "yaw rate per unit of image slope (px/px)")           \
  X(double, max_yaw_rate_rps, 1.5, 0.01, 4.0, "rad/s", "|vyaw| limit while following")                    \
  X(double, lost_line_timeout_s, 1.0, 0.0, 60.0, "s", "dropouts longer than this stop the robot and report the loss") \
  X(double, min_confidence, 0.2, 0.0, 1.0, "1", "valid measurements below this confidence count as no line") \
  X(double, dropout_yaw_gain_per_rad, 1.43, 0.0, 20.0, "1/rad", "offset shift per rad of own yaw during a dropout: 1 / tan(hfov / 2)") \
  X(double, corner_angle_deg, 90.0, 10.0, 180.0, "deg", "heading change of a corner (the course's are nominally 90)") \
  X(double, corner_turn_in_m, 0.17, -0.5, 0.5, "m", "the corner turn starts this far before the corner")  \
  X(double, corner_speed_mps, 0.05, 0.02, 3.8, "m/s", "vx during a corner turn (>= 0.02 m/s: no gait switch, Section 4.3)") \
  X(double, corner_yaw_rate_rps, 2.0, 0.1, 4.0, "rad/s", "|vyaw| limit during a corner turn")             \
  X(double, heading_gain_rps_per_rad, 4.0, 0.1, 50.0, "rad/s/rad", "yaw rate per rad of IMU heading error (turn, blind approach)") \
  X(double, corner_done_deg, 5.0, 0.1, 45.0, "deg", "the corner turn ends within this of its target heading") \
  X(double, corner_match_m, 0.25, 0.01, 2.0, "m", "a corner seen again within this of its prediction is the same corner") \
  X(double, corner_timeout_s, 5.0, 0.5, 60.0, "s", "a corner not taken within this (approach + turn) is a loss")
