// Getting data out from the console: the selected trial's visible time range as CSV, and the whole
// store as a consistent SQLite copy. Plain actions on the application state, like actions.hpp: the
// menu, a script line (`export-csv FILE.csv`, `backup FILE.sqlite`) and tests call the same functions.
#pragma once
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Writes every telemetry column (db/schema/trace_columns.hpp; a header line) of the selected trial's
// rows with view.min <= t_s <= view.max to `path`, which must not exist. Refused (ConfigError) with no
// trial open. Sets the status line; returns the number of rows written.
std::size_t export_visible_csv(AppState& s, const std::string& path);

// Copies the whole store to `path` (which must not exist) with SQLite's online backup: one snapshot,
// consistent even while a recorder commits. Sets the status line.
void backup_store_copy(AppState& s, const std::string& path);

// The names the menu's buttons write to, beside the store: STORE-trialID-T0-T1.csv and
// STORE-backup-YYYYMMDDTHHMMSSZ.sqlite (`utc_ns`: the time the button was pressed).
std::string default_csv_path(const AppState& s);
std::string default_backup_path(const AppState& s, std::int64_t utc_ns);

}  // namespace s2d::console
