// TrialStore's annotations: time intervals of a trial with a kind and free text (Foxglove's Event
// model: "wall contact 12.3-12.9 s").
#include <fmt/format.h>

#include <cmath>

#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {

Annotation TrialStore::add_annotation(std::int64_t trial_id, double t_begin_s, double t_end_s,
                                      const std::string& kind, const std::string& text,
                                      const std::string& author) {
  impl_->require_writable("add an annotation");
  impl_->require_trial(trial_id);
  if (!std::isfinite(t_begin_s) || !std::isfinite(t_end_s) || t_end_s < t_begin_s) {
    throw ConfigError(fmt::format("annotation interval [{}, {}] s is not a finite interval with end >= begin",
                                  t_begin_s, t_end_s));
  }
  if (kind.empty() || kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
    throw ConfigError(fmt::format("annotation kind '{}' must be lower-case letters, digits and '_'", kind));
  }
  Annotation a{0, trial_id, t_begin_s, t_end_s, kind, text, author, now_utc_ns()};
  sql::Statement ins(
      impl_->conn,
      "INSERT INTO annotations (trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, trial_id).bind(2, t_begin_s).bind(3, t_end_s).bind(4, kind).bind(5, text).bind(6, author);
  ins.bind(7, a.created_utc_ns).run();
  a.id = sqlite3_last_insert_rowid(impl_->conn.get());
  return a;
}

std::vector<Annotation> TrialStore::annotations(std::int64_t trial_id) const {
  sql::Statement st(
      impl_->conn,
      "SELECT id, trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns FROM annotations "
      "WHERE trial_id = ? ORDER BY t_begin_s, id");
  st.bind(1, trial_id);
  std::vector<Annotation> out;
  while (st.step()) {
    out.push_back({st.integer(0), st.integer(1), st.real(2), st.real(3), st.text(4), st.text(5), st.text(6),
                   st.integer(7)});
  }
  return out;
}

}  // namespace s2d::db
