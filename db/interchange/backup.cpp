// A consistent copy of the whole store through SQLite's online backup API. The source is opened
// read-only; the copy is built under a temporary name and renamed only when complete, so a failed
// backup leaves neither a partial copy nor any change to the source.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "db/interchange/export.hpp"
#include "db/schema/schema.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db {

void backup_store(const std::string& db_path, const std::string& copy_path) {
  namespace fs = std::filesystem;
  if (fs::exists(copy_path))
    throw ConfigError(fmt::format("{}: already exists; choose a new name", copy_path));
  sql::Connection src(db_path, sql::OpenMode::read_only);
  checked_schema_version(src);
  const std::string tmp = copy_path + ".tmp";
  std::remove(tmp.c_str());
  {
    sqlite3* dst = nullptr;
    int rc = sqlite3_open_v2(tmp.c_str(), &dst, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc != SQLITE_OK) {
      sqlite3_close(dst);
      std::remove(tmp.c_str());
      throw StoreError(fmt::format("{}: cannot create the copy: {}", copy_path, sqlite3_errstr(rc)));
    }
    // One step copies every page under a single read transaction: a snapshot, even while a recorder
    // commits (WAL readers do not block the writer).
    sqlite3_backup* b = sqlite3_backup_init(dst, "main", src.get(), "main");
    rc = b ? sqlite3_backup_step(b, -1) : sqlite3_errcode(dst);
    if (b) sqlite3_backup_finish(b);
    std::string msg = rc == SQLITE_DONE ? "" : sqlite3_errmsg(dst);
    sqlite3_close(dst);
    if (rc != SQLITE_DONE) {
      std::remove(tmp.c_str());
      throw StoreError(fmt::format("{}: backup of {} failed: {} ({})", copy_path, db_path, msg, rc));
    }
  }
  std::error_code ec;
  fs::rename(tmp, copy_path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw StoreError(fmt::format("{}: cannot finish the copy: {}", copy_path, ec.message()));
  }
}

}  // namespace s2d::db
