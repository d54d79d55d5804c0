// State lanes (ImPlot's PlotDigital, Foxglove's State Transitions): a state channel as runs of one
// value, each held until the next sample that differs (zero-order hold). Pure.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "console/plot/transform.hpp"

namespace s2d::plot {

struct Run {
  double t0_s = 0, t1_s = 0;  // [t0, t1): the value holds from its first sample to the next change
  int value = 0;
};

// Runs overlapping [x.min, x.max]; the last run ends at the last sample's time. A mask (`valid`, may
// be empty) drops samples where the lane does not apply (value -1 runs are not returned).
std::vector<Run> state_runs(std::span<const double> t, std::span<const std::int16_t> v, Range x);

// Intervals where every channel is above `threshold` (e.g. the all-four-feet dwell), [t0, t1) in
// hold semantics; a run ends at the first sample that breaks it. Over the whole series.
struct Interval {
  double t0_s = 0, t1_s = 0;
};
std::vector<Interval> all_above(std::span<const double> t, std::span<const std::span<const float>> channels,
                                double threshold);

}  // namespace s2d::plot
