// The full course in lockstep (Section 6.1): line -> obstacle -> corridor -> stairs on fixed seeds.
// Checked from the ground truth and the course: the obstacle is seen by the front range, the detour
// never touches it, the line is taken up again beyond it, and the route runs on to its EXIT.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>
#include <string>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_summary.hpp"
#include "shared/course/course.hpp"

namespace s2d {
namespace {

bool has(const trial::TrialRecord& r, const std::string& kind, const std::string& text) {
  for (const auto& e : r.events)
    if (to_string(e.kind) == std::string(kind) && e.detail.find(text) != std::string::npos) return true;
  return false;
}

// An upper transition, from its typed fields.
bool is_upper(const TrialEvent& e, UpperState from, UpperState to) {
  return e.kind == EventKind::transition && e.machine == EventMachine::upper &&
         e.from_state == static_cast<std::uint8_t>(from) && is_transition_to(e, to);
}
bool went(const trial::TrialRecord& r, UpperState from, UpperState to) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const TrialEvent& e) { return is_upper(e, from, to); });
}

TEST(EndToEnd, TheFullRouteAvoidsTheObstacleAndCompletes) {
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "e2e", sim::default_robot_file());
  const nav::NavParams p = nav::load_nav_params(nav::default_params_file());
  ASSERT_EQ(w.sim.course.obstacles.size(), 1u);
  const Box& box = w.sim.course.obstacles.front();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(seed);
    trial::LockstepOptions o;
    o.seed = seed;
    o.max_duration_s = 150.0;
    const trial::TrialRecord rec = trial::run_lockstep_trial(w, p, o, TrialKind::e2e);
    EXPECT_TRUE(rec.finished && !rec.failed) << rec.failure_mode;
    EXPECT_TRUE(went(rec, UpperState::LINE_FOLLOW, UpperState::OBSTACLE_DETECTED));
    EXPECT_TRUE(went(rec, UpperState::OBSTACLE_DETECTED, UpperState::AVOIDANCE));
    EXPECT_FALSE(has(rec, "contact_begin", box.name));
    EXPECT_TRUE(went(rec, UpperState::LINE_FOLLOW, UpperState::NARROW_CORRIDOR));
    EXPECT_TRUE(went(rec, UpperState::LINE_FOLLOW, UpperState::STAIR_TRAVERSAL));
    // The line was taken up again beyond the box (truth), before the corridor.
    double back_on_line_x = -1;
    for (const auto& e : rec.events)
      if (is_upper(e, UpperState::LINE_REACQUIRE, UpperState::LINE_FOLLOW)) {
        for (const auto& g : rec.truth)
          if (g.t_s >= e.t_s) {
            back_on_line_x = g.x_m;
            EXPECT_NEAR(g.y_m, box.center_m.y, 0.12);
            break;
          }
        break;
      }
    EXPECT_GT(back_on_line_x, box.center_m.x + box.size_x_m / 2);
    const nlohmann::json j = trial::to_json(trial::summarize(rec));
    for (const char* k : {"trial",
                          "seed",
                          "success",
                          "duration_s",
                          "transitions",
                          "failure_mode",
                          "truth_outcome",
                          "arrival_t_s",
                          "arrival_rule",
                          "min_pitch_deg",
                          "max_nose_down_deg",
                          "four_foot_dwell_s",
                          "watchdog",
                          "wall_contact",
                          "max_penetration_m",
                          "min_lateral_range_m",
                          "exit_heading_error_deg",
                          "peak_heading_deviation_deg",
                          "corridor_time_s",
                          "lost_line_events",
                          "max_recovery_s",
                          "traversal_time_s"})
      EXPECT_TRUE(j.contains(k)) << k;
  }
}

}  // namespace
}  // namespace s2d
