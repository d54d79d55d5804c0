// Maps the simulator's ground truth onto a trial's time. Truth carries only the simulator's wall-clock
// stamp_ns; telemetry carries both the agent's stamp_ns and the trial time t_s of the iteration. Each
// telemetry pair bounds the offset trial_time - wall_time from below (publishing happens after the
// iteration), so the best estimate is the largest such offset among the pairs of the last second
// (a window, so slow drift between the two clocks is followed). A pair whose offset differs from the
// estimate by more than kStepS is a step of the wall clocks (NTP, an operator, `date -s`): the window
// restarts from it, and the offset before the step is kept, so a truth sample stamped before the step
// that arrives after it maps through the offset of its own side (the one that puts it nearer the latest
// iteration: truth is published within a fraction of a second of its stamp).
#pragma once
#include <cstdint>
#include <deque>
#include <optional>

namespace s2d::console {

class TruthClock {
 public:
  // One telemetry iteration: its trial time and when the agent published it.
  void add_telemetry(double t_s, std::int64_t stamp_ns);
  // The trial time at wall-clock stamp_ns, or nullopt before the first telemetry.
  std::optional<double> trial_time_s(std::int64_t stamp_ns) const;

 private:
  struct Pair {
    double t_s;             // trial time of the iteration, s
    std::int64_t stamp_ns;  // agent wall clock when published
    double offset_s;        // t_s - (stamp_ns - ref_ns_) * 1e-9
  };
  static constexpr double kWindowS = 1.0;
  static constexpr double kStepS = 0.25;  // publish latency never moves the offset this far
  std::int64_t ref_ns_ = 0;  // first stamp, so offsets stay small and exact in a double
  std::deque<Pair> window_;  // decreasing offset_s; the front is the best estimate
  std::optional<double> before_step_offset_s_;  // the estimate before the last wall-clock step
  double latest_t_s_ = 0.0;                     // trial time of the latest iteration
};

}  // namespace s2d::console
