// Internal to db/: prepared inserts and range reads of the per-trial streams, built from the column
// descriptors of trace_columns.hpp. Used by the recorder, the import and the store's reads.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "db/schema/trace_columns.hpp"
#include "db/store/records.hpp"
#include "db/store/sqlite_util.hpp"

namespace s2d::db::rows {

inline constexpr double kAllTime = std::numeric_limits<double>::infinity();

// INSERT of sample rows. insert() returns SQLITE_DONE, or the constraint code when the store
// refuses the row (a duplicate or NaN trial time); other errors throw.
template <class Sample>
class SampleInsert {
 public:
  // Rows per statement in insert_all(): 64, then 8 for the rest, then one by one. One
  // `INSERT ... VALUES (...), (...)` of 64 rows runs ~30% fewer instructions per row than 64
  // single-row statements: no statement start and halt per row, and the b-tree cursor stays at the
  // append point instead of seeking from the root for every row. More than 64 gains < 1%. The 8-row
  // statement serves small commits (50 rows at 500 Hz and 0.1 s), which never fill 64.
  static constexpr std::size_t kRowsPerStatement = 64;
  static constexpr std::size_t kRowsPerSmallStatement = 8;

  SampleInsert(const sql::Connection& c, const char* table, std::span<const TraceColumn<Sample>> columns);
  // `present` (optional, one flag per column): false binds NULL, for logs without that column.
  int insert(std::int64_t trial_id, const Sample& s, const std::vector<bool>* present = nullptr);
  // Inserts `rows` in order, in the statements above. Exactly the rows insert() would refuse are
  // missing; returns how many. The multi-row statements are INSERT OR IGNORE: a refused row is skipped
  // and counted from sqlite3_changes(). With the default ABORT, SQLite keeps a statement journal to undo
  // a half-done statement, copying every page the statement touches; past 64 KiB it spills to a
  // temporary file (5x the write syscalls in all, measured).
  std::size_t insert_all(std::int64_t trial_id, std::span<const Sample> rows);

 private:
  void bind_row(sqlite3_stmt* st, int first_param, std::int64_t trial_id, const Sample& s,
                const std::vector<bool>* present) const;
  // Inserts rows[0, k) with the k-row statement `st` (prepared on first use); returns how many were
  // refused.
  std::size_t insert_rows(std::optional<sql::Statement>& st, std::size_t k, std::int64_t trial_id,
                          const Sample* rows);

  const sql::Connection* c_;
  const char* table_;
  std::span<const TraceColumn<Sample>> columns_;
  sql::Statement st_;
  std::optional<sql::Statement> many_;  // kRowsPerStatement rows; prepared on first use
  std::optional<sql::Statement> few_;   // kRowsPerSmallStatement rows; prepared on first use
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

// Calls fn for each row with from_s <= t_s <= to_s, in time order (one sample in memory at a time).
template <class Sample>
void visit_rows(const sql::Connection& c, const char* table, std::span<const TraceColumn<Sample>> columns,
                std::int64_t trial_id, double from_s, double to_s, const std::function<void(const Sample&)>& fn);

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
