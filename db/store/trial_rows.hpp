// Internal to db/: writing a trial's own row (start, progress counters, end) and reading it back.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/store/records.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/writer_identity.hpp"

namespace s2d::db::rows {

// Checks the spec against the store's vocabularies (kind, campaign, JSON) with messages naming the
// value, then inserts the trial as 'running' and, with a campaign, its cell membership.
// Call inside a transaction.
std::int64_t insert_trial(const sql::Connection& c, const TrialSpec& spec, std::int64_t start_utc_ns,
                          const WriterIdentity* writer);

// A trial may join a predicted cell only if it starts after every prediction for that cell was
// registered; otherwise the prediction was not made before its data. Throws ConfigError naming both.
void require_start_after_predictions(const sql::Connection& c, std::int64_t campaign_id,
                                     const std::string& campaign, const std::string& cell_key,
                                     std::int64_t start_utc_ns);

// Absolute per-stream counters, written in the same transaction as the rows they count. Prepared once
// (the recorder writes them in every commit).
class CountsUpdate {
 public:
  explicit CountsUpdate(const sql::Connection& c);
  void write(std::int64_t trial_id, const StreamCounts& rows, const StreamCounts& dropped,
             const StreamCounts& rejected);

 private:
  sql::Statement st_;
};
void write_counts(const sql::Connection& c, std::int64_t trial_id, const StreamCounts& rows,
                  const StreamCounts& dropped, const StreamCounts& rejected);

void end_trial(const sql::Connection& c, std::int64_t trial_id, TrialStatus status, const std::string& note,
               std::optional<std::int64_t> end_utc_ns  /* none: interrupted */);

// The trial's row, or nullopt.
std::optional<TrialInfo> read_trial(const sql::Connection& c, std::int64_t trial_id);
std::vector<TrialInfo> read_trials(const sql::Connection& c);

std::vector<std::string> trial_kinds(const sql::Connection& c);

}  // namespace s2d::db::rows
