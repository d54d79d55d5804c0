// The typed DDS layer over real Cyclone DDS on loopback (domain ids 180-189 and 190 belong to this file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "s2d.h"
#include "shared/dds/keep_awake.hpp"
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

TEST(DdsWrapper, RealtimePriorityOutsideFifoRangeIsRefused) {
  EXPECT_THROW(make_current_thread_realtime(0), DdsError);
  EXPECT_THROW(make_current_thread_realtime(100), DdsError);
  EXPECT_THROW(make_receive_threads_realtime(-1), DdsError);
}

// Root or CAP_SYS_NICE: raised; otherwise refused and unchanged. Either way the kernel must agree
// with the result, and a thread started afterwards inherits the policy.
TEST(DdsWrapper, CurrentThreadRealtimeAgreesWithKernelAndIsInherited) {
  RealtimeResult r;
  bool self_rt = false, child_rt = false;
  std::thread t([&] {
    r = make_current_thread_realtime();
    self_rt = thread_is_realtime();
    std::thread child([&] { child_rt = thread_is_realtime(); });
    child.join();
  });
  t.join();
  EXPECT_EQ(r.raised + r.refused, 1);
  EXPECT_EQ(self_rt, r.raised == 1);
  EXPECT_EQ(child_rt, r.raised == 1);
  EXPECT_FALSE(thread_is_realtime());  // the test's own thread was not touched
}

TEST(DdsWrapper, ReceiveThreadsRaisedAndTheLinkStillDelivers) {
  Participant pp(190);
  const RealtimeResult r = make_receive_threads_realtime();
  EXPECT_GT(r.raised + r.refused, 0) << "no Cyclone receive thread (recv, recvUC) found";
  int recv_threads = 0, recv_rt = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.rfind("recv", 0) != 0) continue;
    ++recv_threads;
    recv_rt += thread_is_realtime(std::stoi(task.path().filename().string())) ? 1 : 0;
  }
  EXPECT_EQ(recv_threads, r.raised + r.refused);
  EXPECT_EQ(recv_rt, r.raised);

  Writer<s2d_msg_Heartbeat> w(pp, s2d_msg_Heartbeat_desc, topics::kHeartbeat, topics::heartbeat_qos());
  Participant pp2(190);
  Reader<s2d_msg_Heartbeat> rd(pp2, s2d_msg_Heartbeat_desc, topics::kHeartbeat, topics::heartbeat_qos());
  bool got = false;
  for (int i = 0; i < 100 && !got; ++i) {
    s2d_msg_Heartbeat hb{};
    hb.stamp_ns = wall_clock_ns();
    w.write(hb);
    rd.wait(std::chrono::milliseconds(20));
    rd.take([&](const s2d_msg_Heartbeat&, const dds_sample_info_t&) { got = true; });
  }
  EXPECT_TRUE(got);
}

// The spinners exist, use CPU while they live (they run whenever a CPU is otherwise idle, and even
// under load SCHED_IDLE gets a sliver), and stop with the object.
TEST(KeepCpusAwake, SpinnersRunWhileItLivesAndStopWithIt) {
  auto awake = std::make_unique<KeepCpusAwake>(2);
  EXPECT_EQ(awake->threads(), 2u);
  const double c0 = awake->cpu_s();
  for (int i = 0; i < 100 && awake->cpu_s() <= c0 + 0.01; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_GT(awake->cpu_s(), c0 + 0.01);
  awake.reset();  // joins: a spinner left running would keep the test process alive
  SUCCEED();
}
