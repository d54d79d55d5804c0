// CorridorMetrics (shared/analysis/labels) on hand-made streams: completion as the coordinator
// records it (the last corridor iteration in EXIT_WALK, the next one already elsewhere), failure,
// a fall, and the timing, heading and lateral-range figures.
#include <gtest/gtest.h>

#include <vector>

#include "shared/analysis/labels/corridor_metrics.hpp"
#include "shared/trace/sub_states.hpp"

namespace s2d {
namespace {

TelemetrySample sample(double t, UpperState u, CorridorPhase ph, float yaw_deg, float left = 0.27f,
                       float right = 0.28f) {
  TelemetrySample s;
  s.t_s = t;
  s.upper_state = u;
  s.sub_state = static_cast<std::uint8_t>(ph);
  s.imu_yaw_deg = yaw_deg;
  s.range_left_m = left;
  s.range_right_m = right;
  return s;
}

// Enters at t = 1, turns right 90 deg (to -91.5), walks out, leaves at t = 9 into `after`.
std::vector<TelemetrySample> corridor_run(UpperState after, CorridorPhase after_phase) {
  using P = CorridorPhase;
  const auto C = UpperState::NARROW_CORRIDOR;
  std::vector<TelemetrySample> v{sample(0, UpperState::LINE_FOLLOW, P::APPROACH, 0.5f),
                                 sample(1, C, P::APPROACH, 0.5f),
                                 sample(2, C, P::APPROACH, 1.5f, 0.25f, 0.30f),
                                 sample(4, C, P::YAW1, -40.0f, 0.5f, 0.22f),
                                 sample(5, C, P::PUSH, -45.0f),
                                 sample(6, C, P::YAW2, -80.0f),
                                 sample(7, C, P::EXIT_WALK, -92.0f, 0.3f, 0.24f),
                                 sample(8, C, P::EXIT_WALK, -91.5f),
                                 sample(9, after, after_phase, -91.5f)};
  return v;
}

TEST(CorridorMetrics, ExitWalkStraightIntoTheNextStateCountsAsCompleted) {
  // Corridor isolation: the coordinator leaves NARROW_CORRIDOR in the iteration the maneuver
  // reaches DONE, so DONE is never the state of a corridor iteration.
  for (UpperState next : {UpperState::EXIT, UpperState::LINE_REACQUIRE}) {
    const CorridorMetrics m = corridor_metrics(corridor_run(next, CorridorPhase::DONE), {});
    EXPECT_TRUE(m.seen);
    EXPECT_TRUE(m.completed);
    EXPECT_DOUBLE_EQ(m.enter_t_s, 1.0);
    EXPECT_DOUBLE_EQ(m.exit_t_s, 9.0);
    EXPECT_DOUBLE_EQ(m.corridor_time_s, 8.0);
    EXPECT_NEAR(m.turn_deg, -92.0, 1e-5);
    EXPECT_NEAR(m.exit_heading_error_deg, 2.0, 1e-5);      // -91.5 against the -89.5 exit axis
    EXPECT_NEAR(m.peak_heading_deviation_deg, 2.5, 1e-5);  // -92.0 in EXIT_WALK
    EXPECT_NEAR(m.min_lateral_range_m, 0.22, 1e-6);
  }
  // The next state's own phase numbering in the following iteration does not matter either.
  EXPECT_TRUE(
      corridor_metrics(corridor_run(UpperState::LINE_REACQUIRE, CorridorPhase::APPROACH), {}).completed);
}

TEST(CorridorMetrics, FailureTimeoutAndFallAreNotCompletions) {
  EXPECT_FALSE(corridor_metrics(corridor_run(UpperState::EXIT, CorridorPhase::FAILED), {}).completed);
  // Still in the corridor when the record ends (a fall stops the trial).
  auto open = corridor_run(UpperState::EXIT, CorridorPhase::DONE);
  open.pop_back();
  EXPECT_FALSE(corridor_metrics(open, {}).completed);
  // Left before turning (the approach timed out).
  auto early = corridor_run(UpperState::EXIT, CorridorPhase::DONE);
  early.erase(early.begin() + 3, early.end() - 1);
  EXPECT_FALSE(corridor_metrics(early, {}).completed);
  // Ground truth shows a fall inside the segment.
  const auto tel = corridor_run(UpperState::EXIT, CorridorPhase::DONE);
  std::vector<TruthSample> truth(tel.size());
  truth[4].contact = 1;
  truth[4].penetration_m = 0.001f;
  EXPECT_TRUE(corridor_metrics(tel, truth).completed);
  EXPECT_TRUE(corridor_metrics(tel, truth).wall_contact);
  truth[5].fall = 1;
  EXPECT_FALSE(corridor_metrics(tel, truth).completed);
}

}  // namespace
}  // namespace s2d
