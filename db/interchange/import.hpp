// Bringing a real robot's per-iteration logs (or an s2d export) into the store as one trial, so it is
// labelled and analysed like a simulated one. Files are CSV with a header row whose column names are
// the TelemetrySample fields (db/schema/trace_columns.hpp); t_s, imu_pitch_deg and foot_force_fr/fl/rr/rl
// are required, other columns may be absent (stored as missing, never as zero). Unknown columns and
// malformed values are refused with the file, line and column. The import is one transaction: all or
// nothing.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "db/store/records.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::db {

struct ImportRequest {
  std::string telemetry_csv;    // required: one row per control-loop iteration
  std::string truth_csv;        // optional ("" = none): simulator ground truth, every column but the foot positions
  std::string events_csv;       // optional: t_s, kind, detail
  std::string labels_csv;       // optional: source, coder, revision, outcome, labelled_utc, note
  std::string annotations_csv;  // optional: t_begin_s, t_end_s, kind, text, author, created_utc
  std::string frames_csv;       // optional: t_s, width, height, encoding, file (images beside it)
  TrialSpec spec;               // kind, origin, configuration, seed, versions, campaign cell
  std::optional<std::int64_t> start_utc_ns;  // when the trial ran; default: the time of the import
  TrialStatus status = TrialStatus::finished;
};

// Returns the new trial's id. Throws ConfigError naming the file, line and column of the first bad value.
std::int64_t import_trial_csv(TrialStore& store, const ImportRequest& request);

}  // namespace s2d::db
