// The corridor trial in the simulator on fixed seeds (Section 6.3): the split turn threads the
// 0.55 m corridor without touching a wall; the in-place baseline from the same approach touches them.
// With S2D_CORRIDOR_SEEDS=N set it also prints the N-seed figures of both arms (not a check;
// S2D_CORRIDOR_ROBOT=file swaps the robot description for them).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"
#include "agent/sim/robot_model.hpp"
#include "shared/course/course.hpp"
#include "shared/trace/sub_states.hpp"

namespace s2d {
namespace {

struct CorridorRun {
  trial::TrialRecord record;
  trial::TrialSummary summary;
};

CorridorRun run_corridor(const std::string& maneuver, std::uint64_t seed) {
  trial::TrialOptions t;
  t.kind = "corridor";
  t.seed = seed;
  t.maneuver = maneuver;
  t.course_file = std::string(S2D_ASSETS_DIR) + "/course.json";
  t.robot_file = std::string(S2D_ASSETS_DIR) + "/robot.json";
  if (const char* f = std::getenv("S2D_CORRIDOR_ROBOT")) t.robot_file = f;  // figures with another robot file
  t.base_params_file = std::string(S2D_ASSETS_DIR) + "/params.json";
  const nav::NavParams params = trial::resolve_params(t);
  const trial::SimWorld world = trial::load_sim_world(t.course_file, t.kind, t.robot_file);
  trial::LockstepOptions lo;
  lo.seed = seed;
  lo.max_duration_s = trial::default_max_duration_s(t.kind);
  lo.camera = trial::kind_uses_camera(t.kind);
  CorridorRun r;
  r.record = trial::run_lockstep_trial(world, params, lo, t.kind);
  r.summary = trial::summarize(r.record);
  return r;
}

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

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}
double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0.0;
}

TEST(CorridorTrial, PrintFigures) {
  const char* env = std::getenv("S2D_CORRIDOR_SEEDS");
  if (!env) GTEST_SKIP() << "set S2D_CORRIDOR_SEEDS=N to print the N-seed figures";
  const int n = std::atoi(env);
  for (const std::string maneuver : {"split", "inplace"}) {
    int ok = 0, contact = 0, completed = 0;
    std::vector<double> time, exit_err, peak;
    double min_lat = 1e9, max_pen = 0;
    std::string fails;
    for (int seed = 1; seed <= n; ++seed) {
      const CorridorRun r = run_corridor(maneuver, seed);
      const auto& c = r.summary.corridor;
      contact += c.wall_contact;
      completed += c.completed;
      min_lat = std::min(min_lat, c.min_lateral_range_m);
      max_pen = std::max(max_pen, c.max_penetration_m);
      if (r.summary.success) {
        ++ok;
        time.push_back(c.corridor_time_s);
        exit_err.push_back(c.exit_heading_error_deg);
        peak.push_back(c.peak_heading_deviation_deg);
      } else {
        fails += fmt::format(" {}:{}", seed, r.summary.failure_mode);
      }
    }
    std::printf("%s\n",
                fmt::format("{}: {}/{} success, {} completed, {} wall contact, fails [{} ]; corridor time "
                            "{:.2f}+-{:.2f} s, exit heading error {:.2f}+-{:.2f} deg, peak deviation "
                            "{:.2f}+-{:.2f} deg, min lateral {:.3f} m, max penetration {:.4f} m",
                            maneuver, ok, n, completed, contact, fails, mean(time), sd(time), mean(exit_err),
                            sd(exit_err), mean(peak), sd(peak), min_lat, max_pen)
                    .c_str());
  }
}

}  // namespace
}  // namespace s2d
