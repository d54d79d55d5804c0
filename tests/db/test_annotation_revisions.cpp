// Annotations as revisions: create, edit and remove each add a row and overwrite nothing; SQLite
// itself refuses UPDATE and DELETE; a store from before the revisions keeps its annotations as
// revision 1; `check` finds a broken revision chain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/schema/schema.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/store_error.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

std::int64_t one_trial(const std::string& db) {
  Recorder rec(db, test::stair_spec());
  rec.record(test::make_telemetry(0));
  rec.finish();
  return rec.trial_id();
}

std::int64_t rows(const std::string& db) {
  sql::Connection c(db, sql::OpenMode::read_only);
  return sql::query_int(c, "SELECT count(*) FROM annotations");
}

TEST(AnnotationRevisions, EditAndRemoveAddRowsAndKeepEveryRevision) {
  test::ScratchDir dir;
  const std::string db = dir.file("a.db");
  const auto trial = one_trial(db);
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  const Annotation a = store.add_annotation(trial, 1.0, 2.0, "wall_contact", "left wall", "op");
  const Annotation p = store.add_annotation(trial, 3.5, 3.5, "note", "operator caught it", "op");
  EXPECT_EQ(a.revision, 1);
  EXPECT_EQ(rows(db), 2);
  const Annotation e = store.revise_annotation(a.id, 1.1, 2.2, "wall_contact", "left wall, rear foot", "op2");
  EXPECT_EQ(e.id, a.id);
  EXPECT_EQ(e.revision, 2);
  EXPECT_NE(e.revision_id, a.revision_id);
  EXPECT_EQ(rows(db), 3);
  const Annotation r = store.remove_annotation(p.id, "op");
  EXPECT_TRUE(r.removed);
  EXPECT_EQ(r.revision, 2);
  EXPECT_EQ(rows(db), 4);

  const auto now = store.current_annotations(trial);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].id, a.id);
  EXPECT_EQ(now[0].text, "left wall, rear foot");
  EXPECT_EQ(now[0].t_begin_s, 1.1);
  EXPECT_EQ(store.annotations(trial).size(), 1u);  // what exports write: the current ones

  const auto history = store.annotation_history(trial);
  ASSERT_EQ(history.size(), 4u);
  EXPECT_EQ(history[0].text, "left wall");  // the first revision is still there, unchanged
  EXPECT_EQ(history[0].revision, 1);
  EXPECT_EQ(history[1].text, "operator caught it");
  EXPECT_FALSE(history[1].removed);
  EXPECT_TRUE(history[3].removed);

  EXPECT_THAT([&] { store.revise_annotation(p.id, 0, 1, "note", "", "op"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("removed")));
  EXPECT_THROW(store.remove_annotation(p.id, "op"), ConfigError);
  EXPECT_THROW(store.revise_annotation(9999, 0, 1, "note", "", "op"), ConfigError);
  EXPECT_THROW(store.revise_annotation(a.id, 2, 1, "note", "", "op"), ConfigError);
  EXPECT_EQ(rows(db), 4);  // refused edits wrote nothing
  EXPECT_TRUE(check_store(db).ok());
}

TEST(AnnotationRevisions, SqliteRefusesUpdateAndDelete) {
  test::ScratchDir dir;
  const std::string db = dir.file("a.db");
  const auto trial = one_trial(db);
  {
    auto store = TrialStore::open(db, TrialStore::Access::read_write);
    store.add_annotation(trial, 1.0, 2.0, "wall_contact", "left wall", "op");
  }
  EXPECT_THAT(test::raw_sql(db, "UPDATE annotations SET text = 'rewritten'"), HasSubstr("append-only"));
  EXPECT_THAT(test::raw_sql(db, "DELETE FROM annotations"), HasSubstr("append-only"));
  EXPECT_EQ(rows(db), 1);
  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  EXPECT_EQ(store.current_annotations(trial)[0].text, "left wall");
}

TEST(AnnotationRevisions, MigrationKeepsEarlierAnnotationsAsRevisionOne) {
  test::ScratchDir dir;
  const std::string f = dir.file("old.db");
  {
    sql::Connection c(f, sql::OpenMode::create);
    migrate(c, kAnnotationRevisionsVersion - 1);
  }
  ASSERT_EQ(test::raw_sql(
                f,
                "INSERT INTO trials (id, kind, origin, config_json, seed, software_version, course_name, "
                "start_utc_ns, end_utc_ns, status) VALUES "
                "(1, 'corridor', 'simulation', '{}', 9, 'v0', 'lab', 100, 200, 'finished');"
                "INSERT INTO annotations (trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns)"
                " VALUES (1, 0.5, 0.9, 'wall_contact', 'left wall', 'op', 300),"
                " (1, 0.2, 0.2, 'note', 'caught', 'op', 310);"
                // before the revisions a row could be rewritten: the migration must not need that
                "UPDATE annotations SET text = 'left wall, rear' WHERE id = 1;"),
            "");
  auto store = TrialStore::open(f, TrialStore::Access::read_write);
  EXPECT_EQ(store.schema_version(), kSchemaVersion);
  const auto now = store.current_annotations(1);
  ASSERT_EQ(now.size(), 2u);
  EXPECT_EQ(now[0].text, "caught");  // time order
  EXPECT_EQ(now[1].id, 1);
  EXPECT_EQ(now[1].revision, 1);
  EXPECT_EQ(now[1].text, "left wall, rear");
  EXPECT_EQ(now[1].created_utc_ns, 300);
  EXPECT_FALSE(now[1].removed);
  // the migrated rows take revisions like new ones, and new ids do not collide with theirs
  const Annotation e = store.revise_annotation(1, 0.5, 1.0, "wall_contact", "edited", "op");
  EXPECT_EQ(e.revision, 2);
  const Annotation n = store.add_annotation(1, 2, 3, "note", "new", "op");
  EXPECT_EQ(n.id, 4);
  EXPECT_THAT(test::raw_sql(f, "DELETE FROM annotations WHERE id = 1"), HasSubstr("append-only"));
  const auto report = check_store(f);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems[0]);
}

TEST(AnnotationRevisions, CheckFindsAGapInTheRevisions) {
  test::ScratchDir dir;
  const std::string db = dir.file("a.db");
  const auto trial = one_trial(db);
  {
    auto store = TrialStore::open(db, TrialStore::Access::read_write);
    store.add_annotation(trial, 1.0, 2.0, "wall_contact", "left wall", "op");
  }
  // a revision 3 with no revision 2, written past the store
  ASSERT_EQ(test::raw_sql(db,
                          "INSERT INTO annotations (id, annotation_key, revision, trial_id, t_begin_s, t_end_s, "
                          "kind, text, author, created_utc_ns) VALUES (2, 1, 3, 1, 1, 2, 'note', 'x', 'op', 1)"),
            "");
  const auto report = check_store(db);
  EXPECT_FALSE(report.ok());
  ASSERT_FALSE(report.problems.empty());
  EXPECT_THAT(report.problems[0], HasSubstr("annotation 1: revisions 1..3 but 2 rows"));
}

}  // namespace
}  // namespace s2d::db
