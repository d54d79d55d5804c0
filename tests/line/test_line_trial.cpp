// The line follower on the simulated Go2, in lockstep, with the shipped course, robot and parameters:
// the line isolation trial (Section 6.2) on ten seeds, and the end-to-end run up to the obstacle. What
// is checked comes from the ground truth and the course geometry: the robot stays on the tape, takes
// every heading change, and reaches the tape's end (the obstacle's straight in the full course).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/nav/nav_params.hpp"
#include "shared/course/course.hpp"

namespace s2d {
namespace {

// How far along the tape the robot got and how far from it it strayed, from the ground truth: the
// nearest tape point in a window ahead of the last (so cutting near a corner never skips a leg).
struct OnTape {
  double progress_m = 0.0;
  double max_off_m = 0.0;  // once on the tape
};

OnTape follow_truth(const Track& t, const std::vector<TruthSample>& truth, std::size_t until) {
  OnTape r;
  r.progress_m = t.project({truth.front().x_m, truth.front().y_m});
  for (std::size_t i = 0; i < std::min(until, truth.size()); ++i) {
    const Vec2 at{truth[i].x_m, truth[i].y_m};
    double best = 1e9, s_best = r.progress_m;
    for (double s = std::max(t.begin_m, r.progress_m - 0.1); s <= r.progress_m + 0.3; s += 0.002) {
      const double d = norm(t.point_at(s) - at);
      if (d < best) {
        best = d;
        s_best = s;
      }
    }
    r.progress_m = s_best;
    if (r.progress_m > t.begin_m + 0.05) r.max_off_m = std::max(r.max_off_m, best);
  }
  return r;
}

int corners_between(const Track& t, double from_m, double to_m) {
  int n = 0;
  for (std::size_t i = 1; i + 1 < t.points_m.size(); ++i)
    n += t.arclength_m[i] > from_m && t.arclength_m[i] < to_m;
  return n;
}

int count_containing(const std::vector<TrialEvent>& events, const std::string& kind, const std::string& text,
                     double before_t_s = 1e9) {
  int n = 0;
  for (const auto& e : events)
    n += to_string(e.kind) == std::string(kind) && e.t_s < before_t_s && e.detail.find(text) != std::string::npos;
  return n;
}

TEST(LineTrial, TheShippedLineCourseIsFollowedToItsEndOnTenSeeds) {
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "line", sim::default_robot_file());
  const nav::NavParams p = nav::load_nav_params(nav::default_params_file());
  const Track& t = *w.sim.course.track;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    trial::LockstepOptions o;
    o.seed = seed;
    const trial::TrialRecord rec = trial::run_lockstep_trial(w, p, o, TrialKind::line);
    EXPECT_TRUE(rec.finished && !rec.failed) << rec.failure_mode;
    ASSERT_FALSE(rec.truth.empty());
    const OnTape on = follow_truth(t, rec.truth, rec.truth.size());
    // It reached the tape's end: the line ends there, and the follower stops ~1 s of walking later.
    EXPECT_GT(on.progress_m, t.end_m - 0.3);
    EXPECT_LT(on.progress_m, t.end_m + 1.0);
    EXPECT_LT(on.max_off_m, 0.12);  // corners taken on the tape, not cut
    // Every heading change was taken as a corner; the only stop was at the tape's end.
    EXPECT_EQ(count_containing(rec.events, "sub_transition", "turn done"), corners_between(t, 0.0, t.end_m));
    ASSERT_EQ(count_containing(rec.events, "info", "timeout"), 1);
    double end_t = 0;
    for (const auto& e : rec.events)
      if (e.kind == EventKind::info) end_t = e.t_s;
    const OnTape at_stop = follow_truth(
        t, rec.truth,
        static_cast<std::size_t>(std::lower_bound(rec.truth.begin(), rec.truth.end(), end_t,
                                                  [](const TruthSample& s, double v) { return s.t_s < v; }) -
                                 rec.truth.begin()));
    EXPECT_GT(at_stop.progress_m, t.end_m - 0.3);
    // Dropouts before the end (the gap, the baffle) all recovered.
    const int lost =
        count_containing(rec.events, "lost_line", "", end_t - p.line_follow.lost_line_timeout_s - 0.2);
    EXPECT_EQ(count_containing(rec.events, "line_recovered", ""), lost);
  }
}

TEST(LineTrial, TheEndToEndRunFollowsTheLineToTheObstacle) {
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "e2e", sim::default_robot_file());
  const nav::NavParams p = nav::load_nav_params(nav::default_params_file());
  const Track& t = *w.sim.course.track;
  ASSERT_FALSE(w.sim.course.obstacles.empty());
  const double obstacle_s = t.project(w.sim.course.obstacles.front().center_m);
  trial::LockstepOptions o;
  o.seed = 1;
  o.max_duration_s = 60.0;
  const trial::TrialRecord rec = trial::run_lockstep_trial(w, p, o, TrialKind::e2e);
  // The line-following part: until the coordinator first leaves LINE_FOLLOW (or the run ends).
  std::size_t until = rec.telemetry.size();
  for (std::size_t i = 0; i < rec.telemetry.size(); ++i)
    if (rec.telemetry[i].upper_state != UpperState::LINE_FOLLOW) {
      until = i;
      break;
    }
  const OnTape on = follow_truth(t, rec.truth, until);
  // The obstacle trigger acts obstacle_trigger_m before the box's face (the front range is measured from
  // the body origin); the follower gets the robot there.
  const Box& box = w.sim.course.obstacles.front();
  EXPECT_GT(on.progress_m, obstacle_s - box.size_x_m / 2 - p.obstacle.obstacle_trigger_m - 0.05);
  EXPECT_LT(on.max_off_m, 0.12);
  const double line_end_t = until < rec.telemetry.size() ? rec.telemetry[until].t_s : 1e9;
  EXPECT_EQ(count_containing(rec.events, "sub_transition", "turn done", line_end_t),
            corners_between(t, 0.0, obstacle_s));
  EXPECT_EQ(count_containing(rec.events, "info", "line follower timeout", line_end_t), 0);
}

}  // namespace
}  // namespace s2d
