// Internal to db/: thin RAII wrappers over the SQLite C API. Only db/*.cpp include this header, so
// sqlite3.h never reaches the rest of the project. Every statement is prepared with `?` parameters;
// values are bound, never spliced into SQL text.
#pragma once
#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::db::sql {

enum class OpenMode { read_only, read_write, create };

// One connection. `file` is kept for error messages.
class Connection {
 public:
  Connection(const std::string& file, OpenMode mode);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  sqlite3* get() const { return db_; }
  const std::string& file() const { return file_; }
  // Runs SQL without parameters (DDL, pragmas, BEGIN/COMMIT). Throws StoreError naming `what`.
  void exec(std::string_view sql, std::string_view what) const;
  // "file: what: sqlite message (code)"
  [[noreturn]] void fail(std::string_view what, int rc) const;
  // The connection's settings for recording and editing: WAL, synchronous=NORMAL, foreign keys,
  // a busy timeout so the recorder and an editing connection wait for each other instead of failing.
  void configure_for_writing() const;

 private:
  std::string file_;
  sqlite3* db_ = nullptr;
};

// A prepared statement, reset after each use.
class Statement {
 public:
  Statement(const Connection& c, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binding is 1-based like SQLite's. NaN doubles are stored as NULL (SQLite has no NaN).
  Statement& bind(int i, double v);
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, std::string_view v);
  Statement& bind_blob(int i, const void* data, std::size_t n);
  Statement& bind_null(int i);

  // Steps once: true if a row is available, false when done. Throws StoreError on error.
  bool step();
  // Steps to completion of a statement that returns no rows.
  void run();
  // The raw result code of one step, for callers that handle constraint failures themselves.
  int step_rc();
  void reset();

  bool is_null(int col) const;
  double real(int col) const;
  std::int64_t integer(int col) const;
  std::string text(int col) const;
  std::vector<std::uint8_t> blob(int col) const;

  [[noreturn]] void fail(int rc) const;
  sqlite3_stmt* get() const { return st_; }

 private:
  const Connection* c_;
  sqlite3_stmt* st_ = nullptr;
  std::string sql_;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back if destroyed uncommitted.
class Transaction {
 public:
  explicit Transaction(const Connection& c);
  ~Transaction();
  void commit();

 private:
  const Connection* c_;
  bool open_ = false;
};

// Single-value helpers for small queries.
std::int64_t query_int(const Connection& c, std::string_view sql);
std::string query_text(const Connection& c, std::string_view sql);
bool table_exists(const Connection& c, std::string_view name);

}  // namespace s2d::db::sql
