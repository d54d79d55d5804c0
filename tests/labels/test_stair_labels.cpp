// The stair trace criterion (Section 5.4) on hand-made telemetry at 20 Hz: nose-down past +12 deg
// and a longest all-four-feet dwell below 1.0 s; the dwell read from the rest before the arrival.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <utility>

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


// Ground truth (the simulator's label): a front foot that leaves the top over its far edge before the
// summit turn has stepped off it, whether or not the front feet as a row are past the far edge, and it
// is an overshoot if the robot then falls or comes to rest with it there; feet below the top while
// climbing are not an overshoot; a fall without stepping off is a fall.
std::vector<TruthSample> truth_levels(const std::vector<std::pair<double, std::array<std::int8_t, 4>>>& phases,
                                      double far_edge_m, double fall_from_s = 1e9) {
  std::vector<TruthSample> out;
  double t = 0.0;
  for (const auto& [until_s, levels] : phases) {
    for (; t < until_s - 1e-9; t += kDt) {
      TruthSample g;
      g.t_s = t;
      g.foot_level = levels;
      g.on_top = std::all_of(levels.begin(), levels.end(), [](std::int8_t l) { return l == 2; }) ? 1 : 0;
      g.far_edge_m = static_cast<float>(far_edge_m);
      g.fall = t >= fall_from_s ? 1 : 0;
      out.push_back(g);
    }
  }
  return out;
}

TEST(StairTruth, AFrontFootSteppingOffTheTopIsAnOvershootEvenIfTheRowIsNotPast) {
  const auto tel = trace({{6.0, StairPhase::UP, true, false, -20.0},
                          {7.0, StairPhase::UP, true, false, 0.0},
                          {9.0, StairPhase::SUMMIT_STOP, false, false, 20.0}});
  // Climbing (front feet on L2, then L3), all four on L3, then FR down on L2 and the robot falls.
  const auto truth = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 0, 0}}, {7.0, {2, 2, 2, 2}}, {9.0, {1, 2, 2, 2}}},
                                  0.01, 7.5);
  EXPECT_EQ(stair_truth_outcome(tel, truth), std::optional<std::string>("overshoot"));
  // The same drop with the front row 0.4 m from the far edge: a foot slipping back off the near edge.
  const auto slipped = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 0, 0}}, {9.0, {1, 2, 0, 0}}}, 0.4);
  EXPECT_EQ(stair_truth_outcome(tel, slipped), std::optional<std::string>("non_arrival"));
}

// A front foot that dips over the far edge as the robot stops and is set back on the top before the
// hold ends leaves a stable four-foot stance on the top: safe. Still there when the hold ends: the robot
// came to rest over the edge, an overshoot even without a fall.
TEST(StairTruth, AFootThatDipsOverTheFarEdgeAndComesBackIsSafeOneThatStaysIsAnOvershoot) {
  const auto tel = trace({{6.0, StairPhase::UP, true, false, -20.0},
                          {9.0, StairPhase::SUMMIT_STOP, false, true, 0.0},
                          {9.5, StairPhase::SUMMIT_SHIFT, true, false, 0.0},
                          {12.0, StairPhase::SUMMIT_TURN, true, false, 0.0}});
  const auto back = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 2, 2}}, {6.4, {1, 2, 2, 2}}, {12.0, {2, 2, 2, 2}}},
                                 0.01);
  EXPECT_EQ(stair_truth_outcome(tel, back), std::optional<std::string>("safe"));
  const auto stays = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 2, 2}}, {9.2, {1, 1, 2, 2}}, {12.0, {2, 2, 2, 2}}},
                                  0.01);
  EXPECT_EQ(stair_truth_outcome(tel, stays), std::optional<std::string>("overshoot"));
  // On the top when the hold ended, then SUMMIT_SHIFT walked a front foot off and the turn began with it
  // there: the turn pivots it over the edge.
  const auto off_at_turn =
      truth_levels({{3.0, {1, 1, -1, -1}}, {9.2, {2, 2, 2, 2}}, {12.0, {1, 2, 2, 2}}}, 0.01);
  EXPECT_EQ(stair_truth_outcome(tel, off_at_turn), std::optional<std::string>("overshoot"));
  // The trial ended during the hold, standing over the edge, without a fall.
  const auto ended = trace({{6.0, StairPhase::UP, true, false, -20.0}, {8.0, StairPhase::SUMMIT_STOP, false, true, 10.0}});
  const auto ended_truth = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 2, 2}}, {8.0, {1, 1, 2, 2}}}, 0.01);
  EXPECT_EQ(stair_truth_outcome(ended, ended_truth), std::optional<std::string>("overshoot"));
  // A dip that came back, then a fall long after the summit turn: a fall, not an overshoot.
  const auto late_fall = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 2, 2}}, {6.4, {1, 2, 2, 2}}, {12.0, {2, 2, 2, 2}}},
                                      0.01, 11.0);
  EXPECT_EQ(stair_truth_outcome(tel, late_fall), std::optional<std::string>("fall"));
  // The same dip and a fall before the hold ends: it tripped off the edge.
  const auto tripped = truth_levels({{3.0, {1, 1, -1, -1}}, {6.0, {2, 2, 2, 2}}, {6.4, {1, 2, 2, 2}}, {12.0, {2, 2, 2, 2}}},
                                    0.01, 6.3);
  EXPECT_EQ(stair_truth_outcome(tel, tripped), std::optional<std::string>("overshoot"));
}

TEST(StairTruth, FeetBelowTheTopWhileClimbingAndAFallAreNotAnOvershoot) {
  const auto tel = trace({{6.0, StairPhase::UP, true, false, -20.0}, {9.0, StairPhase::UP, true, false, -30.0}});
  const auto truth = truth_levels({{3.0, {0, 0, -1, -1}}, {9.0, {2, 1, 0, 0}}}, 0.3, 7.0);
  EXPECT_EQ(stair_truth_outcome(tel, truth), std::optional<std::string>("fall"));
}

}  // namespace
}  // namespace s2d
