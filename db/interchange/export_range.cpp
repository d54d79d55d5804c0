// One trial's telemetry over a time range as CSV: what the console's "Export visible CSV" writes.
#include <fmt/format.h>

#include <filesystem>

#include "db/interchange/csv.hpp"
#include "db/interchange/export.hpp"
#include "db/interchange/trial_csv.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db {

std::size_t export_telemetry_csv(const TrialStore& store, std::int64_t trial_id, TimeRange range,
                                 const std::string& path) {
  (void)store.trial(trial_id);  // names the file and id if there is no such trial
  if (std::filesystem::exists(path)) throw ConfigError(fmt::format("{}: exists; not overwritten", path));
  std::vector<std::string> names;
  for (const auto& c : telemetry_columns()) names.emplace_back(c.name);
  const auto rows = store.telemetry(trial_id, range);
  csv::write_file_atomically(path, trial_csv::telemetry(rows, names));
  return rows.size();
}

}  // namespace s2d::db
