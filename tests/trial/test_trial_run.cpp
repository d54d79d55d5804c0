// The one trial runner: its end conditions and finalisation on hand-made samples, the lockstep
// driver on it (a fall, a timeout), and the name tables events are stored and sent with.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/sim/robot_model.hpp"
#include "agent/trial/lockstep.hpp"
#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_run.hpp"
#include "shared/core/error.hpp"
#include "shared/course/course.hpp"

namespace s2d {
namespace {

const TrialEvent* find_end(const std::vector<TrialEvent>& events) {
  const auto it = std::find_if(events.begin(), events.end(),
                               [](const TrialEvent& e) { return e.kind == EventKind::trial_end; });
  return it == events.end() ? nullptr : &*it;
}

struct Collect final : trial::TrialSink {
  void event(const TrialEvent& e) override { events.push_back(e); }
  void telemetry(const TelemetrySample&) override { ++telemetry_n; }
  std::vector<TrialEvent> events;
  int telemetry_n = 0;
};

// Samples with the coordinator never leaving LINE_FOLLOW (no sensor stream yet: it waits).
struct Feed {
  Course course = load_course(default_course_file(), "stair");
  RobotSensors sensors;  // stamps -1: the coordinator holds the robot
  Collect sink;
  trial::TrialRun run{TrialKind::stair, 1, nav::NavParams{}, course, {10.0, 0.5}, &sink};
  // Ticks at 10 Hz until the runner says the trial is over; `fall_at_s` marks the truth fallen from then.
  double until_over(double fall_at_s = 1e9) {
    for (int i = 0; i < 1000; ++i) {
      const double t = i * 0.1;
      run.decide({t, &sensors, nullptr, false});
      TelemetrySample ts;
      ts.t_s = t;
      TruthSample tr;
      tr.t_s = t;
      tr.fall = t >= fall_at_s ? 1 : 0;
      run.sample(ts, tr);
      if (run.over(t)) return t;
    }
    return -1;
  }
};

TEST(TrialRun, AFallEndsTheTrialAfterThePostRollAsFailureFall) {
  Feed f;
  const double end = f.until_over(2.0);
  EXPECT_NEAR(end, 2.5, 1e-9);  // the post-roll after the fall
  const trial::TrialRecord r = f.run.finish(0);
  EXPECT_TRUE(r.failed);
  EXPECT_FALSE(r.finished);
  EXPECT_EQ(r.failure, EventReason::fall);
  EXPECT_EQ(r.failure_mode, "fall");
  EXPECT_NEAR(r.duration_s, 2.0, 1e-9);
  const TrialEvent* e = find_end(r.events);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->reason, EventReason::fall);
  EXPECT_NEAR(e->t_s, 2.0, 1e-9);
  ASSERT_NE(find_end(f.sink.events), nullptr);  // the sink saw it as it happened
  EXPECT_EQ(f.sink.telemetry_n, static_cast<int>(r.telemetry.size()));
}

TEST(TrialRun, TheMaximumDurationEndsTheTrialAsTimeout) {
  Feed f;
  EXPECT_NEAR(f.until_over(), 10.0, 1e-9);
  const trial::TrialRecord r = f.run.finish(0);
  EXPECT_EQ(r.failure, EventReason::timeout);
  EXPECT_EQ(r.failure_mode, "timeout");
  const TrialEvent* e = find_end(r.events);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->reason, EventReason::timeout);
}

TEST(TrialRun, ASupervisorAbortOutranksAFall) {
  Feed f;
  for (int i = 0; i < 5; ++i) {
    const double t = i * 0.1;
    f.run.decide({t, &f.sensors, nullptr, false});
    TruthSample tr;
    tr.t_s = t;
    tr.fall = i >= 3;
    f.run.sample(TelemetrySample{}, tr);
  }
  f.run.abort(0.4, EventReason::estop);
  const trial::TrialRecord r = f.run.finish(0);
  EXPECT_EQ(r.failure, EventReason::estop);
  EXPECT_EQ(r.failure_mode, "estop");
  EXPECT_NEAR(r.duration_s, 0.4, 1e-9);
}

TEST(TrialRun, TheCourseSetsTheSummitTurn) {
  Feed f;
  EXPECT_DOUBLE_EQ(f.run.params().stair.summit_turn_deg, nav::summit_turn_deg(*f.course.platform));
}

// A stair trial that falls in lockstep (continuous climb at 40 Hz, 0.30 m/s, margin 16 deg, seed 1):
// the runner's fall event and failure, as the real-time trial gives them.
TEST(LockstepTrial, AFallIsFailureFallWithATrialEndEvent) {
  trial::TrialOptions o;
  o.kind = TrialKind::stair;
  o.seed = 1;
  o.cadence = "continuous";
  o.rate_hz = 40;
  o.speed_mps = 0.30;
  o.margin_deg = 16;
  const nav::NavParams p = trial::resolve_params(o);
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "stair", sim::default_robot_file());
  trial::LockstepOptions lo;
  lo.seed = 1;
  lo.camera = false;
  lo.max_duration_s = trial::default_max_duration_s(TrialKind::stair);
  const trial::TrialRecord r = trial::run_lockstep_trial(w, p, lo, TrialKind::stair);
  EXPECT_EQ(r.failure, EventReason::fall);
  EXPECT_EQ(r.failure_mode, "fall");
  const TrialEvent* e = find_end(r.events);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->reason, EventReason::fall);
  EXPECT_DOUBLE_EQ(e->t_s, r.duration_s);
}

TEST(TrialKinds, TheOptionsValidateAgainstTheTable) {
  EXPECT_EQ(trial::trial_kind("corridor"), TrialKind::corridor);
  EXPECT_THROW(trial::trial_kind("stairs"), ConfigError);
  EXPECT_EQ(trial::trial_kinds().size(), kTrialKindNames.size());
  EXPECT_DOUBLE_EQ(trial::default_max_duration_s(TrialKind::stair), 90.0);
  EXPECT_FALSE(trial::kind_uses_camera(TrialKind::stair));
  EXPECT_TRUE(trial::kind_uses_camera(TrialKind::e2e));
}

TEST(LockstepTrial, ATimeoutIsFailureTimeoutWithATrialEndEvent) {
  trial::TrialOptions o;
  o.kind = TrialKind::line;
  const nav::NavParams p = trial::resolve_params(o);
  const trial::SimWorld w = trial::load_sim_world(default_course_file(), "line", sim::default_robot_file());
  trial::LockstepOptions lo;
  lo.seed = 2;
  lo.max_duration_s = 2.0;  // as tests/agent_runtime's real-time line trial
  const trial::TrialRecord r = trial::run_lockstep_trial(w, p, lo, TrialKind::line);
  EXPECT_EQ(r.failure, EventReason::timeout);
  EXPECT_EQ(r.failure_mode, "timeout");
  const TrialEvent* e = find_end(r.events);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->reason, EventReason::timeout);
}

template <class E, std::size_t N>
void expect_round_trip(const NameTable<E, N>& table) {
  for (std::size_t i = 0; i < N; ++i) {
    const E e = static_cast<E>(i);
    const auto back = table.parse(table.name(e));
    ASSERT_TRUE(back.has_value()) << table.name(e);
    EXPECT_EQ(*back, e) << table.name(e);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(table.names()[i], table.names()[j]);  // names unique
  }
  EXPECT_FALSE(table.parse("no such name").has_value());
  EXPECT_STREQ(table.name(static_cast<E>(N)), "?");
}

TEST(EventNames, EveryTableRoundTrips) {
  expect_round_trip(kEventKindNames);
  expect_round_trip(kEventReasonNames);
  expect_round_trip(kEventMachineNames);
  expect_round_trip(kUpperStateNames);
  expect_round_trip(kTrialKindNames);
  expect_round_trip(kStairPhaseNames);
  expect_round_trip(kCorridorPhaseNames);
  expect_round_trip(kLineFollowModeNames);
  expect_round_trip(nav::kReacquirePhaseNames);
  expect_round_trip(nav::kArrivalReasonNames);
  expect_round_trip(nav::kStatusNames);
  EXPECT_STREQ(to_string(EventKind::lost_line), "lost_line");
  EXPECT_STREQ(to_string(UpperState::STAIR_TRAVERSAL), "STAIR_TRAVERSAL");
}

// The store and the wire keep (kind name, detail): read back, an upper transition has its states again.
TEST(EventNames, AnUpperTransitionReadBackFromTextHasItsStates) {
  const TrialEvent e = upper_transition(3.5, UpperState::LINE_REACQUIRE, UpperState::EXIT,
                                        EventReason::late_reacquisition, "LINE_REACQUIRE -> EXIT: failed: late");
  const TrialEvent back = event_from_text(e.t_s, to_string(e.kind), e.detail);
  EXPECT_EQ(back.kind, EventKind::transition);
  EXPECT_EQ(back.machine, EventMachine::upper);
  EXPECT_EQ(back.from_state, e.from_state);
  EXPECT_EQ(back.to_state, e.to_state);
  EXPECT_TRUE(is_transition_to(back, UpperState::EXIT));
  EXPECT_EQ(back.detail, e.detail);
  const TrialEvent info = event_from_text(1.0, "info", "A -> EXIT: not a transition");
  EXPECT_EQ(info.machine, EventMachine::none);
  EXPECT_THROW(event_from_text(1.0, "bogus", ""), std::invalid_argument);
}

}  // namespace
}  // namespace s2d
