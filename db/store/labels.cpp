// TrialStore's labels: several sources side by side, revisions instead of overwrites, outcomes
// checked against the trial kind's list kept in the store itself (table `outcomes`).
#include <fmt/format.h>

#include <algorithm>

#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

const char* kLabelColumns = "id, trial_id, source, coder, revision, outcome, labelled_utc_ns, note";

Label label_from_row(const sql::Statement& st) {
  Label l;
  l.id = st.integer(0);
  l.trial_id = st.integer(1);
  l.source = st.text(2);
  l.coder = st.text(3);
  l.revision = static_cast<int>(st.integer(4));
  l.outcome = st.text(5);
  l.labelled_utc_ns = st.integer(6);
  l.note = st.text(7);
  return l;
}

std::vector<std::string> column_strings(const sql::Connection& c, const char* query, const std::string& arg) {
  sql::Statement st(c, query);
  if (!arg.empty()) st.bind(1, arg);
  std::vector<std::string> out;
  while (st.step()) out.push_back(st.text(0));
  return out;
}

}  // namespace

std::vector<std::string> TrialStore::outcomes(const std::string& kind) const {
  return column_strings(impl_->conn, "SELECT outcome FROM outcomes WHERE kind = ? ORDER BY rowid", kind);
}

Label TrialStore::add_label(std::int64_t trial_id, const std::string& source, const std::string& coder,
                            const std::string& outcome, const std::string& note) {
  impl_->require_writable("add a label");
  const auto& c = impl_->conn;
  const TrialInfo t = trial(trial_id);
  auto sources = column_strings(c, "SELECT source FROM label_sources ORDER BY rowid", "");
  if (std::find(sources.begin(), sources.end(), source) == sources.end()) {
    throw ConfigError(fmt::format("label source '{}' is not one of: {}", source, fmt::join(sources, ", ")));
  }
  auto allowed = outcomes(t.kind);
  if (std::find(allowed.begin(), allowed.end(), outcome) == allowed.end()) {
    throw ConfigError(fmt::format("outcome '{}' is not valid for a {} trial (one of: {})", outcome, t.kind,
                                  fmt::join(allowed, ", ")));
  }
  if (source == "blind_coder" && coder.empty()) {
    throw ConfigError("a blind_coder label needs the coder's name (several coders are kept apart)");
  }
  sql::Transaction tx(c);
  sql::Statement rev(c,
                     "SELECT coalesce(max(revision), 0) + 1 FROM labels WHERE trial_id = ? AND source = ? "
                     "AND coder = ?");
  rev.bind(1, trial_id).bind(2, source).bind(3, coder);
  rev.step();
  Label l;
  l.trial_id = trial_id;
  l.source = source;
  l.coder = coder;
  l.revision = static_cast<int>(rev.integer(0));
  l.outcome = outcome;
  l.labelled_utc_ns = now_utc_ns();
  l.note = note;
  sql::Statement ins(c,
                     "INSERT INTO labels (trial_id, source, coder, revision, outcome, labelled_utc_ns, note) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, l.trial_id).bind(2, l.source).bind(3, l.coder).bind(4, l.revision).bind(5, l.outcome);
  ins.bind(6, l.labelled_utc_ns).bind(7, l.note).run();
  l.id = sqlite3_last_insert_rowid(c.get());
  tx.commit();
  return l;
}

std::vector<Label> TrialStore::labels(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn,
                    fmt::format("SELECT {} FROM labels WHERE trial_id = ? ORDER BY id", kLabelColumns));
  st.bind(1, trial_id);
  std::vector<Label> out;
  while (st.step()) out.push_back(label_from_row(st));
  return out;
}

std::vector<Label> TrialStore::current_labels(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn,
                    fmt::format("SELECT {} FROM labels l WHERE trial_id = ? AND revision = "
                                "(SELECT max(revision) FROM labels r WHERE r.trial_id = l.trial_id "
                                "AND r.source = l.source AND r.coder = l.coder) ORDER BY id",
                                kLabelColumns));
  st.bind(1, trial_id);
  std::vector<Label> out;
  while (st.step()) out.push_back(label_from_row(st));
  return out;
}

}  // namespace s2d::db
