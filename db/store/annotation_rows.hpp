// Internal to db/: writing one annotation revision row, shared by TrialStore and the import (which
// writes a trial's annotations inside its own transaction).
#pragma once
#include "db/store/records.hpp"
#include "db/store/sqlite_util.hpp"

namespace s2d::db::annotation_rows {

// Checks the interval and the kind; throws ConfigError naming the value.
void validate(double t_begin_s, double t_end_s, const std::string& kind);
// Inserts `a` as a new row (a.revision_id and, for revision 1, a.id are set to the new row's id).
// Call inside a transaction: the new id is max(id) + 1.
void insert(const sql::Connection& c, Annotation& a);

}  // namespace s2d::db::annotation_rows
