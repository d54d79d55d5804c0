#include "agent/robot/pacer.hpp"

#include <stdexcept>
#include <thread>

namespace s2d::robot {

Pacer::Pacer(SteadyClock::duration period, SteadyClock::duration resync_after, SteadyClock::time_point start)
    : period_(period), resync_after_(resync_after), base_(start) {
  if (period <= SteadyClock::duration::zero()) throw std::invalid_argument("pacer: period must be > 0");
}

SteadyClock::time_point Pacer::next(SteadyClock::time_point now) {
  ++ticks_;
  const auto due = base_ + ticks_ * period_;
  if (now - due > resync_after_) {
    base_ = now;
    ticks_ = 0;
    ++resyncs_;
    return now;
  }
  return due;
}

void Pacer::wait() {
  std::this_thread::sleep_until(next(SteadyClock::now()));
}

}  // namespace s2d::robot
