// Trial records and summaries: the stair arrival carried from the coordinator's state (not parsed
// from event text), the line route judged against the track's end, and the `s2d run --json` keys of
// every trial kind.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/trial/coordinator_results.hpp"
#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"
#include "shared/course/course.hpp"

namespace s2d {
namespace {

TEST(TrialSummary, ArrivalRuleAndPeakCountComeFromTheStairState) {
  nav::CoordinatorState cs;
  cs.stair.arrival = nav::ArrivalReason::absolute;
  cs.stair.peak_events_at_arrival = 3;
  trial::TrialRecord r;
  r.kind = TrialKind::stair;
  r.events.push_back({1.0, EventKind::arrival, "rule relative: peak events 7"});  // text is not read any more
  trial::record_coordinator_results(cs, nav::NavParams{}, r);
  const trial::TrialSummary s = trial::summarize(r);
  EXPECT_EQ(s.arrival_rule, "absolute");
  EXPECT_EQ(s.peak_events_at_arrival, 3);
  EXPECT_FALSE(s.watchdog);
  cs.stair.arrival = nav::ArrivalReason::watchdog;
  trial::record_coordinator_results(cs, nav::NavParams{}, r);
  const nlohmann::json j = trial::to_json(trial::summarize(r));
  EXPECT_EQ(j["arrival_rule"], "watchdog");
  EXPECT_EQ(j["watchdog"], true);
}

TEST(TrialSummary, ALineRouteEndingShortOfTheTrackEndFails) {
  const Course c = load_course(default_course_file(), "line");
  ASSERT_TRUE(c.track);
  trial::TrialRecord r;
  r.kind = TrialKind::line;
  r.finished = true;
  r.duration_s = 10.0;
  trial::judge_line_end(c, c.track->point_at(c.track->end_m - 2.0), r);
  EXPECT_FALSE(r.finished);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.failure_mode, "line lost before the track's end");
  EXPECT_LT(r.line_end_progress_m, -trial::line_end_reach_m);
  trial::TrialRecord ok;
  ok.kind = TrialKind::line;
  ok.finished = true;
  trial::judge_line_end(c, c.track->point_at(c.track->end_m - 0.1), ok);
  EXPECT_TRUE(ok.finished);
  EXPECT_FALSE(ok.failed);
}

TEST(TrialSummary, ALineLostEarlyInTheSimulatorIsNoSuccess) {
  // A corner timeout shorter than the first corner takes: the follower stops at the first corner and
  // the coordinator ends the line route there; the track's end was never reached.
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "line", sim::default_robot_file());
  nav::NavParams p =
      nav::load_nav_params(nav::default_params_file(), {}, {"line_follow.corner_timeout_s=0.5"});
  trial::LockstepOptions o;
  o.seed = 1;
  o.max_duration_s = 20.0;
  const trial::TrialRecord rec = trial::run_lockstep_trial(w, p, o, TrialKind::line);
  const trial::TrialSummary s = trial::summarize(rec);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure_mode, "line lost before the track's end");
  EXPECT_TRUE(rec.failed);
}

TEST(TrialSummary, RunJsonCarriesTheKeysOfEveryKind) {
  const std::vector<std::string> common{"trial",      "seed",        "success",
                                        "duration_s", "transitions", "failure_mode"};
  const std::vector<std::string> stair{"truth_outcome", "arrival_t_s",       "arrival_rule",
                                       "min_pitch_deg", "max_nose_down_deg", "four_foot_dwell_s",
                                       "watchdog"};
  const std::vector<std::string> corridor{
      "wall_contact",           "max_penetration_m",          "min_lateral_range_m",
      "exit_heading_error_deg", "peak_heading_deviation_deg", "corridor_time_s"};
  const std::vector<std::string> line{"lost_line_events", "max_recovery_s", "traversal_time_s"};
  const nav::NavParams p = nav::load_nav_params(nav::default_params_file());
  for (const std::string kind : {"stair", "corridor", "line"}) {
    SCOPED_TRACE(kind);
    const trial::SimWorld w = trial::load_sim_world(default_course_file(), kind, sim::default_robot_file());
    trial::LockstepOptions o;
    o.seed = 2;
    o.max_duration_s = 40.0;
    const nlohmann::json j = trial::to_json(trial::summarize(trial::run_lockstep_trial(w, p, o, trial::trial_kind(kind))));
    std::vector<std::string> want = common;
    const auto& extra = kind == "stair" ? stair : kind == "corridor" ? corridor : line;
    want.insert(want.end(), extra.begin(), extra.end());
    for (const auto& k : want) EXPECT_TRUE(j.contains(k)) << k;
  }
}

}  // namespace
}  // namespace s2d
