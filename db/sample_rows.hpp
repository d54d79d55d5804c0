// Internal to db/: prepared inserts and range reads of the per-trial streams, built from the column
// descriptors of trace_columns.hpp. Used by the recorder, the import and the store's reads.
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "db/records.hpp"
#include "db/sqlite_util.hpp"
#include "db/trace_columns.hpp"

namespace s2d::db::rows {

inline constexpr double kAllTime = std::numeric_limits<double>::infinity();

// INSERT of one sample row. insert() returns SQLITE_DONE, or the constraint code when the store
// refuses the row (a duplicate or NaN trial time); other errors throw.
template <class Sample>
class SampleInsert {
 public:
  SampleInsert(const sql::Connection& c, const char* table, std::span<const TraceColumn<Sample>> columns);
  // `present` (optional, one flag per column): false binds NULL, for logs without that column.
  int insert(std::int64_t trial_id, const Sample& s, const std::vector<bool>* present = nullptr);

 private:
  std::span<const TraceColumn<Sample>> columns_;
  sql::Statement st_;
};

using TelemetryInsert = SampleInsert<TelemetrySample>;
using TruthInsert = SampleInsert<TruthSample>;
TelemetryInsert telemetry_insert(const sql::Connection& c);
TruthInsert truth_insert(const sql::Connection& c);

class EventInsert {
 public:
  explicit EventInsert(const sql::Connection& c);
  int insert(std::int64_t trial_id, const TrialEvent& e);

 private:
  sql::Statement st_;
};

class FrameInsert {
 public:
  explicit FrameInsert(const sql::Connection& c);
  int insert(std::int64_t trial_id, const RoiFrame& f);

 private:
  sql::Statement st_;
};

// Rows with from_s <= t_s <= to_s, in time order, through the (trial_id, t_s) key.
// Missing values read back as NaN (real columns) or 0 (integer columns).
std::vector<TelemetrySample> read_telemetry(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                            double to_s);
std::vector<TruthSample> read_truth(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                    double to_s);
std::vector<TrialEvent> read_events(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                    double to_s);
std::vector<RoiFrame> read_frames(const sql::Connection& c, std::int64_t trial_id, double from_s, double to_s,
                                  bool with_data);

// The SQL of the reads above, for EXPLAIN QUERY PLAN in tests and checks.
std::vector<std::string> read_statements();

}  // namespace s2d::db::rows
