#include "db/store/sqlite_util.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "db/store/store_error.hpp"

namespace s2d::db::sql {

Connection::Connection(const std::string& file, OpenMode mode) : file_(file) {
  if (mode != OpenMode::create && !std::filesystem::exists(file)) {
    throw ConfigError(fmt::format("{}: no such trial store", file));
  }
  int flags = SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;  // one thread per connection
  switch (mode) {
    case OpenMode::read_only:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case OpenMode::read_write:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case OpenMode::create:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("{}: cannot open: {} ({})", file, msg, rc));
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);
  // Defensive mode: SQL cannot corrupt the file through writable_schema and the like.
  sqlite3_db_config(db_, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
  if (mode == OpenMode::read_only) exec("PRAGMA query_only = 1", "open read-only");
}

Connection::~Connection() {
  if (db_) sqlite3_close_v2(db_);
}

void Connection::exec(std::string_view sql, std::string_view what) const {
  char* err = nullptr;
  int rc = sqlite3_exec(db_, std::string(sql).c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw StoreError(fmt::format("{}: {}: {} ({})", file_, what, msg, rc));
  }
}

void Connection::fail(std::string_view what, int rc) const {
  throw StoreError(fmt::format("{}: {}: {} ({})", file_, what, sqlite3_errmsg(db_), rc));
}

void Connection::configure_for_writing() const {
  exec("PRAGMA journal_mode = WAL", "set WAL journal");
  exec("PRAGMA synchronous = NORMAL", "set synchronous=NORMAL");
  exec("PRAGMA foreign_keys = ON", "enable foreign keys");
}

Statement::Statement(const Connection& c, std::string_view sql) : c_(&c), sql_(sql) {
  int rc = sqlite3_prepare_v3(c.get(), sql_.data(), static_cast<int>(sql_.size()), SQLITE_PREPARE_PERSISTENT,
                              &st_, nullptr);
  if (rc != SQLITE_OK) c.fail(fmt::format("prepare `{}`", sql_.substr(0, 60)), rc);
}

Statement::~Statement() {
  sqlite3_finalize(st_);
}

Statement& Statement::bind(int i, double v) {
  int rc = sqlite3_bind_double(st_, i, v);
  if (rc != SQLITE_OK) fail(rc);
  return *this;
}
Statement& Statement::bind(int i, std::int64_t v) {
  int rc = sqlite3_bind_int64(st_, i, v);
  if (rc != SQLITE_OK) fail(rc);
  return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
  int rc = sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) fail(rc);
  return *this;
}
Statement& Statement::bind_blob(int i, const void* data, std::size_t n) {
  int rc = sqlite3_bind_blob64(st_, i, data, n, SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) fail(rc);
  return *this;
}
Statement& Statement::bind_null(int i) {
  int rc = sqlite3_bind_null(st_, i);
  if (rc != SQLITE_OK) fail(rc);
  return *this;
}

int Statement::step_rc() {
  return sqlite3_step(st_);
}

bool Statement::step() {
  int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(rc);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

bool Statement::is_null(int col) const {
  return sqlite3_column_type(st_, col) == SQLITE_NULL;
}
double Statement::real(int col) const {
  return sqlite3_column_double(st_, col);
}
std::int64_t Statement::integer(int col) const {
  return sqlite3_column_int64(st_, col);
}
std::string Statement::text(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(st_, col));
  return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(st_, col))) : std::string();
}
std::vector<std::uint8_t> Statement::blob(int col) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st_, col));
  auto n = static_cast<std::size_t>(sqlite3_column_bytes(st_, col));
  return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}

void Statement::fail(int rc) const {
  std::string msg = sqlite3_errmsg(c_->get());
  sqlite3_reset(st_);
  throw StoreError(fmt::format("{}: `{}`: {} ({})", c_->file(), sql_.substr(0, 60), msg, rc));
}

Transaction::Transaction(const Connection& c) : c_(&c) {
  c.exec("BEGIN IMMEDIATE", "begin transaction");
  open_ = true;
}

Transaction::~Transaction() {
  if (open_) sqlite3_exec(c_->get(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  c_->exec("COMMIT", "commit");
  open_ = false;
}

std::int64_t query_int(const Connection& c, std::string_view sql) {
  Statement st(c, sql);
  return st.step() ? st.integer(0) : 0;
}

std::string query_text(const Connection& c, std::string_view sql) {
  Statement st(c, sql);
  return st.step() ? st.text(0) : std::string();
}

bool table_exists(const Connection& c, std::string_view name) {
  Statement st(c, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?");
  st.bind(1, name);
  return st.step();
}

}  // namespace s2d::db::sql
