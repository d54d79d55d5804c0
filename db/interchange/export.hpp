// Getting data out of the store: per-trial CSV, a campaign's JSON summary, and a consistent copy of the
// whole file through SQLite's online backup. None of them writes to the store; open it read-only.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "db/store/trial_store.hpp"

namespace s2d::db {

// Writes into `out_dir` (created if missing): telemetry.csv, truth.csv, events.csv, labels.csv,
// annotations.csv, frames.csv with frames/<n>.<jpg|png>, and trial.json (metadata and configuration).
// CSV files have a header row; telemetry.csv carries the trial's telemetry columns only. Each file is
// written whole or not at all. Returns the paths written. Throws StoreError naming the path if the
// place is not writable.
std::vector<std::string> export_trial_csv(const TrialStore& store, std::int64_t trial_id,
                                          const std::string& out_dir);

// The trial's telemetry rows with range.from_s <= t_s <= range.to_s into one CSV file at `path` (which
// must not exist): a header line with every column of telemetry_columns(), then the rows in time
// order, in the same form as export_trial_csv's telemetry.csv (an import reads it back). Written whole
// or not at all. Returns the number of rows written.
std::size_t export_telemetry_csv(const TrialStore& store, std::int64_t trial_id, TimeRange range,
                                 const std::string& path);

// The campaign's trials with cell, status, counters and current labels; per-cell outcome counts per
// label source; and each prediction with what the store proves about it. Pretty-printed JSON.
std::string campaign_summary_json(const TrialStore& store, const std::string& campaign);

// Copies the whole store to `copy_path` (which must not exist) with the online backup API, consistent
// even while a recorder is writing. Written to a temporary name and renamed when complete.
void backup_store(const std::string& db_path, const std::string& copy_path);

}  // namespace s2d::db
