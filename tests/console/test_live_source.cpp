// LiveSource as a pure data model: rows appended on one thread are published whole to another, on
// the agent's trial time; events and frame times reach data() only through poll() (the UI thread);
// finish() completes it with indexes and the four-foot dwell.
#include <gtest/gtest.h>

#include <thread>

#include "console/model/live_source.hpp"

namespace s2d::console {
namespace {

db::TrialInfo stair_info() {
  db::TrialInfo i;
  i.id = 7;
  i.kind = "stair";
  i.config_json = R"({"kind":"stair","seed":1})";
  return i;
}

TEST(LiveSource, PublishesEveryRowOnTrialTimeWhileAnotherThreadReads) {
  LiveSource src(stair_info(), 20000);
  constexpr int kRows = 10000;
  std::thread writer([&] {
    for (int i = 0; i < kRows; ++i) {
      TelemetrySample s;
      s.t_s = 100.0 + i * 0.002;  // trial time as the agent stamps it, whatever the receive time
      s.imu_pitch_deg = static_cast<float>(i % 50);
      s.foot_force = {30, 30, 30, 30};
      src.add_telemetry(s, 1'000'000'000LL + i);
    }
  });
  std::size_t seen = 0;
  while (seen < kRows) {  // every published row is whole: time and value agree
    const std::size_t n = src.data().telemetry.ready();  // the rows published, read once
    const auto t = src.data().telemetry.time().first(n);
    const auto p = src.data().telemetry.real("imu_pitch_deg").first(n);
    for (std::size_t i = seen; i < n; ++i) {
      EXPECT_DOUBLE_EQ(t[i], 100.0 + static_cast<double>(i) * 0.002);
      EXPECT_EQ(p[i], static_cast<float>(i % 50));
    }
    seen = n;
  }
  writer.join();
  EXPECT_TRUE(src.live());
  EXPECT_EQ(src.stamp_ns(42), 1'000'000'042LL);
  EXPECT_EQ(src.data().telemetry.index("imu_pitch_deg"), nullptr);  // built at the end
  src.finish(db::TrialStatus::finished, "done");
  EXPECT_FALSE(src.live());
  EXPECT_NE(src.data().telemetry.index("imu_pitch_deg"), nullptr);
  EXPECT_FALSE(src.data().dwell_ready.load());
  src.poll();
  ASSERT_TRUE(src.data().dwell_ready.load());
  ASSERT_EQ(src.data().four_foot.size(), 1u);  // every row has all four feet above contact
  EXPECT_EQ(src.data().info.status, db::TrialStatus::finished);
}

TEST(LiveSource, EventsAndFramesReachTheDataOnlyThroughPoll) {
  LiveSource src(stair_info(), 100);
  src.add_event(TrialEvent{1.5, EventKind::arrival, "arrived"});
  src.add_frame(db::RoiFrame{1.25, 4, 4, "jpeg", {0xff, 0xd8, 0x00}});
  EXPECT_TRUE(src.data().events.empty());
  EXPECT_TRUE(src.data().frame_t_s.empty());
  src.poll();
  ASSERT_EQ(src.data().events.size(), 1u);
  EXPECT_EQ(src.data().events[0].kind, EventKind::arrival);
  ASSERT_EQ(src.data().frame_t_s.size(), 1u);
  EXPECT_DOUBLE_EQ(src.data().frame_t_s[0], 1.25);
  EXPECT_EQ(src.frame_at(1.0), nullptr);  // before the first frame
  EXPECT_EQ(src.frame_at(2.0), nullptr);  // bytes that do not decode: no image
}

TEST(LiveSource, RowsBeyondCapacityAreCountedNotWritten) {
  LiveSource src(stair_info(), 3);
  for (int i = 0; i < 5; ++i) {
    TelemetrySample s;
    s.t_s = i;
    src.add_telemetry(s, i);
  }
  EXPECT_EQ(src.data().telemetry.ready(), 3u);
  EXPECT_EQ(src.overflow(), 2);
}

}  // namespace
}  // namespace s2d::console
