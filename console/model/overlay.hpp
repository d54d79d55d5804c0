// Overlay: one telemetry channel of N trials on one time axis, each trial shifted so that its first
// event of the alignment kind is at t = 0, grouped (coloured) by a condition. No ImGui, no GL.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "console/model/trial_index.hpp"

namespace s2d::console {

struct OverlayTrace {
  std::int64_t trial_id = 0;
  std::string condition;      // the trial's value of the colour-by condition
  int group = 0;              // index into Overlay::conditions (the colour)
  double align_t_s = 0;       // the alignment event's trial time
  std::vector<double> t_s;    // trial time - align_t_s, s
  std::vector<float> value;   // the channel
};

struct Overlay {
  std::string channel, align, color_by;
  std::vector<OverlayTrace> traces;
  std::vector<std::string> conditions;       // distinct condition values, sorted
  std::vector<std::int64_t> without_event;   // trials that have no event of the alignment kind
  double t_min = 0, t_max = 0;               // span of every trace, relative s
  double view_min = 0, view_max = 0;         // the x range the panel shows, relative s
  double home_min = 0, home_max = 0;         // the range it opened with (reset goes back to it), relative s
  bool y_auto = true;                        // fit y to what is shown; else y_min..y_max (box zoom)
  double y_min = 0, y_max = 1;
};

// The colour-by conditions: cadence, rate, kind, seed, status, campaign.
const std::vector<std::string>& overlay_conditions();

// Reads `channel` (a real telemetry column) of each trial in `rows` from the store and aligns it on
// the first event whose kind is `align`. Throws ConfigError naming the field for an unknown channel
// or condition, or if no trial has the event.
Overlay build_overlay(const std::string& db_path, const std::vector<TrialRow>& rows, const std::string& channel,
                      const std::string& align, const std::string& color_by);

}  // namespace s2d::console
