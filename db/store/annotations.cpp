// TrialStore's annotations: time intervals (or points) of a trial with a kind and free text
// (Foxglove's Event model: "wall contact 12.3-12.9 s"), kept as revisions like labels: an edit or a
// removal is a new row, the schema's triggers refuse UPDATE and DELETE.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "db/store/annotation_rows.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace annotation_rows {

void validate(double t_begin_s, double t_end_s, const std::string& kind) {
  if (!std::isfinite(t_begin_s) || !std::isfinite(t_end_s) || t_end_s < t_begin_s) {
    throw ConfigError(fmt::format("annotation interval [{}, {}] s is not a finite interval with end >= begin",
                                  t_begin_s, t_end_s));
  }
  if (kind.empty() || kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
    throw ConfigError(fmt::format("annotation kind '{}' must be lower-case letters, digits and '_'", kind));
  }
}

void insert(const sql::Connection& c, Annotation& a) {
  // The first revision's key is its own id, so the id is chosen here rather than by SQLite.
  const std::int64_t row = sql::query_int(c, "SELECT coalesce(max(id), 0) + 1 FROM annotations");
  if (a.revision == 1) a.id = row;
  a.revision_id = row;
  sql::Statement ins(c,
                     "INSERT INTO annotations (id, annotation_key, revision, trial_id, t_begin_s, t_end_s, kind, "
                     "text, author, created_utc_ns, removed) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, row).bind(2, a.id).bind(3, a.revision).bind(4, a.trial_id).bind(5, a.t_begin_s);
  ins.bind(6, a.t_end_s).bind(7, a.kind).bind(8, a.text).bind(9, a.author).bind(10, a.created_utc_ns);
  ins.bind(11, a.removed ? 1 : 0).run();
}

}  // namespace annotation_rows

namespace {

const char* kColumns =
    "annotation_key, trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns, revision, removed, id";

Annotation from_row(const sql::Statement& st) {
  Annotation a;
  a.id = st.integer(0);
  a.trial_id = st.integer(1);
  a.t_begin_s = st.real(2);
  a.t_end_s = st.real(3);
  a.kind = st.text(4);
  a.text = st.text(5);
  a.author = st.text(6);
  a.created_utc_ns = st.integer(7);
  a.revision = static_cast<int>(st.integer(8));
  a.removed = st.integer(9) != 0;
  a.revision_id = st.integer(10);
  return a;
}

// The latest revision of annotation `id`; ConfigError if there is none.
Annotation latest(const sql::Connection& c, std::int64_t id) {
  sql::Statement st(c, fmt::format("SELECT {} FROM annotations WHERE annotation_key = ? ORDER BY revision DESC "
                                   "LIMIT 1",
                                   kColumns));
  st.bind(1, id);
  if (!st.step()) throw ConfigError(fmt::format("annotation {}: no such annotation in {}", id, c.file()));
  return from_row(st);
}

}  // namespace

Annotation TrialStore::add_annotation(std::int64_t trial_id, double t_begin_s, double t_end_s,
                                      const std::string& kind, const std::string& text,
                                      const std::string& author) {
  impl_->require_writable("add an annotation");
  impl_->require_trial(trial_id);
  annotation_rows::validate(t_begin_s, t_end_s, kind);
  Annotation a;
  a.trial_id = trial_id;
  a.t_begin_s = t_begin_s;
  a.t_end_s = t_end_s;
  a.kind = kind;
  a.text = text;
  a.author = author;
  a.created_utc_ns = now_utc_ns();
  sql::Transaction tx(impl_->conn);
  annotation_rows::insert(impl_->conn, a);
  tx.commit();
  return a;
}

Annotation TrialStore::revise_annotation(std::int64_t id, double t_begin_s, double t_end_s, const std::string& kind,
                                         const std::string& text, const std::string& author) {
  impl_->require_writable("edit an annotation");
  annotation_rows::validate(t_begin_s, t_end_s, kind);
  sql::Transaction tx(impl_->conn);
  Annotation a = latest(impl_->conn, id);
  if (a.removed) throw ConfigError(fmt::format("annotation {}: removed (revision {}); add a new one", id, a.revision));
  a.revision += 1;
  a.t_begin_s = t_begin_s;
  a.t_end_s = t_end_s;
  a.kind = kind;
  a.text = text;
  a.author = author;
  a.created_utc_ns = now_utc_ns();
  annotation_rows::insert(impl_->conn, a);
  tx.commit();
  return a;
}

Annotation TrialStore::remove_annotation(std::int64_t id, const std::string& author) {
  impl_->require_writable("remove an annotation");
  sql::Transaction tx(impl_->conn);
  Annotation a = latest(impl_->conn, id);
  if (a.removed) throw ConfigError(fmt::format("annotation {}: already removed (revision {})", id, a.revision));
  a.revision += 1;
  a.removed = true;  // interval, kind and text stay those of the revision it removes
  a.author = author;
  a.created_utc_ns = now_utc_ns();
  annotation_rows::insert(impl_->conn, a);
  tx.commit();
  return a;
}

std::vector<Annotation> TrialStore::current_annotations(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn,
                    fmt::format("SELECT {} FROM annotations a WHERE trial_id = ? AND removed = 0 AND revision = "
                                "(SELECT max(revision) FROM annotations r WHERE r.annotation_key = a.annotation_key) "
                                "ORDER BY t_begin_s, annotation_key",
                                kColumns));
  st.bind(1, trial_id);
  std::vector<Annotation> out;
  while (st.step()) out.push_back(from_row(st));
  return out;
}

std::vector<Annotation> TrialStore::annotation_history(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn,
                    fmt::format("SELECT {} FROM annotations WHERE trial_id = ? ORDER BY id", kColumns));
  st.bind(1, trial_id);
  std::vector<Annotation> out;
  while (st.step()) out.push_back(from_row(st));
  return out;
}

}  // namespace s2d::db
