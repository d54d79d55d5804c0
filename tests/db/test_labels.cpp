// Labels side by side from several sources, revisions instead of overwrites, outcomes checked per trial
// kind with no default anywhere; annotations as intervals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/recording/recorder.hpp"
#include "db/store/store_error.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

std::int64_t recorded_trial(const std::string& db, const std::string& kind) {
  TrialSpec spec = test::stair_spec();
  spec.kind = kind;
  Recorder rec(db, spec);
  rec.record(test::make_telemetry(0));
  rec.finish();
  return rec.trial_id();
}

TEST(Labels, SourcesStandSideBySide) {
  test::ScratchDir dir;
  const std::string db = dir.file("l.db");
  const auto id = recorded_trial(db, "stair");
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  store.add_label(id, "trace_criterion", "overshoot_v1", "overshoot", "pitch 14.2 deg, dwell 0.4 s");
  store.add_label(id, "trace_pitch_only", "overshoot_v1", "overshoot", "");
  store.add_label(id, "operator", "", "safe", "looked fine");
  store.add_label(id, "blind_coder", "alice", "overshoot", "");
  store.add_label(id, "blind_coder", "bob", "non_arrival", "");
  store.add_label(id, "ground_truth", "sim", "overshoot", "");
  auto all = store.current_labels(id);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[2].source, "operator");
  EXPECT_EQ(all[2].outcome, "safe");
  EXPECT_EQ(all[4].coder, "bob");
  for (const auto& l : all) EXPECT_EQ(l.revision, 1);
}

TEST(Labels, SecondLabelFromTheSameCoderIsANewRevision) {
  test::ScratchDir dir;
  const std::string db = dir.file("l.db");
  const auto id = recorded_trial(db, "stair");
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  auto first = store.add_label(id, "operator", "", "safe", "");
  auto second = store.add_label(id, "operator", "", "overshoot", "replayed the video");
  store.add_label(id, "operator", "carol", "safe", "");  // another operator: its own sequence
  EXPECT_EQ(first.revision, 1);
  EXPECT_EQ(second.revision, 2);
  auto history = store.labels(id);
  ASSERT_EQ(history.size(), 3u);
  EXPECT_EQ(history[0].outcome, "safe");  // kept
  EXPECT_EQ(history[1].outcome, "overshoot");
  auto current = store.current_labels(id);
  ASSERT_EQ(current.size(), 2u);
  EXPECT_EQ(current[0].outcome, "overshoot");
  EXPECT_EQ(current[0].revision, 2);
  EXPECT_EQ(current[1].coder, "carol");
  EXPECT_GE(second.labelled_utc_ns, first.labelled_utc_ns);
}

TEST(Labels, OutcomesAreCheckedPerTrialKindAndNeverDefaulted) {
  test::ScratchDir dir;
  const std::string db = dir.file("l.db");
  const auto stair = recorded_trial(db, "stair");
  const auto corridor = recorded_trial(db, "corridor");
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  EXPECT_THAT(store.outcomes("stair"), ::testing::Contains("non_arrival"));
  EXPECT_THAT(store.outcomes("corridor"), ::testing::Contains("contact"));
  try {
    store.add_label(stair, "operator", "", "success", "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'success' is not valid for a stair trial"));
    EXPECT_THAT(e.what(), HasSubstr("overshoot"));
  }
  EXPECT_THROW(store.add_label(corridor, "operator", "", "overshoot", ""), ConfigError);
  EXPECT_THROW(store.add_label(stair, "operator", "", "", ""), ConfigError);  // no default outcome
  EXPECT_THROW(store.add_label(stair, "video", "", "safe", ""), ConfigError);
  EXPECT_THROW(store.add_label(stair, "blind_coder", "", "safe", ""), ConfigError);  // which coder?
  EXPECT_THROW(store.add_label(999, "operator", "", "safe", ""), ConfigError);
  store.add_label(corridor, "operator", "", "contact", "left wall at the corner");
  EXPECT_EQ(store.labels(stair).size(), 0u);
  EXPECT_EQ(store.labels(corridor).size(), 1u);
}

TEST(Labels, StoreRefusesEditsThatBypassTheApi) {
  test::ScratchDir dir;
  const std::string db = dir.file("l.db");
  const auto id = recorded_trial(db, "stair");
  TrialStore::open(db, TrialStore::Access::read_write).add_label(id, "operator", "", "safe", "");
  EXPECT_THAT(test::raw_sql(db, "UPDATE labels SET outcome = 'overshoot'"), HasSubstr("append-only"));
  EXPECT_THAT(test::raw_sql(db, "DELETE FROM labels"), HasSubstr("append-only"));
  EXPECT_THAT(
      test::raw_sql(db,
                    "INSERT INTO labels (trial_id, source, coder, revision, outcome, labelled_utc_ns) "
                    "VALUES (1, 'operator', 'x', 1, 'success', 0)"),
      HasSubstr("not valid for this trial kind"));
  auto ro = TrialStore::open(db, TrialStore::Access::read_only);
  EXPECT_THROW(ro.add_label(id, "operator", "", "safe", ""), StoreError);
  EXPECT_EQ(ro.labels(id).size(), 1u);
}

TEST(Annotations, IntervalsWithKindAndText) {
  test::ScratchDir dir;
  const std::string db = dir.file("a.db");
  const auto id = recorded_trial(db, "corridor");
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  store.add_annotation(id, 12.9, 13.4, "intervention", "caught by the leash", "op");
  store.add_annotation(id, 12.3, 12.9, "wall_contact", "left wall, rear", "op");
  auto a = store.annotations(id);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].kind, "wall_contact");  // in time order
  EXPECT_EQ(a[0].t_end_s, 12.9);
  EXPECT_EQ(a[1].text, "caught by the leash");
  EXPECT_THROW(store.add_annotation(id, 2.0, 1.0, "note", "", "op"), ConfigError);
  EXPECT_THROW(store.add_annotation(id, 1.0, 2.0, "Wall Contact", "", "op"), ConfigError);
  EXPECT_THROW(store.add_annotation(id, std::nan(""), 2.0, "note", "", "op"), ConfigError);
}

}  // namespace
}  // namespace s2d::db
