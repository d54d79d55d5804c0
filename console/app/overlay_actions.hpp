// The overlay action: the trials the browser shows (its filters), one channel aligned on an event.
// A plain function on the state, like actions.hpp; the script line is
// `overlay channel=imu_pitch_deg align=arrival [by=cadence] [t0=-5 t1=10]`.
#pragma once
#include <optional>
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Builds s.overlay from every trial the browser lists under its current filter. `t0`/`t1` set the
// x range relative to the event (default: every trace's whole span). Refused (ConfigError) for a
// bad channel, condition or range, or if no listed trial has the event. Sets the status line.
void show_overlay(AppState& s, const std::string& channel, const std::string& align, const std::string& by,
                  std::optional<double> t0 = std::nullopt, std::optional<double> t1 = std::nullopt);
void clear_overlay(AppState& s);

// The overlay's own view (not linked to the trial's): the same gestures as the time plots.
void overlay_pan(AppState& s, double dt_s);
void overlay_zoom_about(AppState& s, double t_s, double factor);  // span *= factor about t_s
void overlay_zoom(AppState& s, double t0_s, double t1_s);         // x range, relative s
void overlay_zoom_y(AppState& s, double lo, double hi);
void overlay_reset_view(AppState& s);  // back to the range it opened with, y auto

}  // namespace s2d::console
