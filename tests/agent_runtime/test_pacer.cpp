// The one real-time pacer's schedule and its resync rule, on hand-made times (no sleeping).
#include <gtest/gtest.h>

#include "agent/robot/pacer.hpp"

using namespace std::chrono_literals;
using s2d::robot::Pacer;
using s2d::robot::SteadyClock;

TEST(Pacer, TicksAreDueOnTheScheduleWithoutDrift) {
  const auto t0 = SteadyClock::time_point{} + 1s;
  Pacer p(10ms, 250ms, t0);
  for (int k = 1; k <= 1000; ++k) {
    const auto now = t0 + (k - 1) * 10ms + 3ms;  // each tick's work takes 3 ms
    EXPECT_EQ(p.next(now), t0 + k * 10ms) << k;
  }
  EXPECT_EQ(p.resyncs(), 0u);
}

TEST(Pacer, ALateTickWithinTheResyncLimitCatchesUpOnTheSchedule) {
  const auto t0 = SteadyClock::time_point{} + 1s;
  Pacer p(10ms, 250ms, t0);
  EXPECT_EQ(p.next(t0 + 100ms), t0 + 10ms);  // 90 ms late: due at once, the schedule kept
  EXPECT_EQ(p.next(t0 + 101ms), t0 + 20ms);
  EXPECT_EQ(p.resyncs(), 0u);
}

TEST(Pacer, FurtherBehindThanTheLimitTheScheduleRestartsFromNow) {
  const auto t0 = SteadyClock::time_point{} + 1s;
  Pacer p(10ms, 250ms, t0);
  const auto late = t0 + 10ms + 251ms;
  EXPECT_EQ(p.next(late), late);  // no burst through the missed ticks
  EXPECT_EQ(p.resyncs(), 1u);
  EXPECT_EQ(p.next(late + 1ms), late + 10ms);
  // Exactly at the limit is not yet a resync.
  Pacer q(10ms, 250ms, t0);
  EXPECT_EQ(q.next(t0 + 10ms + 250ms), t0 + 10ms);
  EXPECT_EQ(q.resyncs(), 0u);
}

// The control loop's setting: resync after one period, so an overrun never bunches iterations.
TEST(Pacer, WithAOnePeriodLimitAnOverrunDoesNotBunchTheNextIterations) {
  const auto t0 = SteadyClock::time_point{} + 1s;
  Pacer p(50ms, 50ms, t0);
  const auto after = t0 + 170ms;  // the first iteration overran by 3 periods
  EXPECT_EQ(p.next(after), after);
  EXPECT_EQ(p.next(after + 5ms), after + 50ms);
}

TEST(Pacer, RejectsANonPositivePeriod) {
  EXPECT_THROW(Pacer(0ms, 250ms, SteadyClock::now()), std::invalid_argument);
}
