// The recorder: every stream stored exactly, batched commits (on a full batch and on the interval),
// bounded queues whose drops are counted and stored with the trial, refused rows counted, statuses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "db/recording/recorder.hpp"
#include "db/recording/recorder_queues.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

// Polls `done` until it holds or a generous deadline passes (the machine may be busy; no timing claim).
template <class F>
bool eventually(F done) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

std::int64_t store_rows(const std::string& db, std::int64_t trial) {
  return static_cast<std::int64_t>(
      TrialStore::open(db, TrialStore::Access::read_only).telemetry(trial).size());
}

RoiFrame png_frame(double t) {
  RoiFrame f;
  f.t_s = t;
  f.width = 160;
  f.height = 40;
  f.encoding = "png";
  f.data = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3, static_cast<std::uint8_t>(t * 10)};
  return f;
}

TEST(Recorder, StoresEveryStreamExactly) {
  test::ScratchDir dir;
  const std::string db = dir.file("t.db");
  std::int64_t id = 0;
  {
    Recorder rec(db, test::stair_spec());
    id = rec.trial_id();
    for (int i = 0; i < 2500; ++i) {
      ASSERT_TRUE(rec.record(test::make_telemetry(i)));
      ASSERT_TRUE(rec.record(test::make_truth(i)));
      if (i % 500 == 0) {
        ASSERT_TRUE(rec.record(TrialEvent{i * 0.002, EventKind::transition, "A -> B, \"quoted\"\nline 2"}));
      }
      if (i % 1000 == 0) {
        ASSERT_TRUE(rec.record(png_frame(i * 0.002)));
      }
    }
    auto p = rec.finish();
    EXPECT_EQ(p.committed.telemetry, 2500);
    EXPECT_EQ(p.committed.truth, 2500);
    EXPECT_EQ(p.committed.events, 5);
    EXPECT_EQ(p.committed.frames, 3);
    EXPECT_EQ(p.dropped.telemetry, 0);
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  const TrialInfo t = store.trial(id);
  EXPECT_EQ(t.status, TrialStatus::finished);
  ASSERT_TRUE(t.end_utc_ns.has_value());
  EXPECT_GE(*t.end_utc_ns, t.start_utc_ns);
  EXPECT_EQ(t.kind, "stair");
  EXPECT_EQ(t.seed, 42);
  EXPECT_EQ(t.config_json, test::stair_spec().config_json);
  EXPECT_EQ(t.rows.telemetry, 2500);
  EXPECT_EQ(t.rows.truth, 2500);
  auto tel = store.telemetry(id);
  auto tru = store.truth(id);
  ASSERT_EQ(tel.size(), 2500u);
  ASSERT_EQ(tru.size(), 2500u);
  for (int i = 0; i < 2500; ++i) {
    test::expect_same(tel[static_cast<std::size_t>(i)], test::make_telemetry(i));
    test::expect_same(tru[static_cast<std::size_t>(i)], test::make_truth(i));
  }
  auto ev = store.events(id);
  ASSERT_EQ(ev.size(), 5u);
  EXPECT_EQ(ev[1].t_s, 1.0);
  EXPECT_EQ(ev[1].detail, "A -> B, \"quoted\"\nline 2");
  auto frames = store.frames(id);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].data, png_frame(4.0).data);
  EXPECT_EQ(frames[2].width, 160);
}

TEST(Recorder, FullQueueDropsAreCountedAndStoredWithTheTrial) {
  test::ScratchDir dir;
  RecorderOptions opt;
  opt.telemetry_capacity = 16;
  opt.batch_rows = 1000;         // never reached
  opt.commit_interval_s = 3600;  // never elapses during the test: the queue cannot drain
  Recorder rec(dir.file("t.db"), test::stair_spec(), opt);
  int accepted = 0;
  for (int i = 0; i < 1000; ++i) accepted += rec.record(test::make_telemetry(i)) ? 1 : 0;
  EXPECT_EQ(accepted, 16);
  auto p = rec.finish();
  EXPECT_EQ(p.committed.telemetry, 16);
  EXPECT_EQ(p.dropped.telemetry, 984);
  auto store = TrialStore::open(dir.file("t.db"), TrialStore::Access::read_only);
  EXPECT_EQ(store.trial(rec.trial_id()).dropped.telemetry, 984);
  EXPECT_EQ(store.trial(rec.trial_id()).dropped.truth, 0);
  EXPECT_EQ(store.telemetry(rec.trial_id()).size(), 16u);
}

TEST(Recorder, CommitsWhenABatchFills) {
  test::ScratchDir dir;
  RecorderOptions opt;
  opt.batch_rows = 50;
  opt.commit_interval_s = 3600;  // only full batches (and finish) can commit
  Recorder rec(dir.file("t.db"), test::stair_spec(), opt);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(rec.record(test::make_telemetry(i)));
  ASSERT_TRUE(eventually([&] { return rec.progress().committed.telemetry == 50; }));
  for (int i = 50; i < 100; ++i) ASSERT_TRUE(rec.record(test::make_telemetry(i)));
  ASSERT_TRUE(eventually([&] { return rec.progress().committed.telemetry == 100; }));
  EXPECT_EQ(rec.progress().commits, 2);
  for (int i = 100; i < 120; ++i) ASSERT_TRUE(rec.record(test::make_telemetry(i)));  // less than a batch
  auto p = rec.finish();
  EXPECT_EQ(p.committed.telemetry, 120);
  EXPECT_EQ(p.commits, 3);
}

TEST(Recorder, CommitsOnTheIntervalAndIsReadableWhileRecording) {
  test::ScratchDir dir;
  RecorderOptions opt;
  opt.batch_rows = 1'000'000;  // never fills
  opt.commit_interval_s = 0.05;
  Recorder rec(dir.file("t.db"), test::stair_spec(), opt);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(rec.record(test::make_telemetry(i)));
  ASSERT_TRUE(eventually([&] { return rec.progress().committed.telemetry == 10; }));
  // Another connection sees the committed rows while the trial is still running.
  auto reader = TrialStore::open(dir.file("t.db"), TrialStore::Access::read_only);
  EXPECT_EQ(reader.telemetry(rec.trial_id()).size(), 10u);
  EXPECT_EQ(reader.trial(rec.trial_id()).status, TrialStatus::running);
  EXPECT_EQ(reader.trial(rec.trial_id()).rows.telemetry, 10);
  // Opening for writing does not mistake a live recording for an interrupted one.
  auto editor = TrialStore::open(dir.file("t.db"), TrialStore::Access::read_write);
  EXPECT_TRUE(editor.marked_interrupted().empty());
  EXPECT_EQ(editor.trial(rec.trial_id()).status, TrialStatus::running);
  editor.add_label(rec.trial_id(), "operator", "", "safe", "while recording");
  rec.finish();
  EXPECT_EQ(reader.trial(rec.trial_id()).status, TrialStatus::finished);
}

TEST(Recorder, RefusedRowsAreCountedNotFatal) {
  test::ScratchDir dir;
  Recorder rec(dir.file("t.db"), test::stair_spec());
  TelemetrySample s = test::make_telemetry(0);
  for (double t : {0.0, 0.5, 0.5, std::nan(""), 1.0}) {
    s.t_s = t;
    rec.record(s);
  }
  auto p = rec.finish();
  EXPECT_EQ(p.committed.telemetry, 3);
  EXPECT_EQ(p.rejected.telemetry, 2);
  auto store = TrialStore::open(dir.file("t.db"), TrialStore::Access::read_only);
  EXPECT_EQ(store.trial(rec.trial_id()).rejected.telemetry, 2);
  EXPECT_EQ(store.telemetry(rec.trial_id()).size(), 3u);
}

// The recorder inserts 64 rows per statement, then 8 (INSERT OR IGNORE), then one by one; in each
// exactly the rows the store refuses are missing and counted.
TEST(Recorder, MultiRowInsertsRefuseExactlyTheBadRows) {
  test::ScratchDir dir;
  auto store = TrialStore::open(dir.file("t.db"), TrialStore::Access::create);
  const sql::Connection& c = store.impl().conn;
  std::int64_t trial = 0;
  {
    sql::Transaction tx(c);
    trial = rows::insert_trial(c, test::stair_spec(), 0, nullptr);
    tx.commit();
  }
  constexpr std::size_t k = rows::TelemetryInsert::kRowsPerStatement;
  constexpr std::size_t small = rows::TelemetryInsert::kRowsPerSmallStatement;
  const std::size_t n = 3 * k + 2 * small + 3;  // three 64-row statements, two 8-row ones, 3 single
  const std::size_t tail = 3 * k + 2 * small;
  std::vector<TelemetrySample> in;
  for (std::size_t i = 0; i < n; ++i) in.push_back(test::make_telemetry(static_cast<int>(i)));
  in[k + 6].t_s = in[10].t_s;                              // duplicate key, second statement
  in[k + 36].t_s = std::nan("");                           // no time (NOT NULL), second statement
  in[2 * k + 2].upper_state = static_cast<UpperState>(9);  // CHECK upper_state BETWEEN 0 AND 6
  in[3 * k + small + 1].t_s = in[3 * k].t_s;               // duplicate key, second 8-row statement
  in[tail + 1].t_s = in[5].t_s;                            // duplicate key, single-row tail
  const std::set<std::size_t> bad = {k + 6, k + 36, 2 * k + 2, 3 * k + small + 1, tail + 1};
  {
    sql::Transaction tx(c);
    auto insert = rows::telemetry_insert(c);
    EXPECT_EQ(insert.insert_all(trial, in), bad.size());
    tx.commit();
  }
  std::vector<TelemetrySample> expected;
  for (std::size_t i = 0; i < n; ++i)
    if (!bad.count(i)) expected.push_back(in[i]);
  const auto stored = store.telemetry(trial);
  ASSERT_EQ(stored.size(), expected.size());
  for (std::size_t i = 0; i < stored.size(); ++i) test::expect_same(stored[i], expected[i]);
}

// A backlog that outgrew the commit interval (the producer flooded a busy writer) is committed in
// several transactions, not one as long as the backlog: the window a crash can lose stays bounded.
TEST(Recorder, ABacklogIsCommittedInSeveralTransactions) {
  test::ScratchDir dir;
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  std::vector<std::int64_t> committed;  // telemetry rows committed, after each commit
  RecorderOptions opt;
  opt.batch_rows = 1'000'000;    // never fills
  opt.commit_interval_s = 1e-6;  // every look at the clock finds the interval over
  opt.on_commit = [&](const RecorderProgress& p) {
    std::unique_lock lock(m);
    committed.push_back(p.committed.telemetry);
    if (committed.size() == 1) cv.wait(lock, [&] { return release; });  // hold the writer: a backlog builds
  };
  Recorder rec(dir.file("t.db"), test::stair_spec(), opt);
  ASSERT_TRUE(rec.record(test::make_telemetry(0)));
  ASSERT_TRUE(eventually([&] {
    std::lock_guard lock(m);
    return !committed.empty();
  }));
  const int backlog = 5000;
  for (int i = 1; i <= backlog; ++i) ASSERT_TRUE(rec.record(test::make_telemetry(i)));
  {
    std::lock_guard lock(m);
    release = true;
  }
  cv.notify_all();
  auto p = rec.finish();
  EXPECT_EQ(p.committed.telemetry, backlog + 1);
  std::lock_guard lock(m);
  ASSERT_EQ(committed.front(), 1);
  EXPECT_GE(committed.size(), 1u + backlog / kRowsBetweenClockChecks);
  for (std::size_t i = 1; i < committed.size(); ++i)
    EXPECT_LE(committed[i] - committed[i - 1], static_cast<std::int64_t>(kRowsBetweenClockChecks));
  EXPECT_EQ(store_rows(dir.file("t.db"), rec.trial_id()), backlog + 1);
}

TEST(Recorder, EndStatusesAndCampaignCell) {
  test::ScratchDir dir;
  const std::string db = dir.file("t.db");
  TrialStore::open(db, TrialStore::Access::create).create_campaign("abl", "ablation");
  std::int64_t aborted = 0, dropped_without_finish = 0;
  {
    Recorder rec(db, test::stair_spec("abl", "rate_hz=20,cadence=settle"));
    aborted = rec.trial_id();
    rec.finish(TrialStatus::aborted, "operator stop");
    EXPECT_THROW(rec.finish(), StoreError);
    EXPECT_FALSE(rec.record(test::make_telemetry(0)));
  }
  {
    Recorder rec(db, test::stair_spec());
    dropped_without_finish = rec.trial_id();
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  EXPECT_EQ(store.trial(aborted).status, TrialStatus::aborted);
  EXPECT_EQ(store.trial(aborted).status_note, "operator stop");
  EXPECT_EQ(store.trial(aborted).campaign, "abl");
  EXPECT_EQ(store.trial(aborted).cell_key, "rate_hz=20,cadence=settle");
  EXPECT_EQ(store.trial(dropped_without_finish).status, TrialStatus::aborted);
  EXPECT_THAT(store.trial(dropped_without_finish).status_note, HasSubstr("before finish"));
}

TEST(Recorder, BadSpecIsRefusedWithTheValue) {
  test::ScratchDir dir;
  TrialSpec spec = test::stair_spec();
  spec.kind = "stairs";
  try {
    Recorder rec(dir.file("t.db"), spec);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'stairs'"));
  }
  spec = test::stair_spec("no-such-campaign", "cell");
  EXPECT_THROW(Recorder(dir.file("t.db"), spec), ConfigError);
  spec = test::stair_spec();
  spec.config_json = "{not json";
  EXPECT_THROW(Recorder(dir.file("t.db"), spec), ConfigError);
}

}  // namespace
}  // namespace s2d::db
