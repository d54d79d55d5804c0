// The columns of the per-iteration streams, one descriptor per field of TelemetrySample and
// TruthSample (shared/trace/trace.hpp). The same names are the SQLite columns, the CSV header of an
// export and what an import of a robot's log must use, so the three can never drift apart.
#pragma once
#include <span>
#include <string_view>

#include "shared/trace/trace.hpp"

namespace s2d::db {

enum class ColumnType {
  time_s,       // the trial-time key, double, never missing
  real,         // a float field; NaN is stored as NULL and read back as NaN
  integer,      // an integer field in [min, max]
  upper_state,  // UpperState: stored as its number, written to CSV by name
};

template <class Sample>
struct TraceColumn {
  const char* name;
  ColumnType type;
  int min;  // integer range, inclusive (integer and upper_state only)
  int max;
  double (*get)(const Sample&);  // every field's value is exact as a double
  void (*set)(Sample&, double);
};

std::span<const TraceColumn<TelemetrySample>> telemetry_columns();
std::span<const TraceColumn<TruthSample>> truth_columns();

// Index of a column by name, or -1.
template <class Sample>
int column_index(std::span<const TraceColumn<Sample>> columns, std::string_view name) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (name == columns[i].name) return static_cast<int>(i);
  }
  return -1;
}

// Telemetry columns a robot's log must carry to be imported: time, pitch and the four foot forces,
// what the paper's overshoot criterion reads (Section 5.4). The rest may be absent.
bool telemetry_column_required(std::string_view name);

// Truth columns a truth CSV may lack: the foot positions, which exports from stores that did not
// record them do not carry. Missing ones read as NaN (not recorded), never 0.
bool truth_column_optional(std::string_view name);

}  // namespace s2d::db
