// The safety supervisor's abort rule (safety::abort_check: e-stop, stop, lost heartbeat, stale
// rt/lowstate) run on its own thread at the robot stream's pace, whatever the imposed loop rate: at
// 15 Hz a check once per navigation iteration notices a vanished robot up to a period late. The watch
// wakes every `period_s` (250 Hz) and also exactly when the lowstate or heartbeat limit would expire, so
// StopMove goes out as the limit passes. Once it trips it sends StopMove itself and from then on lets
// only StopMove through: the control loop sends every command through send(), so a Move decided just
// before the trip can never follow the stop. The loop reads tripped() to end the trial with the reason.
#pragma once
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "agent/robot/clock.hpp"
#include "agent/robot/robot_backend.hpp"
#include "agent/safety/safety_params.hpp"
#include "shared/trace/events.hpp"

namespace s2d::runtime {

struct ControlInputs;

struct SafetyTrip {
  EventReason cause = EventReason::none;
  std::string text;            // the reason, with the age that tripped it
  double stop_sent_s = -1.0;   // when StopMove went out (agent steady clock, s)
  double lowstate_rx_s = -1.0; // the last accepted rt/lowstate before it (agent steady clock, s)
};

class SafetyWatch {
 public:
  SafetyWatch(robot::RobotBackend& backend, const safety::SafetyParams& params, const ControlInputs& controls,
              double period_s = 0.004);
  ~SafetyWatch();  // stop()
  SafetyWatch(const SafetyWatch&) = delete;
  SafetyWatch& operator=(const SafetyWatch&) = delete;

  void start();
  void stop();
  // The control loop's command to the robot: sent unless the watch has tripped (then only StopMove).
  void send(const SportCommand& c);
  std::optional<SafetyTrip> tripped() const;
  // Sleeps until `due` or until the watch trips, whichever comes first (the control loop's pause).
  void wait_until(robot::SteadyClock::time_point due);

 private:
  void run();

  robot::RobotBackend& backend_;
  safety::SafetyParams params_;
  const ControlInputs& controls_;
  double period_s_;
  mutable std::mutex m_;
  std::condition_variable wake_;  // the watch's own sleep (stop) and the loop's pause (trip)
  bool running_ = false;
  std::optional<SafetyTrip> trip_;
  std::thread thread_;
};

}  // namespace s2d::runtime
