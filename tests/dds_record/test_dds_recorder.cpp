// The DDS recorder over real Cyclone DDS on loopback, with a real SQLite file and a separate
// publisher process (dds_test_publisher). Domain ids 150, 152-153, 157-158, 170-172 belong to this file.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>

#include "console/dds/dds_recorder.hpp"
#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/dds/dds.hpp"
#include "tests/dds_record/child_process.hpp"
#include "tests/dds_record/test_util.hpp"
#include "tests/dds_record/trial_script.hpp"

using namespace s2d;
using namespace std::chrono_literals;
using console::DdsRecorder;
using console::DdsRecorderOptions;
using console::DdsRecorderStats;
using console::TrialRecording;
using test::ChildProcess;

namespace {

std::vector<std::string> publisher(int domain, const std::string& mode, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{S2D_TEST_PUBLISHER, "--domain", std::to_string(domain), "--mode", mode};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

DdsRecorderOptions recorder_options(const std::string& db) {
  DdsRecorderOptions o;
  o.db_path = db;
  o.agent_silence_s = 1.0;
  o.max_roi_bytes = test::kHostileRoiLimitBytes;
  return o;
}

// The publisher is ready and every recorder reader has matched it: "go".
void start_publishing(ChildProcess& pub, const DdsRecorder& rec) {
  ASSERT_TRUE(pub.wait_for_line("ready", 20s)) << pub.output_so_far();
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto s = rec.stats();
        return s.telemetry_writers > 0 && s.event_writers > 0 && s.roi_writers > 0 && s.truth_writers > 0;
      },
      20s));
  pub.write_line("go");
}

bool same_float(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

void expect_telemetry_equal(const TelemetrySample& got, const TelemetrySample& want) {
  EXPECT_DOUBLE_EQ(got.t_s, want.t_s);
  EXPECT_EQ(got.upper_state, want.upper_state);
  EXPECT_EQ(got.sub_state, want.sub_state);
  EXPECT_EQ(got.imu_pitch_deg, want.imu_pitch_deg);
  EXPECT_EQ(got.imu_roll_deg, want.imu_roll_deg);
  EXPECT_EQ(got.imu_yaw_deg, want.imu_yaw_deg);
  EXPECT_EQ(got.gyro_x_rps, want.gyro_x_rps);
  EXPECT_EQ(got.gyro_y_rps, want.gyro_y_rps);
  EXPECT_EQ(got.gyro_z_rps, want.gyro_z_rps);
  EXPECT_EQ(got.foot_force, want.foot_force);
  EXPECT_EQ(got.range_front_m, want.range_front_m);
  EXPECT_EQ(got.range_left_m, want.range_left_m);
  EXPECT_EQ(got.range_right_m, want.range_right_m);
  EXPECT_EQ(got.odom_x_m, want.odom_x_m);
  EXPECT_EQ(got.odom_y_m, want.odom_y_m);
  EXPECT_EQ(got.cmd_vx_mps, want.cmd_vx_mps);
  EXPECT_TRUE(same_float(got.cmd_vy_mps, want.cmd_vy_mps));
  EXPECT_EQ(got.cmd_vyaw_rps, want.cmd_vyaw_rps);
  EXPECT_EQ(got.loop_period_s, want.loop_period_s);
  EXPECT_EQ(got.line_offset_m, want.line_offset_m);
  EXPECT_EQ(got.line_slope, want.line_slope);
  EXPECT_EQ(got.line_valid, want.line_valid);
  EXPECT_EQ(got.stair_min_pitch_deg, want.stair_min_pitch_deg);
  EXPECT_EQ(got.stair_margin_deg, want.stair_margin_deg);
  EXPECT_EQ(got.stair_peak_events, want.stair_peak_events);
}

int iteration_of(double t_s) {
  return static_cast<int>(std::lround(t_s / test::kDt));
}

}  // namespace

TEST(DdsRecorder, RecordsAWholeTrialFromAnotherProcess) {
  constexpr int kDomain = 150;
  constexpr int kIterations = 400;
  const std::string db = test::fresh_db_path("whole_trial");
  dds::Participant pp(kDomain);
  DdsRecorder rec(pp, recorder_options(db));
  ChildProcess pub(
      publisher(kDomain, "trial", {"--iterations", std::to_string(kIterations), "--uid", "777"}));
  start_publishing(pub, rec);
  ASSERT_TRUE(pub.wait_for_line("done", 30s)) << pub.output_so_far();
  ASSERT_EQ(pub.wait(10s), 0);
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();

  const auto trials = rec.trials();
  ASSERT_EQ(trials.size(), 1u);
  const auto& tr = trials[0];
  EXPECT_EQ(tr.trial_uid, 777u);
  EXPECT_EQ(tr.status, db::TrialStatus::finished);
  EXPECT_EQ(tr.telemetry_seq_gaps, 0);
  EXPECT_EQ(tr.end_summary_json, test::kSummaryJson);
  const auto stats = rec.stats();
  EXPECT_EQ(stats.hostile.total(), 0);
  EXPECT_EQ(stats.events_without_trial, 1);  // the publisher's "info" about no trial
  EXPECT_EQ(stats.telemetry_latency.count, kIterations);

  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto info = store.trial(tr.trial_id);
  EXPECT_EQ(info.status, db::TrialStatus::finished);
  EXPECT_EQ(info.kind, "stair");
  EXPECT_EQ(info.seed, 7);
  EXPECT_EQ(info.config_json, test::trial_config_json(7));
  EXPECT_EQ(info.origin, db::TrialOrigin::simulation);  // a truth publisher was present
  EXPECT_EQ(info.rows.telemetry, kIterations);
  EXPECT_EQ(info.dropped.telemetry, 0);
  EXPECT_EQ(info.rejected.telemetry, 0);

  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(tel.size(), static_cast<std::size_t>(kIterations));
  std::vector<TelemetrySample> want;
  for (int i = 0; i < kIterations; ++i) {
    want.push_back(test::expected_telemetry(i));
    expect_telemetry_equal(tel[static_cast<std::size_t>(i)], want.back());
  }

  const auto truth = store.truth(tr.trial_id);
  ASSERT_EQ(truth.size(), static_cast<std::size_t>(kIterations / test::kTruthEvery));
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const auto g = test::expected_truth(static_cast<int>(k) * test::kTruthEvery);
    // Aligned through the telemetry's stamps: within a few ms of the iteration it was published with.
    EXPECT_NEAR(truth[k].t_s, g.t_s, 0.02) << k;
    EXPECT_EQ(truth[k].x_m, g.x_m);
    EXPECT_EQ(truth[k].yaw_deg, g.yaw_deg);
    EXPECT_EQ(truth[k].foot_level, g.foot_level);
    EXPECT_EQ(truth[k].on_top, g.on_top);
    EXPECT_EQ(truth[k].far_edge_m, g.far_edge_m);
  }

  const auto frames = store.frames(tr.trial_id);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kIterations / test::kFrameEvery));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto f = test::expected_frame(static_cast<int>(k));
    EXPECT_DOUBLE_EQ(frames[k].t_s, f.t_s);
    EXPECT_EQ(frames[k].width, f.width);
    EXPECT_EQ(frames[k].height, f.height);
    EXPECT_EQ(frames[k].encoding, f.encoding);
    EXPECT_EQ(frames[k].data, f.data);
  }

  const auto events = store.events(tr.trial_id);
  std::vector<std::string> kinds;
  for (const auto& e : events) kinds.push_back(to_string(e.kind));
  EXPECT_EQ(kinds, (std::vector<std::string>{"started", "transition", "sub_transition", "finished"}));
  EXPECT_NE(events.back().detail.find(test::kSummaryJson), std::string::npos);

  // The recorded trace labels exactly as the trace that was sent.
  const auto from_store = stair_trace_label(tel);
  const auto from_script = stair_trace_label(want);
  ASSERT_TRUE(from_script.stair_seen);
  EXPECT_EQ(from_store.stair_seen, from_script.stair_seen);
  EXPECT_EQ(from_store.arrival_t_s, from_script.arrival_t_s);
  EXPECT_EQ(from_store.max_nose_down_deg, from_script.max_nose_down_deg);
  EXPECT_EQ(from_store.four_foot_dwell_s, from_script.four_foot_dwell_s);
  EXPECT_EQ(from_store.overshoot, from_script.overshoot);
  EXPECT_TRUE(db::check_store(db).ok());
}

TEST(DdsRecorder, AgentKilledMidTrialLeavesAnInterruptedReadableTrial) {
  constexpr int kDomain = 157;
  const std::string db = test::fresh_db_path("killed");
  dds::Participant pp(kDomain);
  DdsRecorder rec(pp, recorder_options(db));
  ChildProcess pub(publisher(kDomain, "hang", {"--uid", "31337"}));
  start_publishing(pub, rec);
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto t = rec.trials();
        return !t.empty() && t[0].committed.telemetry >= 150;
      },
      20s));
  pub.kill(SIGKILL);
  ASSERT_TRUE(pub.wait(5s).has_value());
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s))
      << "open " << rec.stats().open_trials << ", taken " << rec.stats().taken.telemetry << ", received "
      << rec.trials().at(0).received.telemetry << ", error " << rec.stats().last_error;
  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.status, db::TrialStatus::interrupted);
  EXPECT_NE(tr.note.find("interrupted"), std::string::npos) << tr.note;
  rec.stop();

  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto info = store.trial(tr.trial_id);
  EXPECT_EQ(info.status, db::TrialStatus::interrupted);
  EXPECT_FALSE(info.end_utc_ns.has_value());
  EXPECT_EQ(info.rows.telemetry, tr.received.telemetry);  // everything that arrived is in the file
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(static_cast<std::int64_t>(tel.size()), tr.received.telemetry);
  ASSERT_GE(tel.size(), 150u);
  for (const auto& s : tel) expect_telemetry_equal(s, test::expected_telemetry(iteration_of(s.t_s)));
  EXPECT_EQ(store.events(tr.trial_id).front().kind, EventKind::started);
  EXPECT_TRUE(db::check_store(db).ok());
}

TEST(DdsRecorder, HostileSamplesAreCountedAndNeverStored) {
  constexpr int kDomain = 152;
  const std::string db = test::fresh_db_path("hostile");
  dds::Participant pp(kDomain);
  DdsRecorder rec(pp, recorder_options(db));
  ChildProcess pub(publisher(kDomain, "hostile", {"--uid", "99"}));
  start_publishing(pub, rec);
  ASSERT_TRUE(pub.wait_for_line("done", 30s)) << pub.output_so_far();
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();
  const auto s = rec.stats();
  using namespace test;
  EXPECT_EQ(s.hostile.non_finite_time,
            kHostileNanTime + kHostileZeroStamp + kHostileEventNanTime + kHostileTruthNanTime);
  EXPECT_EQ(s.hostile.out_of_order, kHostileOutOfOrder);
  EXPECT_EQ(s.hostile.unknown_trial, kHostileUnknownTrial);
  EXPECT_EQ(s.hostile.oversized_image, kHostileOversized);
  EXPECT_EQ(s.hostile.malformed_image, kHostileMalformed);
  EXPECT_EQ(s.hostile.invalid_field, kHostileInvalidField);
  EXPECT_EQ(s.hostile.bad_start, 0);

  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.status, db::TrialStatus::finished);
  EXPECT_EQ(tr.telemetry_late, 1);  // the swapped pair: recorded, not hostile
  EXPECT_EQ(tr.telemetry_seq_gaps, 0);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(tel.size(),
            static_cast<std::size_t>(kHostileValidBefore + kHostileAbsurdValues + kHostileValidAfter));
  for (std::size_t k = 1; k < tel.size(); ++k) EXPECT_LT(tel[k - 1].t_s, tel[k].t_s);
  int absurd = 0;
  for (const auto& t : tel) absurd += std::isnan(t.imu_pitch_deg) ? 1 : 0;
  EXPECT_EQ(absurd, kHostileAbsurdValues);  // valid times, absurd values: stored as they came
  for (const auto& f : store.frames(tr.trial_id)) {
    EXPECT_LE(f.data.size(), kHostileRoiLimitBytes);
    EXPECT_EQ(f.encoding, "jpeg");
  }
  for (const auto& e : store.events(tr.trial_id)) EXPECT_TRUE(std::isfinite(e.t_s));
  EXPECT_TRUE(db::check_store(db).ok());
}

TEST(DdsRecorder, TrialAlreadyOverBeforeRecordingStartsIsNotRecordedAgain) {
  constexpr int kDomain = 153;
  const std::string db = test::fresh_db_path("history");
  // The publisher runs a short trial with nobody listening, then stays up: its events stay in the
  // transient-local history a late recorder receives.
  ChildProcess pub(publisher(kDomain, "trial", {"--iterations", "20", "--no-match", "--linger-s", "8"}));
  ASSERT_TRUE(pub.wait_for_line("ready", 20s));
  pub.write_line("go");
  ASSERT_TRUE(pub.wait_for_line("done", 20s));
  std::this_thread::sleep_for(2100ms);  // the started event is now older than the history slack
  dds::Participant pp(kDomain);
  DdsRecorder rec(pp, recorder_options(db));
  // How many of the three events a late reader gets depends on the writer's durability-service depth
  // (Cyclone keeps the last 1 by default); at least the end arrives.
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().taken.events >= 1; }, 10s));
  ASSERT_TRUE(pub.running());
  std::this_thread::sleep_for(300ms);
  rec.stop();
  EXPECT_TRUE(rec.trials().empty());
  EXPECT_EQ(rec.stats().hostile.total(), 0);
}

TEST(DdsRecorder, RecorderStartedMidTrialRecordsTheRestAndItsInterruption) {
  constexpr int kDomain = 158;
  const std::string db = test::fresh_db_path("joined");
  ChildProcess pub(publisher(kDomain, "hang", {"--uid", "5150", "--no-match", "--status"}));
  ASSERT_TRUE(pub.wait_for_line("ready", 20s));
  pub.write_line("go");
  std::this_thread::sleep_for(
      2500ms);  // past the sub_transition at 1 s: `started` is no longer the last event
  dds::Participant pp(kDomain);
  DdsRecorder rec(pp, recorder_options(db));
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto t = rec.trials();
        return !t.empty() && t[0].committed.telemetry >= 100;
      },
      20s))
      << "status " << rec.stats().status_taken << ", unknown " << rec.stats().hostile.unknown_trial
      << ", bad start " << rec.stats().hostile.bad_start << " " << rec.stats().last_error;
  pub.kill(SIGKILL);
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();
  const auto tr = rec.trials().at(0);
  EXPECT_EQ(tr.trial_uid, 5150u);
  EXPECT_EQ(tr.kind, "stair");
  EXPECT_EQ(tr.status, db::TrialStatus::interrupted);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_GE(tel.size(), 100u);
  EXPECT_GT(tel.front().t_s, 2.0);  // what came before recording began is not invented
  for (const auto& s : tel) expect_telemetry_equal(s, test::expected_telemetry(iteration_of(s.t_s)));
  EXPECT_TRUE(db::check_store(db).ok());
}

// One trial from the publisher's "early" mode: its first `early` iterations go out before `started`
// (which waits `start_delay_ms` more); the recorder is stopped once the trial has closed.
struct EarlyRun {
  DdsRecorderStats stats;
  TrialRecording trial;
};
void record_early(int domain, const DdsRecorderOptions& o, int iterations, int early, int start_delay_ms,
                  EarlyRun* out) {
  dds::Participant pp(domain);
  DdsRecorder rec(pp, o);
  std::vector<std::string> args{"--iterations", std::to_string(iterations), "--early", std::to_string(early)};
  if (start_delay_ms > 0) args.insert(args.end(), {"--start-delay-ms", std::to_string(start_delay_ms)});
  ChildProcess pub(publisher(domain, "early", args));
  ASSERT_NO_FATAL_FAILURE(start_publishing(pub, rec));
  ASSERT_TRUE(pub.wait_for_line("done", 30s)) << pub.output_so_far();
  ASSERT_TRUE(test::wait_until([&] { return rec.stats().closed_trials == 1; }, 10s));
  rec.stop();
  out->stats = rec.stats();
  out->trial = rec.trials().at(0);
}

// Stream samples that come before their trial's `started` (reliable events, best-effort streams: the
// order between topics is not guaranteed) are held and replayed into the trial, not counted as hostile.
TEST(DdsRecorder, SamplesBeforeTheirStartedAreHeldAndReplayedInOrder) {
  constexpr int kDomain = 170;
  constexpr int kIterations = 200;
  constexpr int kEarly = 30;  // iterations 0..29 (telemetry, truth, frames 0..2) before `started`
  const std::string db = test::fresh_db_path("early");
  EarlyRun run;
  ASSERT_NO_FATAL_FAILURE(record_early(kDomain, recorder_options(db), kIterations, kEarly, 0, &run));
  const auto& s = run.stats;
  constexpr int kEarlyFrames = (kEarly + test::kFrameEvery - 1) / test::kFrameEvery;
  // Everything sent before `started` was taken before it; samples taken after it but before the
  // trial opened in the store are held too.
  EXPECT_GE(s.held_replayed, kEarly + kEarlyFrames);
  EXPECT_EQ(s.held_overflow, 0);
  EXPECT_EQ(s.hostile.total(), 0);
  EXPECT_EQ(s.hostile.unknown_trial, 0);
  const auto& tr = run.trial;
  EXPECT_EQ(tr.status, db::TrialStatus::finished);
  EXPECT_EQ(tr.received.telemetry, kIterations);
  EXPECT_EQ(tr.telemetry_seq_gaps, 0);
  EXPECT_EQ(tr.telemetry_late, 0);  // replayed in the order taken
  EXPECT_EQ(tr.frame_seq_gaps, 0);

  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(tel.size(), static_cast<std::size_t>(kIterations));
  for (int i = 0; i < kIterations; ++i)
    expect_telemetry_equal(tel[static_cast<std::size_t>(i)], test::expected_telemetry(i));
  const auto frames = store.frames(tr.trial_id);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kIterations / test::kFrameEvery));
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(frames[k].data, test::expected_frame(k).data);
  // Truth (no trial id) taken while no trial was open is held as well.
  EXPECT_EQ(store.truth(tr.trial_id).size(), static_cast<std::size_t>(kIterations / test::kTruthEvery));
  std::vector<std::string> kinds;
  for (const auto& e : store.events(tr.trial_id)) kinds.push_back(to_string(e.kind));
  EXPECT_EQ(kinds, (std::vector<std::string>{"started", "transition", "finished"}));
  EXPECT_TRUE(db::check_store(db).ok());
}

// A `started` that comes after the hold has aged out: the held samples count as an unknown trial
// and the trial records from the first sample after it, the loss visible as seq gaps.
TEST(DdsRecorder, SamplesHeldLongerThanTheHoldCountAsUnknownTrial) {
  constexpr int kDomain = 171;
  constexpr int kIterations = 200;
  constexpr int kEarly = 30;
  const std::string db = test::fresh_db_path("early_aged");
  auto o = recorder_options(db);
  o.hold_s = 0.5;  // judged when the `started` is taken, 1.5 s after the early samples
  EarlyRun run;
  ASSERT_NO_FATAL_FAILURE(record_early(kDomain, o, kIterations, kEarly, 1500, &run));
  const auto& s = run.stats;
  constexpr int kEarlyFrames = (kEarly + test::kFrameEvery - 1) / test::kFrameEvery;
  constexpr int kEarlyTruth = (kEarly + test::kTruthEvery - 1) / test::kTruthEvery;
  EXPECT_EQ(s.hostile.unknown_trial, kEarly + kEarlyFrames);
  EXPECT_EQ(s.hostile.total(), s.hostile.unknown_trial);
  EXPECT_EQ(s.held_overflow, 0);
  EXPECT_GE(s.truth_outside_trial, kEarlyTruth);
  const auto& tr = run.trial;
  EXPECT_EQ(tr.status, db::TrialStatus::finished);
  EXPECT_EQ(tr.received.telemetry, kIterations - kEarly);
  EXPECT_EQ(tr.telemetry_seq_gaps, kEarly);
  EXPECT_EQ(tr.frame_seq_gaps, kEarlyFrames);
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(tel.size(), static_cast<std::size_t>(kIterations - kEarly));
  for (std::size_t k = 0; k < tel.size(); ++k)
    expect_telemetry_equal(tel[k], test::expected_telemetry(kEarly + static_cast<int>(k)));
  EXPECT_TRUE(db::check_store(db).ok());
}

// The hold is bounded in count: beyond it samples are dropped and counted apart (not hostile).
TEST(DdsRecorder, SamplesBeyondTheHoldBoundAreCountedAsOverflow) {
  constexpr int kDomain = 172;
  constexpr int kIterations = 200;
  constexpr int kEarly = 30;
  constexpr int kHeld = 10;  // telemetry 0..8 and frame 0, in the order they came
  const std::string db = test::fresh_db_path("early_overflow");
  auto o = recorder_options(db);
  o.max_held_per_trial = kHeld;
  EarlyRun run;
  ASSERT_NO_FATAL_FAILURE(record_early(kDomain, o, kIterations, kEarly, 0, &run));
  const auto& s = run.stats;
  constexpr int kEarlyFrames = (kEarly + test::kFrameEvery - 1) / test::kFrameEvery;
  EXPECT_EQ(s.held_replayed, kHeld);
  EXPECT_GE(s.held_overflow, kEarly + kEarlyFrames - kHeld);
  EXPECT_EQ(s.hostile.total(), 0);
  const auto& tr = run.trial;
  EXPECT_EQ(tr.telemetry_seq_gaps + tr.received.telemetry, kIterations);
  EXPECT_LE(tr.received.telemetry, kIterations - (kEarly - (kHeld - 1)));
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto tel = store.telemetry(tr.trial_id);
  ASSERT_EQ(static_cast<std::int64_t>(tel.size()), tr.received.telemetry);
  for (int i = 0; i < kHeld - 1; ++i)
    expect_telemetry_equal(tel[static_cast<std::size_t>(i)], test::expected_telemetry(i));
  EXPECT_TRUE(db::check_store(db).ok());
}
