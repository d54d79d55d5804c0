// The versioned schema: a fresh store, migrations from every older version with their data kept, and
// the refusals (newer schema, not an s2d file, older schema opened read-only).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/schema/check.hpp"
#include "db/schema/schema.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> table_columns(const std::string& file, const std::string& table) {
  sql::Connection c(file, sql::OpenMode::read_only);
  sql::Statement st(c, "SELECT name FROM pragma_table_info(?) ORDER BY cid");
  st.bind(1, table);
  std::vector<std::string> out;
  while (st.step()) out.push_back(st.text(0));
  return out;
}

// A file at schema version `v`, as an older s2d would have left it.
void make_old_store(const std::string& file, int v) {
  sql::Connection c(file, sql::OpenMode::create);
  migrate(c, v);
}

TEST(Schema, FreshStoreIsCurrentWalAndTagged) {
  test::ScratchDir dir;
  auto store = TrialStore::open(dir.file("s.db"), TrialStore::Access::create);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);
  sql::Connection c(dir.file("s.db"), sql::OpenMode::read_only);
  EXPECT_EQ(sql::query_int(c, "PRAGMA user_version"), kSchemaVersion);
  EXPECT_EQ(sql::query_int(c, "PRAGMA application_id"), kApplicationId);
  EXPECT_EQ(sql::query_text(c, "PRAGMA journal_mode"), "wal");
}

TEST(Schema, StreamTablesHaveOneColumnPerSampleField) {
  test::ScratchDir dir;
  TrialStore::open(dir.file("s.db"), TrialStore::Access::create);
  // TelemetrySample's fields in declaration order (shared/trace/trace.hpp), foot_force expanded.
  const std::vector<std::string> telemetry_fields{"trial_id",
                                                  "t_s",
                                                  "upper_state",
                                                  "sub_state",
                                                  "imu_pitch_deg",
                                                  "imu_roll_deg",
                                                  "imu_yaw_deg",
                                                  "gyro_x_rps",
                                                  "gyro_y_rps",
                                                  "gyro_z_rps",
                                                  "foot_force_fr",
                                                  "foot_force_fl",
                                                  "foot_force_rr",
                                                  "foot_force_rl",
                                                  "range_front_m",
                                                  "range_left_m",
                                                  "range_right_m",
                                                  "odom_x_m",
                                                  "odom_y_m",
                                                  "cmd_vx_mps",
                                                  "cmd_vy_mps",
                                                  "cmd_vyaw_rps",
                                                  "loop_period_s",
                                                  "line_offset_m",
                                                  "line_slope",
                                                  "line_valid",
                                                  "stair_min_pitch_deg",
                                                  "stair_margin_deg",
                                                  "stair_peak_events"};
  EXPECT_EQ(table_columns(dir.file("s.db"), "telemetry"), telemetry_fields);
  const std::vector<std::string> truth_fields{
      "trial_id",      "t_s",      "x_m",     "y_m",           "z_m",           "yaw_deg",
      "pitch_deg",     "roll_deg", "vx_mps",  "foot_level_fr", "foot_level_fl", "foot_level_rr",
      "foot_level_rl", "on_top",   "contact", "penetration_m", "fall",          "far_edge_m",
      "foot_x_fr_m",   "foot_x_fl_m", "foot_x_rr_m", "foot_x_rl_m", "foot_y_fr_m", "foot_y_fl_m",
      "foot_y_rr_m",   "foot_y_rl_m", "foot_z_fr_m", "foot_z_fl_m", "foot_z_rr_m", "foot_z_rl_m"};
  EXPECT_EQ(table_columns(dir.file("s.db"), "truth"), truth_fields);
  // The descriptors the recorder, export and import use name the same columns.
  std::vector<std::string> names{"trial_id"};
  for (const auto& col : telemetry_columns()) names.emplace_back(col.name);
  EXPECT_EQ(names, telemetry_fields);
  names = {"trial_id"};
  for (const auto& col : truth_columns()) names.emplace_back(col.name);
  EXPECT_EQ(names, truth_fields);
}

TEST(Schema, MigratesVersion1KeepingData) {
  test::ScratchDir dir;
  const std::string f = dir.file("v1.db");
  make_old_store(f, 1);
  ASSERT_EQ(test::raw_sql(
                f,
                "INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
                "start_utc_ns, end_utc_ns, status) VALUES "
                "(1, 'stair', 'hardware', '{\"rate_hz\":15}', 0, 'v0', 'lab', 100, 200, 'finished'),"
                "(2, 'stair', 'hardware', '{}', 0, 'v0', 'lab', 300, NULL, 'running');"
                "INSERT INTO telemetry (trial_id, t_s, imu_pitch_deg) VALUES (1, 0.0, -3.5), (1, 0.1, 12.5);"
                "INSERT INTO events (trial_id, t_s, kind, detail) VALUES (1, 0.1, 'arrival', 'top');"
                "INSERT INTO labels (trial_id, source, coder, revision, outcome, labelled_utc_ns) "
                "VALUES (1, 'operator', '', 1, 'overshoot', 250);"),
            "");
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);
  const TrialInfo t1 = store.trial(1);
  EXPECT_EQ(t1.config_json, "{\"rate_hz\":15}");
  EXPECT_EQ(t1.rows.telemetry, 2);  // counters filled from the rows by the v2 migration
  EXPECT_EQ(t1.rows.events, 1);
  EXPECT_EQ(t1.status, TrialStatus::finished);
  auto tel = store.telemetry(1);
  ASSERT_EQ(tel.size(), 2u);
  EXPECT_EQ(tel[1].imu_pitch_deg, 12.5f);
  EXPECT_TRUE(std::isnan(tel[1].imu_roll_deg));  // never recorded in that row
  ASSERT_EQ(store.labels(1).size(), 1u);
  EXPECT_EQ(store.labels(1)[0].outcome, "overshoot");
  // A v1 'running' trial cannot be checked for a live writer: it is interrupted.
  EXPECT_EQ(store.trial(2).status, TrialStatus::interrupted);
  EXPECT_THAT(store.trial(2).status_note, HasSubstr("migrated from schema v1"));
  EXPECT_TRUE(store.campaigns().empty());  // v3 tables exist
  auto report = check_store(f);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems[0]);
}

TEST(Schema, MigratesVersion2KeepingData) {
  test::ScratchDir dir;
  const std::string f = dir.file("v2.db");
  make_old_store(f, 2);
  ASSERT_EQ(test::raw_sql(
                f,
                "INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
                "start_utc_ns, end_utc_ns, status, n_truth, dropped_telemetry) VALUES "
                "(1, 'corridor', 'simulation', '{}', 9, 'v0', 'lab', 100, 200, 'aborted', 1, 4);"
                "INSERT INTO truth (trial_id, t_s, x_m, contact) VALUES (1, 0.5, 1.25, 1);"
                "INSERT INTO annotations (trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns)"
                " VALUES (1, 0.5, 0.9, 'wall_contact', 'left wall', 'op', 300);"),
            "");
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);
  const TrialInfo t = store.trial(1);
  EXPECT_EQ(t.status, TrialStatus::aborted);
  EXPECT_EQ(t.dropped.telemetry, 4);
  EXPECT_EQ(t.seed, 9);
  ASSERT_EQ(store.truth(1).size(), 1u);
  EXPECT_EQ(store.truth(1)[0].x_m, 1.25f);
  EXPECT_EQ(store.truth(1)[0].contact, 1);
  ASSERT_EQ(store.annotations(1).size(), 1u);
  EXPECT_EQ(store.annotations(1)[0].text, "left wall");
  store.create_campaign("c", "ablation");  // v3 works on the migrated file
  EXPECT_TRUE(check_store(f).ok());
}

TEST(Schema, OlderStoreOpenedReadOnlyNamesTheUpgrade) {
  test::ScratchDir dir;
  const std::string f = dir.file("old.db");
  make_old_store(f, 1);
  try {
    TrialStore::open(f, TrialStore::Access::read_only);
    FAIL() << "an older schema was opened read-only";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(f));
    EXPECT_THAT(e.what(), HasSubstr("version 1"));
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("version {}", kSchemaVersion)));
    EXPECT_THAT(e.what(), HasSubstr("s2d db migrate"));
  }
  // Nothing was changed by the attempt.
  sql::Connection c(f, sql::OpenMode::read_only);
  EXPECT_EQ(sql::query_int(c, "PRAGMA user_version"), 1);
}

TEST(Schema, NewerStoreIsRefusedNamingFileAndBothVersions) {
  test::ScratchDir dir;
  const std::string f = dir.file("future.db");
  TrialStore::open(f, TrialStore::Access::create);
  const int newer = kSchemaVersion + 1;
  ASSERT_EQ(test::raw_sql(f, fmt::format("PRAGMA user_version = {}", newer)), "");
  for (auto access : {TrialStore::Access::read_only, TrialStore::Access::read_write}) {
    try {
      TrialStore::open(f, access);
      FAIL() << "a newer schema was opened";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(f));
      EXPECT_THAT(e.what(), HasSubstr(fmt::format("version {}", newer)));
      EXPECT_THAT(e.what(), HasSubstr(fmt::format("version {}", kSchemaVersion)));
      EXPECT_THAT(e.what(), HasSubstr("newer"));
    }
  }
  sql::Connection c(f, sql::OpenMode::read_only);
  EXPECT_EQ(sql::query_int(c, "PRAGMA user_version"), newer);  // not "migrated" down
  EXPECT_FALSE(check_store(f).ok());
}

TEST(Schema, ForeignFilesAreRefused) {
  test::ScratchDir dir;
  const std::string other = dir.file("other.db");
  ASSERT_EQ(test::raw_sql(other, "CREATE TABLE messages (id INTEGER PRIMARY KEY, data BLOB)"), "");
  EXPECT_THROW(
      {
        try {
          TrialStore::open(other, TrialStore::Access::read_write);
        } catch (const ConfigError& e) {
          EXPECT_THAT(e.what(), HasSubstr("not an s2d trial store"));
          throw;
        }
      },
      ConfigError);
  const std::string text = dir.file("notes.db");
  test::write_text(text, std::string(5000, 'x'));
  EXPECT_THROW(TrialStore::open(text, TrialStore::Access::read_write), ConfigError);
  EXPECT_THROW(TrialStore::open(dir.file("missing.db"), TrialStore::Access::read_write), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.db")));
}

}  // namespace
}  // namespace s2d::db
