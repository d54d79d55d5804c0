// The one real-time pacer: ticks due every `period` on the steady clock, each due time computed from
// the schedule's base (base + n * period, so rounding never accumulates). One resync rule: when a
// tick's work ends more than `resync_after` past its due time (the machine was overloaded), the
// schedule restarts from now instead of bursting through the missed ticks. Used by the real-time
// control loop (resync_after = one period: an overrun never bunches iterations) and by both real-time
// simulators (kSimResyncAfter).
#pragma once
#include <chrono>
#include <cstdint>

#include "agent/robot/clock.hpp"

namespace s2d::robot {

// The simulators' threshold: a quarter of a second behind, they re-base rather than step a burst.
inline constexpr std::chrono::milliseconds kSimResyncAfter{250};

class Pacer {
 public:
  Pacer(SteadyClock::duration period, SteadyClock::duration resync_after, SteadyClock::time_point start);

  // The next tick's due time, given the time the current tick's work ended. Pure: no sleep.
  SteadyClock::time_point next(SteadyClock::time_point now);
  // next(now), then sleep until it is due.
  void wait();

  std::uint64_t resyncs() const { return resyncs_; }
  SteadyClock::duration period() const { return period_; }

 private:
  SteadyClock::duration period_, resync_after_;
  SteadyClock::time_point base_;
  std::int64_t ticks_ = 0;  // since base_
  std::uint64_t resyncs_ = 0;
};

}  // namespace s2d::robot
