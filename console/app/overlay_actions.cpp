#include "console/app/overlay_actions.hpp"

#include <fmt/format.h>

#include <cmath>

#include "shared/core/error.hpp"

namespace s2d::console {

void show_overlay(AppState& s, const std::string& channel, const std::string& align, const std::string& by,
                  std::optional<double> t0, std::optional<double> t1) {
  if (t0 && t1 && !(*t1 > *t0)) throw ConfigError("overlay: t1: must be greater than t0");
  std::vector<TrialRow> rows;
  for (std::size_t i : browse(s.trials, s.filter, s.sort, s.sort_ascending)) rows.push_back(s.trials[i]);
  if (rows.empty()) throw ConfigError("overlay: the browser lists no trials (loosen its filters)");
  Overlay o = build_overlay(s.db_path, rows, channel, align, by);
  if (t0) o.view_min = *t0;
  if (t1) o.view_max = *t1;
  if (!(o.view_max > o.view_min)) o.view_max = o.view_min + 1;
  o.home_min = o.view_min;
  o.home_max = o.view_max;
  s.status = fmt::format("overlay: {} of {} trials aligned on '{}'{}", o.traces.size(), rows.size(), align,
                         o.without_event.empty() ? "" : fmt::format(" ({} without the event)", o.without_event.size()));
  s.status_error = false;
  s.overlay = std::move(o);
}

void clear_overlay(AppState& s) {
  s.overlay.reset();
}

namespace {
Overlay& shown(AppState& s, const char* what) {
  if (!s.overlay) throw ConfigError(fmt::format("{}: no overlay shown", what));
  return *s.overlay;
}
constexpr double kMinOverlaySpan_s = 1e-3;
}  // namespace

void overlay_pan(AppState& s, double dt_s) {
  Overlay& o = shown(s, "overlay pan");
  if (!std::isfinite(dt_s)) throw ConfigError("overlay pan: dt must be finite");
  o.view_min += dt_s;
  o.view_max += dt_s;
}

void overlay_zoom_about(AppState& s, double t_s, double factor) {
  Overlay& o = shown(s, "overlay zoom");
  if (!std::isfinite(t_s) || !(factor > 0) || !std::isfinite(factor))
    throw ConfigError(fmt::format("overlay zoom: factor {} about {} is not a zoom", factor, t_s));
  const double lo = t_s - (t_s - o.view_min) * factor, hi = t_s + (o.view_max - t_s) * factor;
  if (!(hi - lo > kMinOverlaySpan_s)) return;
  o.view_min = lo;
  o.view_max = hi;
}

void overlay_zoom(AppState& s, double t0_s, double t1_s) {
  Overlay& o = shown(s, "overlay zoom");
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || !(t1_s - t0_s > kMinOverlaySpan_s))
    throw ConfigError(fmt::format("overlay zoom: {}..{} s is not a range", t0_s, t1_s));
  o.view_min = t0_s;
  o.view_max = t1_s;
}

void overlay_zoom_y(AppState& s, double lo, double hi) {
  Overlay& o = shown(s, "overlay zoom");
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw ConfigError(fmt::format("overlay zoom: y {}..{} is not a range", lo, hi));
  o.y_auto = false;
  o.y_min = lo;
  o.y_max = hi;
}

void overlay_reset_view(AppState& s) {
  Overlay& o = shown(s, "overlay reset");
  o.view_min = o.home_min;
  o.view_max = o.home_max;
  o.y_auto = true;
}

}  // namespace s2d::console
