// One commanding console at a time; the e-stop latches until cleared.
#include <gtest/gtest.h>

#include "agent/safety/lease.hpp"

using namespace s2d::safety;

namespace {
const SafetyParams kParams;
StartContext ready(const std::string& console, double now = 10.0) {
  StartContext c;
  c.console_id = console;
  c.now_s = now;
  c.lowstate_rx_s = now - 0.002;
  return c;
}
}  // namespace

TEST(Lease, FirstConsoleTakesItSecondIsRejectedWithTheHolderNamed) {
  Lease lease;
  const EstopLatch estop;
  ASSERT_FALSE(admit_start(kParams, lease, estop, ready("A")));
  take_lease(lease, "A", 1, 10.0);
  const auto why = admit_start(kParams, lease, estop, ready("B"));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("lease held by console A"), std::string::npos);
  // Only the holder may stop.
  EXPECT_TRUE(admit_stop(lease, "B"));
  EXPECT_FALSE(admit_stop(lease, "A"));
  // Once released, B may start.
  release_lease(lease);
  EXPECT_FALSE(admit_start(kParams, lease, estop, ready("B")));
}

TEST(Lease, HolderCannotStartASecondTrialWhileOneRuns) {
  Lease lease;
  take_lease(lease, "A", 1, 10.0);
  auto c = ready("A");
  c.trial_running = true;
  c.running_trial_uid = 7;
  const auto why = admit_start(kParams, lease, EstopLatch{}, c);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("already running"), std::string::npos);
}

TEST(Lease, HeartbeatLostAfterTimeoutOnlyFromTheHolder) {
  Lease lease;
  take_lease(lease, "A", 1, 10.0);
  EXPECT_FALSE(heartbeat_lost(kParams, lease, 10.4));
  note_alive(lease, "B", 10.45);  // another console's heartbeat does not keep A's lease
  EXPECT_TRUE(heartbeat_lost(kParams, lease, 10.51));
  note_alive(lease, "A", 10.45);
  EXPECT_FALSE(heartbeat_lost(kParams, lease, 10.9));
  EXPECT_TRUE(heartbeat_lost(kParams, lease, 10.96));
  release_lease(lease);
  EXPECT_FALSE(heartbeat_lost(kParams, lease, 100.0));  // no holder, nothing to lose
}

TEST(Lease, StartRejectedWhileEstopLatchedUntilCleared) {
  Lease lease;
  EstopLatch estop;
  latch_estop(estop, "B", 5.0);
  latch_estop(estop, "C", 6.0);  // the first latch is kept
  EXPECT_EQ(estop.by, "B");
  for (double t : {6.0, 60.0, 600.0}) {  // time alone never clears it
    const auto why = admit_start(kParams, lease, estop, ready("A", t));
    ASSERT_TRUE(why);
    EXPECT_NE(why->find("e-stop latched"), std::string::npos);
  }
  EXPECT_TRUE(clear_estop(estop));
  EXPECT_FALSE(clear_estop(estop));  // nothing left to clear
  EXPECT_FALSE(admit_start(kParams, lease, estop, ready("A", 601.0)));
}

TEST(Lease, StartRejectedWhenLowstateIsStaleOrMissing) {
  auto c = ready("A");
  c.lowstate_rx_s = -1.0;
  EXPECT_TRUE(admit_start(kParams, Lease{}, EstopLatch{}, c));
  c.lowstate_rx_s = c.now_s - 0.2;
  const auto why = admit_start(kParams, Lease{}, EstopLatch{}, c);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("rt/lowstate"), std::string::npos);
}
