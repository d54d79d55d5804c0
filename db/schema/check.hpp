// `s2d db check`: is this file an intact trial store? SQLite's own integrity and foreign-key checks,
// then the store's consistency rules: schema objects as the migrations made them (no dropped trigger),
// per-stream counters equal to the rows, label outcomes valid for the trial kind and revisions
// contiguous, ROI blobs that start like their encoding, predictions whose hash chain verifies and that
// precede every trial of their cells. Opens the file read-only and changes nothing.
#pragma once
#include <string>
#include <vector>

namespace s2d::db {

struct CheckReport {
  std::string file;
  int schema_version = 0;
  std::vector<std::string> problems;  // damage or a broken rule: the check fails
  std::vector<std::string> notes;     // worth knowing, not damage (e.g. a trial awaiting 'interrupted')
  bool ok() const { return problems.empty(); }
};

CheckReport check_store(const std::string& path);

}  // namespace s2d::db
