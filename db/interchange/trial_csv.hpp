// Internal to db/: the CSV layout of one trial's streams, written by the export and read by the import.
// Telemetry and truth columns are the descriptors of trace_columns.hpp; upper_state is written by name
// and read by name or number; times are ISO 8601 UTC. Readers check every value and throw
// ConfigError("file:line: column name: what") on the first bad one.
#pragma once
#include <string>
#include <vector>

#include "db/interchange/csv.hpp"
#include "db/store/records.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db::trial_csv {

std::string telemetry(const std::vector<TelemetrySample>& rows, const std::vector<std::string>& columns);
std::string truth(const std::vector<TruthSample>& rows);
std::string events(const std::vector<TrialEvent>& rows);
std::string labels(const std::vector<Label>& rows);
std::string annotations(const std::vector<Annotation>& rows);

struct TelemetryTable {
  std::vector<TelemetrySample> rows;
  std::vector<bool> present;         // one flag per telemetry column (descriptor order)
  std::vector<std::string> columns;  // the present columns' names, descriptor order
};

// Telemetry of a real robot's log or an export: t_s strictly increasing; the required columns
// (telemetry_column_required) present; others optional; unknown columns refused.
TelemetryTable read_telemetry(const csv::Table& t, const std::string& origin);
std::vector<TruthSample> read_truth(const csv::Table& t, const std::string& origin);
std::vector<TrialEvent> read_events(const csv::Table& t, const std::string& origin);
// Labels keep their source, coder, revision and time; the trial id is filled in by the import.
std::vector<Label> read_labels(const csv::Table& t, const std::string& origin);
std::vector<Annotation> read_annotations(const csv::Table& t, const std::string& origin);
// Frames: t_s, width, height, encoding, file; each file (relative to the CSV's directory) holds the
// encoded image, whose first bytes must match the encoding.
std::vector<RoiFrame> read_frames(const csv::Table& t, const std::string& origin);

// The event kinds the agent and the simulator produce (shared/trace/trace.hpp).
const std::vector<std::string>& known_event_kinds();

}  // namespace s2d::db::trial_csv
