// Typed column chunks (schema v4): written by the recorder's last commit, by an import, when a dead
// recording is marked interrupted and by the migration; read back bit for bit equal to the rows;
// a damaged chunk makes `check` fail.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/schema/schema.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

// Every column's value has the same bits (the descriptors widen each field exactly to a double).
template <class Sample>
void expect_bits_equal(const std::vector<Sample>& a, const std::vector<Sample>& b,
                       std::span<const TraceColumn<Sample>> cols) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const auto& c : cols) {
      const double x = c.get(a[i]), y = c.get(b[i]);
      ASSERT_EQ(std::memcmp(&x, &y, sizeof x), 0) << c.name << " row " << i << ": " << x << " vs " << y;
    }
  }
}

std::vector<TelemetrySample> rows_of(const std::string& f, std::int64_t id) {
  sql::Connection c(f, sql::OpenMode::read_only);
  return rows::read_telemetry(c, id, -rows::kAllTime, rows::kAllTime);
}
std::vector<TruthSample> truth_rows_of(const std::string& f, std::int64_t id) {
  sql::Connection c(f, sql::OpenMode::read_only);
  return rows::read_truth(c, id, -rows::kAllTime, rows::kAllTime);
}

// 10,000 rows: two full chunks and a partial one; some values missing (NaN).
std::int64_t record_trial(const std::string& f, int n = 10000) {
  Recorder rec(f, test::stair_spec());
  for (int i = 0; i < n; ++i) {
    TelemetrySample s = test::make_telemetry(i);
    if (i % 97 == 0) s.line_offset_m = std::nanf("");
    EXPECT_TRUE(rec.record(s));
    EXPECT_TRUE(rec.record(test::make_truth(i)));
  }
  rec.finish();
  return rec.trial_id();
}

TEST(Chunks, RecorderWritesChunksEqualToTheRowsBitForBit) {
  test::ScratchDir dir;
  const std::string f = dir.file("t.db");
  const auto id = record_trial(f);
  auto store = TrialStore::open(f, TrialStore::Access::read_only);
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT chunked_telemetry FROM trials"), 10000);
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT count(*) FROM sample_chunks WHERE stream = 'telemetry'"),
            3 * static_cast<std::int64_t>(telemetry_columns().size()));
  const auto rows = rows_of(f, id);
  ASSERT_EQ(rows.size(), 10000u);
  expect_bits_equal<TelemetrySample>(store.telemetry(id), rows, telemetry_columns());
  expect_bits_equal<TruthSample>(store.truth(id), truth_rows_of(f, id), truth_columns());
  // A range read through the chunks keeps exactly the rows inside it.
  const TimeRange r{rows[4000].t_s, rows[8200].t_s};
  const std::vector<TelemetrySample> want(rows.begin() + 4000, rows.begin() + 8201);
  expect_bits_equal<TelemetrySample>(store.telemetry(id, r), want, telemetry_columns());
  // The raw chunks cover every row once per column, in row order.
  std::vector<int> per_row_columns(rows.size(), 0);
  std::size_t last_first = 0;
  ASSERT_TRUE(store.read_chunks(id, SampleStream::telemetry, [&](const ColumnChunk& ch) {
    EXPECT_GE(ch.first_row, last_first);
    last_first = ch.first_row;
    EXPECT_EQ(ch.data.size(), ch.n_rows * encoding_bytes(ch.encoding));
    for (std::size_t i = 0; i < ch.n_rows; ++i) ++per_row_columns[ch.first_row + i];
  }));
  for (int n : per_row_columns) ASSERT_EQ(n, static_cast<int>(telemetry_columns().size()));
  EXPECT_TRUE(check_store(f).ok());
}

TEST(Chunks, MigrationFromVersion3BackfillsEndedTrials) {
  test::ScratchDir dir;
  const std::string f = dir.file("v3.db");
  std::vector<TelemetrySample> in;
  for (int i = 0; i < 5000; ++i) in.push_back(test::make_telemetry(i));
  {
    sql::Connection c(f, sql::OpenMode::create);
    migrate(c, 3);
    c.exec("INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
           "start_utc_ns, end_utc_ns, status, n_telemetry) VALUES "
           "(1, 'stair', 'hardware', '{}', 0, 'v0', 'lab', 100, 200, 'finished', 5000)",
           "insert trial");
    sql::Transaction tx(c);
    auto ins = rows::telemetry_insert(c);
    ASSERT_EQ(ins.insert_all(1, in), 0u);
    tx.commit();
  }
  EXPECT_THROW(TrialStore::open(f, TrialStore::Access::read_only), ConfigError);  // names the upgrade
  const auto rows = rows_of(f, 1);
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);  // migrated through v4 (chunks) to the current
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT chunked_telemetry FROM trials WHERE id = 1"), 5000);
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT chunked_truth FROM trials WHERE id = 1"), 0);
  bool called = false;
  EXPECT_TRUE(store.read_chunks(1, SampleStream::telemetry, [&](const ColumnChunk&) { called = true; }));
  EXPECT_TRUE(called);
  expect_bits_equal<TelemetrySample>(store.telemetry(1), rows, telemetry_columns());
  // Against what was inserted, equal as values: SQLite may keep -0.0 as the integer 0 (README).
  const auto got = store.telemetry(1);
  for (std::size_t i = 0; i < got.size(); ++i) test::expect_same(got[i], in[i]);
  const auto report = check_store(f);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems[0]);
}

// A store from before the foot positions: its truth rows read back with them missing (NaN, never 0),
// from the rows and from the chunks the migration rewrites, and the file passes check.
TEST(Chunks, MigrationBeforeFootPositionsKeepsTruthAndMarksFeetNotRecorded) {
  test::ScratchDir dir;
  const std::string f = dir.file("old.db");
  {
    sql::Connection c(f, sql::OpenMode::create);
    migrate(c, kFootPositionsVersion - 1);
    c.exec("INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
           "start_utc_ns, end_utc_ns, status, n_truth) VALUES "
           "(1, 'stair', 'simulation', '{}', 0, 'v0', 'stair', 100, 200, 'finished', 3)",
           "insert trial");
    c.exec("INSERT INTO truth (trial_id, t_s, x_m, y_m, z_m, yaw_deg, pitch_deg, roll_deg, vx_mps, foot_level_fr, "
           "foot_level_fl, foot_level_rr, foot_level_rl, on_top, contact, penetration_m, fall, far_edge_m) VALUES "
           "(1, 0.0, 4.3, 1.8, 0.32, -90, 0, 0, 0, -1, -1, -1, -1, 0, 0, 0, 0, 1.1),"
           "(1, 0.02, 4.3, 1.79, 0.32, -90, 0, 0, 0.1, -1, -1, -1, -1, 0, 0, 0, 0, 1.09),"
           "(1, 0.04, 4.3, 1.78, 0.32, -90, 0, 0, 0.2, 0, -1, -1, -1, 0, 0, 0, 0, 1.08)",
           "insert truth");
  }
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT chunked_truth FROM trials WHERE id = 1"), 3);
  const auto truth = store.truth(1);  // from the chunks
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_EQ(truth[2].foot_level[kFR], 0);
  EXPECT_FLOAT_EQ(truth[2].y_m, 1.78f);
  std::vector<TruthSample> from_rows;
  rows::visit_rows<TruthSample>(store.impl().conn, "truth", truth_columns(), 1, -rows::kAllTime, rows::kAllTime,
                                [&](const TruthSample& g) { from_rows.push_back(g); });
  for (const std::vector<TruthSample>* set : std::initializer_list<const std::vector<TruthSample>*>{&truth, &from_rows})
    for (const TruthSample& g : *set)
      for (int i = 0; i < 4; ++i) {
        EXPECT_TRUE(std::isnan(g.foot_x_m[i]) && std::isnan(g.foot_y_m[i]) && std::isnan(g.foot_z_m[i]))
            << kFootNames[i] << " at " << g.t_s;
      }
  const auto report = check_store(f);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems[0]);
}

TEST(Chunks, ARecordingLeftRunningIsChunkedWhenMarkedInterrupted) {
  test::ScratchDir dir;
  const std::string f = dir.file("t.db");
  { auto store = TrialStore::open(f, TrialStore::Access::create); }
  std::vector<TelemetrySample> in;
  for (int i = 0; i < 4100; ++i) in.push_back(test::make_telemetry(i));
  {
    sql::Connection c(f, sql::OpenMode::read_write);
    // A writer that never existed: pid 0 with a boot id no machine has.
    c.exec("INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
           "start_utc_ns, status, n_telemetry, writer_pid, writer_start_ticks, writer_boot_id) VALUES "
           "(1, 'stair', 'simulation', '{}', 0, 'v0', 'lab', 100, 'running', 4100, 0, 0, 'gone')",
           "insert trial");
    sql::Transaction tx(c);
    auto ins = rows::telemetry_insert(c);
    ASSERT_EQ(ins.insert_all(1, in), 0u);
    tx.commit();
  }
  {
    auto ro = TrialStore::open(f, TrialStore::Access::read_only);
    bool called = false;
    EXPECT_FALSE(ro.read_chunks(1, SampleStream::telemetry, [&](const ColumnChunk&) { called = true; }));
    EXPECT_FALSE(called);
    ASSERT_FALSE(ro.telemetry(1).empty());  // from the rows
  }
  const auto rows = rows_of(f, 1);
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  ASSERT_EQ(store.marked_interrupted(), std::vector<std::int64_t>{1});
  EXPECT_EQ(sql::query_int(store.impl().conn, "SELECT chunked_telemetry FROM trials"), 4100);
  expect_bits_equal<TelemetrySample>(store.telemetry(1), rows, telemetry_columns());
  EXPECT_TRUE(check_store(f).ok());
}

TEST(Chunks, CheckFindsADamagedMissingOrExtraChunk) {
  test::ScratchDir dir;
  const std::string f = dir.file("t.db");
  record_trial(f);
  ASSERT_TRUE(check_store(f).ok());
  // One value changed: the float 0.0 written over the first value of pitch's second chunk.
  ASSERT_EQ(test::raw_sql(f, "UPDATE sample_chunks SET data = zeroblob(4) || substr(data, 5) "
                             "WHERE stream = 'telemetry' AND column_name = 'imu_pitch_deg' AND first_row = 4096"),
            "");
  auto r = check_store(f);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.problems[0], HasSubstr("column imu_pitch_deg row 4096"));
  ASSERT_EQ(test::raw_sql(f, "DELETE FROM sample_chunks WHERE column_name = 'imu_pitch_deg' AND first_row = 4096"),
            "");
  r = check_store(f);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.problems[0], HasSubstr("row block 4096 has 0 chunks of column imu_pitch_deg"));
  // The whole last block gone: the chunks end early.
  ASSERT_EQ(test::raw_sql(f, "DELETE FROM sample_chunks WHERE stream = 'truth' AND first_row = 8192"), "");
  r = check_store(f);
  bool named = false;
  for (const auto& p : r.problems) named = named || p.find("truth chunks end at row 8192, the table holds 10000") != std::string::npos;
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace s2d::db
