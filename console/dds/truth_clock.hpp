// Maps the simulator's ground truth onto a trial's time. Truth carries only the simulator's wall-clock
// stamp_ns; telemetry carries both the agent's stamp_ns and the trial time t_s of the iteration. Each
// telemetry pair bounds the offset trial_time - wall_time from below (publishing happens after the
// iteration), so the best estimate is the largest such offset among the pairs of the last second
// (a window, so slow drift between the two clocks is followed).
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
  std::int64_t ref_ns_ = 0;  // first stamp, so offsets stay small and exact in a double
  std::deque<Pair> window_;  // decreasing offset_s; the front is the best estimate
};

}  // namespace s2d::console
