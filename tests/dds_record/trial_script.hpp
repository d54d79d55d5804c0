// What the test publisher (dds_test_publisher.cpp) sends, defined once so the tests can compute every
// expected row from the same functions: a stair-like trial whose telemetry, truth and frames are pure
// functions of the iteration number, and the hostile mix with its count per reason.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "db/store/records.hpp"
#include "shared/trace/sub_states.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::test {

inline constexpr double kDt = 0.005;       // iteration period, s (200 Hz)
inline constexpr int kTruthEvery = 4;      // one truth sample every 4 iterations (50 Hz)
inline constexpr int kFrameEvery = 10;     // one ROI frame every 10 iterations (20 Hz)
inline constexpr int kStairFrom = 40;      // iterations of LINE_FOLLOW before the stair
inline constexpr int kArrivalAt = 200;     // UP ends (SUMMIT_STOP) here
inline constexpr int kSummitTurnAt = 300;  // SUMMIT_TURN begins here

inline double iteration_t_s(int i) {
  return i * kDt;
}

inline TelemetrySample expected_telemetry(int i) {
  TelemetrySample s;
  s.t_s = iteration_t_s(i);
  s.upper_state = i < kStairFrom ? UpperState::LINE_FOLLOW : UpperState::STAIR_TRAVERSAL;
  const StairPhase ph = i < kArrivalAt      ? StairPhase::UP
                        : i < kSummitTurnAt ? StairPhase::SUMMIT_STOP
                                            : StairPhase::SUMMIT_TURN;
  s.sub_state = static_cast<std::uint8_t>(ph);
  // A climb (negative pitch), then a nose-down swing past the criterion's 12 deg after arrival.
  s.imu_pitch_deg = i < kArrivalAt ? static_cast<float>(-18.0 * std::sin(0.02 * i))
                                   : static_cast<float>(14.0 * std::sin(0.05 * (i - kArrivalAt)));
  s.imu_roll_deg = static_cast<float>(0.5 * std::cos(0.1 * i));
  s.imu_yaw_deg = static_cast<float>(0.01 * i);
  s.gyro_x_rps = static_cast<float>(0.001 * i);
  s.gyro_y_rps = static_cast<float>(-0.002 * i);
  s.gyro_z_rps = static_cast<float>(0.003 * i);
  for (int f = 0; f < 4; ++f)  // each foot lifts for 5 of every 60 iterations: short four-foot dwells
    s.foot_force[static_cast<std::size_t>(f)] =
        ((i + 15 * f) % 60) < 5 ? 3.0f : static_cast<float>(30 + f + (i % 7));
  s.range_front_m = static_cast<float>(2.0 - 0.001 * i);
  s.range_left_m = 0.75f;
  s.range_right_m = 0.8f;
  s.odom_x_m = static_cast<float>(0.3 * s.t_s);
  s.odom_y_m = static_cast<float>(0.01 * s.t_s);
  s.cmd_vx_mps = 0.3f;
  s.cmd_vy_mps = 0.0f;
  s.cmd_vyaw_rps = static_cast<float>(0.1 * std::sin(0.03 * i));
  s.loop_period_s = static_cast<float>(kDt);
  s.line_offset_m = static_cast<float>(0.02 * std::sin(0.07 * i));
  s.line_slope = static_cast<float>(0.1 * std::cos(0.07 * i));
  s.line_valid = static_cast<std::uint8_t>(i % 3 != 0);
  s.stair_min_pitch_deg = -18.0f;
  s.stair_margin_deg = static_cast<float>(i % 11);
  s.stair_peak_events = static_cast<std::uint8_t>(i / 100);
  return s;
}

// Truth for iteration i (i a multiple of kTruthEvery); its t_s is i's trial time.
inline TruthSample expected_truth(int i) {
  TruthSample g;
  g.t_s = iteration_t_s(i);
  g.x_m = static_cast<float>(0.3 * g.t_s);
  g.y_m = static_cast<float>(-0.01 * i);
  g.z_m = static_cast<float>(0.001 * i);
  g.yaw_deg = static_cast<float>(0.5 * i);
  g.pitch_deg = static_cast<float>(-0.1 * i);
  g.roll_deg = 0.25f;
  g.vx_mps = 0.3f;
  for (int f = 0; f < 4; ++f)
    g.foot_level[static_cast<std::size_t>(f)] = static_cast<std::int8_t>((i / 100 + f) % 3 - 1);
  g.on_top = static_cast<std::uint8_t>(i >= kArrivalAt);
  g.contact = static_cast<std::uint8_t>(i % 50 == 0);
  g.penetration_m = static_cast<float>(0.0001 * (i % 13));
  g.fall = 0;
  g.far_edge_m = static_cast<float>(1.0 - 0.002 * i);
  return g;
}

// Frame k (taken at iteration k * kFrameEvery): bytes that depend on k.
inline db::RoiFrame expected_frame(int k) {
  db::RoiFrame f;
  f.t_s = iteration_t_s(k * kFrameEvery);
  f.width = 160;
  f.height = 32 + k % 5;
  f.encoding = "jpeg";
  f.data.resize(static_cast<std::size_t>(2000 + 37 * k));
  for (std::size_t b = 0; b < f.data.size(); ++b)
    f.data[b] = static_cast<std::uint8_t>((b * 31 + static_cast<std::size_t>(k) * 7) & 0xff);
  f.data[0] = 0xFF;  // a JPEG's start-of-image marker, as the store checks
  f.data[1] = 0xD8;
  f.data[2] = 0xFF;
  return f;
}

inline std::string trial_config_json(std::uint64_t seed) {
  return "{\"kind\":\"stair\",\"seed\":" + std::to_string(seed) + ",\"rate_hz\":200,\"cadence\":\"settle\"}";
}
inline constexpr const char* kSummaryJson = "{\"trial\":\"stair\",\"success\":true,\"duration_s\":2.0}";

// The hostile mix (mode "hostile"): per reason, how many samples the publisher sends.
inline constexpr int kHostileValidBefore = 20;  // valid iterations 0..19 first
inline constexpr int kHostileNanTime = 3;       // telemetry with NaN t_s
inline constexpr int kHostileZeroStamp = 2;     // telemetry with stamp_ns 0
inline constexpr int kHostileEventNanTime = 1;  // an event with NaN t_s
inline constexpr int kHostileTruthNanTime = 1;  // truth with NaN sim_t_s
inline constexpr int kHostileOutOfOrder = 4;    // telemetry repeating earlier seqs/times
inline constexpr int kHostileUnknownTrial = 3;  // telemetry of trial 0 or a trial never started
inline constexpr int kHostileOversized = 3;     // ROI beyond the recorder's limit (bytes or side)
inline constexpr int kHostileMalformed = 2;     // ROI empty or in an unknown encoding
inline constexpr int kHostileInvalidField = 1;  // telemetry with upper_state 9 (no such state)
inline constexpr int kHostileAbsurdValues = 2;  // valid times, NaN pitch / 1e30 foot force: stored
inline constexpr int kHostileValidAfter = 20;   // valid iterations after the mix, the first two swapped
inline constexpr std::size_t kHostileRoiLimitBytes = 64 * 1024;  // the test recorder's max_roi_bytes

}  // namespace s2d::test
