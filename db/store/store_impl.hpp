// Internal to db/: what a TrialStore holds. Each db/*.cpp that implements a part of TrialStore
// (labels, campaigns, predictions, ...) works on this connection.
#pragma once
#include <string>
#include <vector>

#include "db/store/sqlite_util.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::db {

struct TrialStore::Impl {
  Impl(const std::string& path, sql::OpenMode mode) : conn(path, mode) {}
  sql::Connection conn;
  bool writable = false;
  int schema_version = 0;
  std::vector<std::int64_t> marked_interrupted;

  void require_writable(const char* what) const;
  void require_trial(std::int64_t trial_id) const;
  std::int64_t campaign_id(const std::string& name) const;  // throws ConfigError if unknown
};

}  // namespace s2d::db
