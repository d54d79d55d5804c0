// The stair trace criterion (Section 5.4) on hand-made telemetry at 20 Hz: nose-down past +12 deg
// and a longest all-four-feet dwell below 1.0 s; the dwell read from the rest before the arrival.
#include <gtest/gtest.h>

#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/trace/sub_states.hpp"

namespace s2d {
namespace {

constexpr double kDt = 0.05;

struct Phase {
  double until_s;    // this phase lasts until this time
  StairPhase phase;  // stair sub-state
  bool moving;       // a Move command is sent
  bool four_down;    // all four channels above 24
  double pitch_deg;  // IMU pitch, + nose down
};

std::vector<TelemetrySample> trace(const std::vector<Phase>& phases) {
  std::vector<TelemetrySample> tel;
  double t = 0.0;
  for (const Phase& ph : phases) {
    for (; t < ph.until_s - 1e-9; t += kDt) {
      TelemetrySample s;
      s.t_s = t;
      s.upper_state = UpperState::STAIR_TRAVERSAL;
      s.sub_state = static_cast<std::uint8_t>(ph.phase);
      s.cmd_vx_mps = ph.moving ? 0.3f : 0.0f;
      s.foot_force = ph.four_down ? std::array<float, 4>{30, 31, 29, 32} : std::array<float, 4>{30, 1, 2, 33};
      s.imu_pitch_deg = static_cast<float>(ph.pitch_deg);
      tel.push_back(s);
    }
  }
  return tel;
}

TEST(StairLabels, SettledArrivalDwellSpansTheStopBeforeTheDecision) {
  // Burst to 10 s, stop (square stance from 10.5 s), arrival at 11.2 s, hold, turn at 13 s.
  const auto tel = trace({{10.0, StairPhase::UP, true, false, -20.0},
                          {10.5, StairPhase::UP, false, false, -5.0},
                          {11.2, StairPhase::UP, false, true, -1.0},
                          {13.0, StairPhase::SUMMIT_STOP, false, true, 0.0},
                          {15.0, StairPhase::SUMMIT_TURN, true, false, 0.0}});
  const StairTraceLabel l = stair_trace_label(tel);
  EXPECT_NEAR(l.arrival_t_s, 11.2, 1e-9);
  EXPECT_NEAR(l.four_foot_dwell_s, 13.0 - 10.5, kDt + 1e-9);
  EXPECT_FALSE(l.overshoot);
  EXPECT_FALSE(l.overshoot_pitch_only);
}

TEST(StairLabels, ContinuousArrivalDwellStartsAtTheDecision) {
  // Four feet briefly all down mid-climb (a trot switch held long) must not count: the climb was moving.
  const auto tel = trace({{5.0, StairPhase::UP, true, true, -20.0},
                          {5.5, StairPhase::SUMMIT_STOP, false, false, 14.0},
                          {6.0, StairPhase::SUMMIT_STOP, false, true, 14.0},
                          {6.4, StairPhase::SUMMIT_STOP, false, false, 14.0},
                          {7.0, StairPhase::SUMMIT_TURN, true, false, 0.0}});
  const StairTraceLabel l = stair_trace_label(tel);
  EXPECT_NEAR(l.arrival_t_s, 5.0, 1e-9);
  EXPECT_LT(l.four_foot_dwell_s, 0.5 + 1e-9);
  EXPECT_TRUE(l.overshoot_pitch_only);  // 14 deg nose-down > 12
  EXPECT_TRUE(l.overshoot);             // and no dwell of 1.0 s
}

TEST(StairLabels, ALongDwellMasksANoseDownExcursion) {
  // The paper's masking: nose-down past 12 deg, then a stable stance for 2 s: pitch-only overshoot only.
  const auto tel = trace({{5.0, StairPhase::UP, true, false, -20.0},
                          {5.5, StairPhase::SUMMIT_STOP, false, false, 13.0},
                          {7.5, StairPhase::SUMMIT_STOP, false, true, 8.0},
                          {8.0, StairPhase::SUMMIT_TURN, true, false, 0.0}});
  const StairTraceLabel l = stair_trace_label(tel);
  EXPECT_TRUE(l.overshoot_pitch_only);
  EXPECT_FALSE(l.overshoot);
  EXPECT_GE(l.four_foot_dwell_s, 1.0);
}

TEST(StairLabels, TheDescentAfterTheSummitTurnIsNotAnOvershoot) {
  const auto tel = trace({{5.0, StairPhase::UP, true, false, -20.0},
                          {7.0, StairPhase::SUMMIT_STOP, false, true, 0.0},
                          {9.0, StairPhase::DOWN, true, false, 20.0}});
  const StairTraceLabel l = stair_trace_label(tel);
  EXPECT_NEAR(l.summit_end_t_s, 7.0, kDt + 1e-9);
  EXPECT_FALSE(l.overshoot_pitch_only);
  EXPECT_LT(l.max_nose_down_deg, 12.0);
}

}  // namespace
}  // namespace s2d
