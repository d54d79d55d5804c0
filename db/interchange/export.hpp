// Getting data out of the store: per-trial CSV, per-trial MCAP (for Foxglove and PlotJuggler), a
// campaign's JSON summary, and a consistent copy of the whole file through SQLite's online backup. None of
// them writes to the store; open it read-only.
#pragma once
#include <cstddef>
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

struct McapExportOptions {
  std::size_t chunk_bytes = 1u << 20;  // a chunk closes once its records pass this many bytes
};

// What one MCAP export wrote.
struct McapExport {
  std::string path;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t metadata = 0;  // Metadata records
  std::uint64_t bytes = 0;     // file size
};

// Writes one trial as an MCAP file at `path` (JSON channels /telemetry, /truth, /events, /roi,
// /annotations; the trial, its labels and annotations as Metadata records; see db/README.md). Written
// whole under a temporary name and renamed. Throws ConfigError for an unknown trial, StoreError naming
// the path if it cannot be written.
McapExport export_trial_mcap(const TrialStore& store, std::int64_t trial_id, const std::string& path,
                             const McapExportOptions& options = {});

// One MCAP file per trial of the campaign in `out_dir` (created if missing), named by
// mcap_trial_file_name. Throws ConfigError for an unknown campaign.
std::vector<McapExport> export_campaign_mcap(const TrialStore& store, const std::string& campaign,
                                             const std::string& out_dir,
                                             const McapExportOptions& options = {});

// "trial-000012_stair_continuous_30Hz_0.30mps_m16.mcap": the id, then the cell key with every
// character other than letters, digits, '.', '-' and '=' as '_'.
std::string mcap_trial_file_name(std::int64_t trial_id, const std::string& cell_key);

// An MCAP log time: the trial's start (UTC ns) plus trial time t_s rounded to the nanosecond.
std::int64_t mcap_log_time_ns(std::int64_t start_utc_ns, double t_s);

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
