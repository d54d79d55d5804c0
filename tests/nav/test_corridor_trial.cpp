// The corridor trial in the simulator on fixed seeds (Section 6.3): the split turn threads the
// 0.55 m corridor without touching a wall; the in-place baseline from the same approach touches them.
// The N-seed figures of both arms are measured by bench_corridor_trial.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "agent/sim/robot_model.hpp"
#include "shared/course/course.hpp"
#include "shared/trace/sub_states.hpp"
#include "tests/nav/corridor_run.hpp"

namespace s2d {
namespace {

using test::CorridorRun;
using test::run_corridor;

TEST(CorridorTrial, SplitTurnCompletesWithoutWallContact) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const CorridorRun r = run_corridor("split", seed);
    SCOPED_TRACE(fmt::format("seed {}", seed));
    EXPECT_TRUE(r.summary.success);
    EXPECT_TRUE(r.summary.corridor.seen);
    EXPECT_TRUE(r.summary.corridor.completed);
    EXPECT_FALSE(r.summary.corridor.wall_contact);
    EXPECT_NEAR(std::abs(r.summary.corridor.turn_deg), 90.0, 5.0);
    EXPECT_LT(r.summary.corridor.exit_heading_error_deg, 5.0);
    const bool yawed = std::any_of(r.record.events.begin(), r.record.events.end(), [](const TrialEvent& e) {
      return e.kind == EventKind::sub_transition && e.machine == EventMachine::corridor &&
             e.from_state == static_cast<std::uint8_t>(CorridorPhase::YAW1) &&
             e.to_state == static_cast<std::uint8_t>(CorridorPhase::PUSH);
    });
    EXPECT_TRUE(yawed);
  }
}

// The exit leg's axis, halfway between its two walls (course.json).
double exit_leg_axis_x_m() {
  const Course c = load_course(std::string(S2D_ASSETS_DIR) + "/course.json", "corridor");
  double inner = 0, outer = 0;
  for (const auto& w : c.walls) {
    if (w.name == "corridor_inner_west") inner = w.from_m.x;
    if (w.name == "corridor_outer_east") outer = w.from_m.x;
  }
  return 0.5 * (inner + outer);
}

// The trot's forward yaw pivot (robot.json sport.yaw_pivot_ahead_m) carries the body on across the
// corner over the two 45 deg yaws: the split turn ends nearer the exit leg's axis (seed 1: 4.6 cm off
// it; 8.6 cm from the same stop with the pivot at the body origin, whose side beam then reads 0.18 m),
// towards the paper's 0.265 m minimum lateral range.
TEST(CorridorTrial, SplitTurnEndsNearTheExitLegAxis) {
  const double axis = exit_leg_axis_x_m();
  ASSERT_GT(axis, 4.0);
  for (std::uint64_t seed : {1u, 2u}) {
    const CorridorRun r = run_corridor("split", seed);
    SCOPED_TRACE(fmt::format("seed {}", seed));
    const auto& tel = r.record.telemetry;
    ASSERT_GE(r.record.truth.size(), tel.size());
    std::size_t i = 0;
    while (i < tel.size() && !(tel[i].upper_state == UpperState::NARROW_CORRIDOR &&
                               tel[i].sub_state == static_cast<std::uint8_t>(CorridorPhase::EXIT_WALK)))
      ++i;
    ASSERT_LT(i, tel.size());
    EXPECT_LT(std::abs(r.record.truth[i].x_m - axis), 0.06);
    EXPECT_GT(r.summary.corridor.min_lateral_range_m, 0.21);
  }
}

TEST(CorridorTrial, InPlaceBaselineTouchesTheWalls) {
  for (std::uint64_t seed : {1u, 2u}) {
    const CorridorRun r = run_corridor("inplace", seed);
    SCOPED_TRACE(fmt::format("seed {}", seed));
    EXPECT_TRUE(r.summary.corridor.seen);
    EXPECT_TRUE(r.summary.corridor.wall_contact);  // the footprint cannot turn in place in 0.55 m
    // The walls are rigid: whatever the outcome, the footprint is never driven into them.
    EXPECT_LT(r.summary.corridor.max_penetration_m, 0.002);
    const bool touched = std::any_of(r.record.events.begin(), r.record.events.end(),
                                     [](const TrialEvent& e) { return e.kind == EventKind::contact_begin; });
    EXPECT_TRUE(touched);
  }
}

// Section 6.3: the baseline's yaw touches the walls and is usually deflected through (the swinging
// legs slide along the wall, robot.json contact.swing_leg_friction), and sometimes the wedge holds
// for a trot cycle and the robot falls; which one is decided by the stop pose and the gait phase at
// the wedge. On the same seeds the split turn never touches a wall.
TEST(CorridorTrial, InPlaceBaselineSometimesTouchesAndStillCompletesWhileSplitStaysClear) {
  int touched_and_completed = 0, fell = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(fmt::format("seed {}", seed));
    const CorridorRun in = run_corridor("inplace", seed);
    EXPECT_TRUE(in.summary.corridor.wall_contact);
    EXPECT_LT(in.summary.corridor.max_penetration_m, 0.002);
    if (in.summary.success && in.summary.corridor.completed) {
      ++touched_and_completed;
      EXPECT_NEAR(std::abs(in.summary.corridor.turn_deg), 90.0, 10.0);
    }
    if (in.summary.failure_mode == "fall") ++fell;
    const CorridorRun split = run_corridor("split", seed);
    EXPECT_TRUE(split.summary.success);
    EXPECT_FALSE(split.summary.corridor.wall_contact);
  }
  EXPECT_GE(touched_and_completed, 4);  // most get through
  EXPECT_GE(fell, 1);                   // not all
}

}  // namespace
}  // namespace s2d
