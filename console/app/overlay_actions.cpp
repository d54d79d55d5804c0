#include "console/app/overlay_actions.hpp"

#include <fmt/format.h>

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
  s.status = fmt::format("overlay: {} of {} trials aligned on '{}'{}", o.traces.size(), rows.size(), align,
                         o.without_event.empty() ? "" : fmt::format(" ({} without the event)", o.without_event.size()));
  s.status_error = false;
  s.overlay = std::move(o);
}

void clear_overlay(AppState& s) {
  s.overlay.reset();
}

}  // namespace s2d::console
