// Parameters of the stair traversal (Section 4.4, Table 2). Defaults are Table 2 exactly; the
// options beyond the paper are named and off by default.
#pragma once
#include <cstdint>

namespace s2d::nav {

enum class Cadence : std::uint8_t {
  settle,           // climb-settle: burst, stop, evaluate on the settled pitch (the paper's proposal)
  continuous,       // climb without stopping, evaluate in motion (the paper's ablation arm)
};

enum class ArrivalRule : std::uint8_t {
  relative,  // min pitch < PITCH_DEEP, then pitch - min > PITCH_RECOVERY (the paper's rule)
  absolute,  // pitch > absolute_arrival_pitch_deg after the minimum climb (the ablation it did not run)
};

struct StairParams {
  Cadence cadence = Cadence::settle;
  double climb_speed_mps = 0.3;            // VX_UP (Table 2)
  double burst_s = 1.0;                    // climb burst (Table 2)
  double stop_s = 2.0;                     // stop between bursts (Table 2)
  double settle_delay_s = 0.8;             // into a stop before a sample counts as settled
  double pitch_filter_weight = 1.0;        // weight of the newest IMU pitch in the per-iteration low-pass the rule reads (1 = raw)
  double pitch_deep_deg = -24.5;           // PITCH_DEEP (Table 2)
  double recovery_margin_deg = 12.0;       // PITCH_RECOVERY: 12 deployed, 16 in the ablation (Table 2)
  double min_climb_s = 2.0;                // minimum climb time before arrival (Table 2)
  double stuck_window_s = 1.2;             // stuck guard window of climbing time (Table 2)
  double stuck_displacement_m = 0.05;      // stuck guard: less than this in the window (Table 2)
  double stuck_speed_mps = 0.4;            // raised climb velocity while stuck
  double watchdog_s = 18.0;                // arrival watchdog (Table 2)
  double peak_hysteresis_deg = 3.0;        // a deep-pitch excursion ends this far above PITCH_DEEP
  ArrivalRule arrival_rule = ArrivalRule::relative;
  double absolute_arrival_pitch_deg = -6.0;  // for ArrivalRule::absolute
  bool four_foot_gate = false;             // future work (v): arrival also needs all four feet down
  double four_foot_gate_s = 0.3;           // for that long
  double contact_threshold = 24.0;         // foot-force contact threshold, sensor units (Table 2)
  // After arrival.
  double summit_stop_s = 3.5;              // SUMMIT_STOP (and SUMMIT_STOP2) hold, s (not in Table 2; params.json)
  double summit_back_m = 0.0;              // optional SUMMIT_BACK micro-retreat (0 = skip)
  double summit_shift_level_deg = 4.0;     // SUMMIT_SHIFT walks towards level until |pitch| below this
  double summit_shift_max_m = 0.15;        // and at most this far
  double summit_recentre_m = 0.07;         // after backing the front feet off the far edge, back this much more
  double summit_shift_speed_mps = 0.08;
  double summit_turn_deg = -90.0;          // heading change on the top (+ left); set from the course
  double summit_turn_rate_rps = 0.6;
  double yaw_forward_mps = 0.02;           // kept during yaws to suppress gait switching (Section 4.3)
  double down_speed_mps = 0.10;            // slow deliberate descent
  double down_nose_down_deg = 8.0;         // DOWN ends after a nose-down excursion past this ...
  double down_level_deg = 4.0;             // ... and the pitch back within this of level ...
  double down_level_s = 1.0;               // ... for this long
  double down_max_m = 1.5;                 // DOWN gives up after this distance
};

}  // namespace s2d::nav
