#include "console/app/export_actions.hpp"

#include <fmt/format.h>

#include <ctime>
#include <filesystem>

#include "db/interchange/export.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::string store_stem(const AppState& s) {
  const std::filesystem::path p(s.db_path);
  return (p.parent_path() / p.stem()).string();
}

}  // namespace

std::size_t export_visible_csv(AppState& s, const std::string& path) {
  if (!s.selected_trial) throw ConfigError("export-csv: no trial is open (select one first)");
  const auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
  const std::size_t n = db::export_telemetry_csv(store, *s.selected_trial, {s.view.min, s.view.max}, path);
  s.status = fmt::format("exported {} telemetry rows of trial {} ({:.3f}..{:.3f} s) to {}", n, *s.selected_trial,
                         s.view.min, s.view.max, path);
  s.status_error = false;
  return n;
}

void backup_store_copy(AppState& s, const std::string& path) {
  db::backup_store(s.db_path, path);
  s.status = fmt::format("backed up the store to {}", path);
  s.status_error = false;
}

std::string default_csv_path(const AppState& s) {
  return fmt::format("{}-trial{}-{:.3f}-{:.3f}.csv", store_stem(s), s.selected_trial.value_or(0), s.view.min,
                     s.view.max);
}

std::string default_backup_path(const AppState& s, std::int64_t utc_ns) {
  const std::time_t secs = static_cast<std::time_t>(utc_ns / 1000000000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  return fmt::format("{}-backup-{}.sqlite", store_stem(s), stamp);
}

}  // namespace s2d::console
