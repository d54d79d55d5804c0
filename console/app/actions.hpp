// Every user action as a plain function on the application state. The UI calls these on clicks and
// keys, scripts call them from their lines, tests call them directly. An action that cannot be done
// throws ConfigError with the reason (the UI shows it in the status line; a script names the line).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Opens the store (creating an empty one if missing) and loads the layouts. Throws ConfigError.
AppState open_app(const std::string& db_path, const std::string& layout_dir);

void refresh_trials(AppState& s);
// Opens trial `id` (loading continues in the background), switches to its kind's layout unless the
// user chose one, shows the whole trial once loaded and puts the cursor at its start.
void select_trial(AppState& s, std::int64_t id);
void wait_loaded(AppState& s);  // until the opened trial has loaded (scripts, screenshots, tests)
// Once per frame: applies a pending fit when the trial finished loading.
void on_frame(AppState& s);

void set_cursor(AppState& s, double t_s);
void set_cursor2(AppState& s, std::optional<double> t_s);  // nullopt clears it
void zoom(AppState& s, double t0_s, double t1_s);          // linked: every panel
void zoom_about(AppState& s, double t_s, double factor);   // span *= factor, t_s stays in place
void pan(AppState& s, double dt_s);
void fit(AppState& s);  // whole trial, every panel's y back to auto
void set_panel_y(AppState& s, const std::string& panel, double lo, double hi);
void set_panel_auto(AppState& s, const std::string& panel);

void set_layout(AppState& s, const std::string& name);
void set_panel_visible(AppState& s, const std::string& panel, bool visible);
// Saves the current layout (with the user's changes) as `name` in the layout folder (or to `path`
// if it ends in .json) and adds it to the library. Returns the file written.
std::string save_layout(AppState& s, const std::string& name_or_path);

void set_filter(AppState& s, const TrialFilter& f);
void set_sort(AppState& s, SortKey key, bool ascending);
void quit(AppState& s);

// The layout a trial kind opens with: the first (by name) listing the kind, else `stair`.
std::string layout_for_kind(const AppState& s, const std::string& kind);
// Trial time extent shown by fit(): loaded telemetry, or the recording's wall duration while loading.
plot::Range trial_extent(const AppState& s);

}  // namespace s2d::console
