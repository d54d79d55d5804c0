// Reads go through the (trial, t) keys and indexes, and time ranges return exactly their rows.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

TEST(Queries, EveryPerTrialReadUsesAnIndex) {
  test::ScratchDir dir;
  Recorder(dir.file("q.db"), test::stair_spec()).finish();
  auto store = TrialStore::open(dir.file("q.db"), TrialStore::Access::read_only);
  auto plans = store.read_query_plans();
  ASSERT_EQ(plans.size(), 4u);
  for (const auto& plan : plans) {
    EXPECT_THAT(plan,
                ::testing::AnyOf(::testing::HasSubstr("USING PRIMARY KEY (trial_id=? AND t_s>? AND t_s<?)"),
                                 ::testing::HasSubstr("USING INDEX")))
        << plan;
    EXPECT_THAT(plan, ::testing::Not(::testing::HasSubstr("SCAN"))) << plan;
    EXPECT_THAT(plan, ::testing::Not(::testing::HasSubstr("TEMP B-TREE"))) << plan;  // no sort step
  }
}

TEST(Queries, TimeRangesSelectExactlyTheirRowsOfTheirTrial) {
  test::ScratchDir dir;
  const std::string db = dir.file("q.db");
  std::int64_t a = 0, b = 0;
  {
    Recorder ra(db, test::stair_spec());
    Recorder rb(db, test::stair_spec());  // two trials recorded at once, interleaved in the file
    for (int i = 0; i < 1000; ++i) {
      ra.record(test::make_telemetry(i));
      rb.record(test::make_telemetry(i + 5000));
      if (i % 10 == 0) ra.record(TrialEvent{i * 0.002, EventKind::info, std::to_string(i)});
    }
    a = ra.trial_id();
    b = rb.trial_id();
    ra.finish();
    rb.finish();
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  auto mid = store.telemetry(a, {test::make_telemetry(250).t_s, test::make_telemetry(500).t_s});
  ASSERT_EQ(mid.size(), 251u);  // samples 250..500 at 2 ms
  EXPECT_EQ(mid.front().t_s, test::make_telemetry(250).t_s);
  EXPECT_EQ(mid.back().t_s, test::make_telemetry(500).t_s);
  auto other = store.telemetry(b);
  ASSERT_EQ(other.size(), 1000u);
  EXPECT_EQ(other.front().t_s, test::make_telemetry(5000).t_s);
  EXPECT_EQ(store.events(a, {test::make_telemetry(50).t_s, test::make_telemetry(100).t_s}).size(),
            6u);  // i = 50, 60, ..., 100
  EXPECT_TRUE(store.events(b).empty());
}

}  // namespace
}  // namespace s2d::db
