// `check`: a sound store passes; a deliberately corrupted copy, a truncated file, garbage, and stores
// whose own rules were broken behind the API's back all fail with a message saying what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "db/interchange/export.hpp"
#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/schema/schema.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

std::string problems_of(const CheckReport& r) {
  std::string all;
  for (const auto& p : r.problems) all += p + "\n";
  return all;
}

// A store with one finished trial of 3000 samples, every connection closed (WAL checkpointed).
std::int64_t make_store(const std::string& db) {
  Recorder rec(db, test::stair_spec());
  for (int i = 0; i < 3000; ++i) rec.record(test::make_telemetry(i));
  rec.record(RoiFrame{0.1, 2, 2, "png", {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0}});
  rec.finish();
  TrialStore::open(db, TrialStore::Access::read_write).add_label(rec.trial_id(), "operator", "", "safe", "");
  return rec.trial_id();
}

TEST(Check, SoundStorePasses) {
  test::ScratchDir dir;
  make_store(dir.file("ok.db"));
  auto r = check_store(dir.file("ok.db"));
  EXPECT_TRUE(r.ok()) << problems_of(r);
  EXPECT_EQ(r.schema_version, kSchemaVersion);
}

TEST(Check, CorruptedCopyFails) {
  test::ScratchDir dir;
  const std::string db = dir.file("ok.db");
  make_store(db);
  backup_store(db, dir.file("bad.db"));
  std::int64_t page = 0, page_size = 0;
  {
    sql::Connection c(dir.file("bad.db"), sql::OpenMode::read_only);
    page_size = sql::query_int(c, "PRAGMA page_size");
    // An interior page of the telemetry b-tree: its damage must show in the integrity check.
    page = sql::query_int(
        c, "SELECT pageno FROM dbstat WHERE name = 'telemetry' AND pagetype = 'internal' LIMIT 1");
  }
  ASSERT_GT(page, 1);
  {
    std::fstream f(dir.file("bad.db"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp((page - 1) * page_size + 8);
    const std::string garbage(200, '\x5a');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  auto r = check_store(dir.file("bad.db"));
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(problems_of(r), HasSubstr("integrity"));
  EXPECT_TRUE(check_store(db).ok());  // the original is untouched
}

TEST(Check, TruncatedAndGarbageFilesFail) {
  test::ScratchDir dir;
  const std::string db = dir.file("ok.db");
  make_store(db);
  const std::string bytes = test::read_text(db);
  test::write_text(dir.file("cut.db"), bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(check_store(dir.file("cut.db")).ok());
  test::write_text(dir.file("junk.db"), std::string(8192, '\x01'));
  auto junk = check_store(dir.file("junk.db"));
  EXPECT_FALSE(junk.ok());
  EXPECT_THAT(problems_of(junk), HasSubstr("junk.db"));
  EXPECT_FALSE(check_store(dir.file("missing.db")).ok());
}

TEST(Check, BrokenStoreRulesAreReported) {
  test::ScratchDir dir;
  const std::string db = dir.file("r.db");
  const auto id = make_store(db);
  ASSERT_EQ(test::raw_sql(db, "UPDATE trials SET n_telemetry = 10"), "");
  ASSERT_EQ(test::raw_sql(db,
                          "DROP TRIGGER labels_outcome_valid; INSERT INTO labels (trial_id, source, coder, "
                          "revision, outcome, labelled_utc_ns) VALUES (1, 'operator', '', 2, 'success', 0)"),
            "");
  ASSERT_EQ(test::raw_sql(db, "UPDATE roi_frames SET data = x'00112233'"), "");
  ASSERT_EQ(test::raw_sql(db,
                          "INSERT INTO labels (trial_id, source, coder, revision, outcome, labelled_utc_ns) "
                          "VALUES (1, 'blind_coder', 'x', 3, 'safe', 0)"),
            "");
  auto r = check_store(db);
  EXPECT_FALSE(r.ok());
  const std::string all = problems_of(r);
  EXPECT_THAT(all,
              HasSubstr(fmt::format("trial {}: telemetry counter says 10 rows, the table holds 3000", id)));
  EXPECT_THAT(all, HasSubstr("outcome 'success' is not valid for a stair trial"));
  EXPECT_THAT(all, HasSubstr("trigger labels_outcome_valid is missing"));
  EXPECT_THAT(all, HasSubstr("bytes do not start like png"));
  EXPECT_THAT(all, HasSubstr("blind_coder/x labels have revisions 1..3 but 1 rows"));
}

TEST(Check, RunningTrialWithDeadWriterIsANoteNotDamage) {
  test::ScratchDir dir;
  const std::string db = dir.file("n.db");
  make_store(db);
  ASSERT_EQ(
      test::raw_sql(db, "UPDATE trials SET status = 'running', end_utc_ns = NULL, writer_pid = 999999999"),
      "");
  auto r = check_store(db);
  EXPECT_TRUE(r.ok()) << problems_of(r);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_THAT(r.notes[0], HasSubstr("will be marked interrupted"));
}

}  // namespace
}  // namespace s2d::db
