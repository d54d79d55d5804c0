#include "agent/runtime/safety_watch.hpp"

#include <algorithm>

#include "agent/runtime/realtime_trial.hpp"
#include "agent/safety/supervisor.hpp"

namespace s2d::runtime {
namespace {

robot::SteadyClock::time_point from_agent_s(double s) {
  return robot::agent_epoch() +
         std::chrono::duration_cast<robot::SteadyClock::duration>(std::chrono::duration<double>(s));
}

// Just past a limit, so the age read on waking exceeds it (the rule is "older than the limit").
constexpr double kPastLimit_s = 0.0002;

}  // namespace

SafetyWatch::SafetyWatch(robot::RobotBackend& backend, const safety::SafetyParams& params,
                         const ControlInputs& controls, double period_s)
    : backend_(backend), params_(params), controls_(controls), period_s_(period_s) {
  if (!(period_s > 0 && period_s <= 0.005))
    throw std::invalid_argument("safety watch period must be in (0, 5] ms (>= 200 Hz)");
}

SafetyWatch::~SafetyWatch() {
  stop();
}

void SafetyWatch::start() {
  std::lock_guard lk(m_);
  if (running_) return;
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void SafetyWatch::stop() {
  {
    std::lock_guard lk(m_);
    running_ = false;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SafetyWatch::send(const SportCommand& c) {
  std::lock_guard lk(m_);  // held while sending: a trip cannot slip between the check and the send
  if (trip_ && c.kind != SportCommandKind::stop_move) return;
  backend_.send(c);
}

std::optional<SafetyTrip> SafetyWatch::tripped() const {
  std::lock_guard lk(m_);
  return trip_;
}

void SafetyWatch::wait_until(robot::SteadyClock::time_point due) {
  std::unique_lock lk(m_);
  wake_.wait_until(lk, due, [&] { return trip_.has_value(); });
}

void SafetyWatch::run() {
  std::unique_lock lk(m_);
  while (running_) {
    lk.unlock();
    const robot::SensorSnapshot snap = backend_.snapshot();
    safety::SupervisorInputs in;
    in.now_s = robot::steady_now_s();
    in.lowstate_rx_s = snap.rx.lowstate_rx_s;
    in.heartbeat_rx_s = controls_.heartbeat_rx_s.load();
    in.estop_latched = controls_.estop.load();
    in.stop_requested = controls_.stop.load();
    if (in.stop_requested) in.stop_by = controls_.stop_by;
    const auto why = safety::abort_check(params_, in);
    lk.lock();
    if (why) {
      backend_.send(SportCommand{});  // StopMove, under the lock send() takes
      trip_ = SafetyTrip{why->cause, why->text, robot::steady_now_s(), in.lowstate_rx_s};
      wake_.notify_all();
      return;
    }
    // Next look: one period on, or just as a limit would pass if that is sooner.
    double next_s = in.now_s + period_s_;
    if (in.lowstate_rx_s >= 0) next_s = std::min(next_s, in.lowstate_rx_s + params_.lowstate_stale_s + kPastLimit_s);
    if (in.heartbeat_rx_s >= 0)
      next_s = std::min(next_s, in.heartbeat_rx_s + params_.heartbeat_timeout_s + kPastLimit_s);
    next_s = std::max(next_s, in.now_s + kPastLimit_s);
    wake_.wait_until(lk, from_agent_s(next_s), [&] { return !running_; });
  }
}

}  // namespace s2d::runtime
