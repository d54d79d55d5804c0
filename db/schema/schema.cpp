#include "db/schema/schema.hpp"

#include <fmt/format.h>

#include <vector>

#include "db/store/sample_chunks.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db {

int checked_schema_version(const sql::Connection& c) {
  int version = 0;
  std::int64_t app_id = 0;
  std::int64_t n_objects = 0;
  try {
    version = static_cast<int>(sql::query_int(c, "PRAGMA user_version"));
    app_id = sql::query_int(c, "PRAGMA application_id");
    n_objects = sql::query_int(c, "SELECT count(*) FROM sqlite_schema");
  } catch (const StoreError& e) {
    // SQLITE_NOTADB and friends: say what the file is not, keep SQLite's reason.
    throw ConfigError(fmt::format("{}: not a readable SQLite trial store ({})", c.file(), e.what()));
  }
  if (app_id != kApplicationId && (version != 0 || n_objects != 0)) {
    throw ConfigError(fmt::format("{}: not an s2d trial store (SQLite application_id {:#x}, expected {:#x})",
                                  c.file(), app_id, kApplicationId));
  }
  if (version > kSchemaVersion) {
    throw ConfigError(fmt::format(
        "{}: trial store schema version {} is newer than this s2d supports (version {}); use a newer s2d",
        c.file(), version, kSchemaVersion));
  }
  return version;
}

void migrate(const sql::Connection& c, int target) {
  int version = checked_schema_version(c);
  if (target > kSchemaVersion || target < version) {
    throw StoreError(fmt::format("{}: cannot migrate schema version {} to {}", c.file(), version, target));
  }
  for (int v = version + 1; v <= target; ++v) {
    sql::Transaction tx(c);
    // Re-read inside the write lock: another process may have migrated meanwhile.
    int now = static_cast<int>(sql::query_int(c, "PRAGMA user_version"));
    if (now >= v) continue;
    c.exec(migration_sql(v), fmt::format("migrate schema to version {}", v));
    if (v == kSchemaVersion && version < kFootPositionsVersion) {
      // Chunks are built with today's column descriptors, so only once the tables have every column
      // (the last step): v4 introduced them, v5 added truth columns. Every trial that can get no more
      // rows gets its chunks (again); a running one gets them when it ends or when a reopen marks it
      // interrupted. A migration to an older target (tests) leaves the chunks to this step.
      sql::Statement ended(c, "SELECT id FROM trials WHERE status <> 'running' ORDER BY id");
      std::vector<std::int64_t> ids;
      while (ended.step()) ids.push_back(ended.integer(0));
      for (auto id : ids) chunks::write_trial_chunks(c, id);
    }
    c.exec(fmt::format("PRAGMA user_version = {}", v), "set schema version");
    tx.commit();
  }
}

}  // namespace s2d::db
