// The typed DDS layer over real Cyclone DDS on loopback (domain ids 180-189 belong to this file).
#include <gtest/gtest.h>

#include <thread>

#include "s2d.h"
#include "shared/dds/topics.hpp"

using namespace s2d::dds;

TEST(DdsWrapper, RejectsDomainOutsideCyclonesRange) {
  EXPECT_THROW(Participant(233), DdsError);
  EXPECT_THROW(Participant(-1), DdsError);
}

TEST(DdsWrapper, TransientLocalEventReachesLateReader) {
  Participant pp(180);
  Writer<s2d_msg_TrialEvent> w(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos());
  s2d_msg_TrialEvent ev{};
  ev.trial_uid = 42;
  copy_bounded(ev.kind, "accepted");
  char detail[] = "ok";
  char json[] = "{}";
  ev.detail = detail;
  ev.json = json;
  ev.stamp_ns = wall_clock_ns();
  ASSERT_TRUE(w.write(ev));

  Participant pp2(180);
  Reader<s2d_msg_TrialEvent> r(pp2, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos());
  std::uint64_t got_uid = 0;
  std::string got_kind;
  for (int i = 0; i < 100 && got_uid == 0; ++i) {
    r.wait(std::chrono::milliseconds(50));
    r.take([&](const s2d_msg_TrialEvent& s, const dds_sample_info_t&) {
      got_uid = s.trial_uid;
      got_kind = s.kind;
    });
  }
  EXPECT_EQ(got_uid, 42u);
  EXPECT_EQ(got_kind, "accepted");
}

TEST(DdsWrapper, CopyBoundedTruncatesAndTerminates) {
  char buf[4];
  copy_bounded(buf, "abcdef");
  EXPECT_STREQ(buf, "abc");
}
