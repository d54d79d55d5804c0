#include "db/store/sample_rows.hpp"

#include <fmt/format.h>

#include <cmath>

namespace s2d::db::rows {
namespace {

// INSERT of one row, or `INSERT OR IGNORE` of `n_rows` rows: "... VALUES (?, ?, ...), (?, ?, ...)".
template <class Sample>
std::string insert_sql(const char* table, std::span<const TraceColumn<Sample>> columns, std::size_t n_rows) {
  std::string names = "trial_id", row = "(?";
  for (const auto& col : columns) {
    names += fmt::format(", {}", col.name);
    row += ", ?";
  }
  row += ")";
  std::string sql =
      fmt::format("INSERT {}INTO {} ({}) VALUES {}", n_rows > 1 ? "OR IGNORE " : "", table, names, row);
  for (std::size_t i = 1; i < n_rows; ++i) sql += ", " + row;
  return sql;
}

template <class Sample>
std::string select_sql(const char* table, std::span<const TraceColumn<Sample>> columns) {
  std::string names;
  for (const auto& col : columns) names += fmt::format("{}{}", names.empty() ? "" : ", ", col.name);
  return fmt::format("SELECT {} FROM {} WHERE trial_id = ? AND t_s BETWEEN ? AND ? ORDER BY t_s", names,
                     table);
}

const char* kEventsSelect =
    "SELECT t_s, kind, detail FROM events WHERE trial_id = ? AND t_s BETWEEN ? AND ? ORDER BY t_s, id";
const char* kFramesSelect =
    "SELECT t_s, width, height, encoding, CASE WHEN ? THEN data END FROM roi_frames "
    "WHERE trial_id = ? AND t_s BETWEEN ? AND ? ORDER BY t_s";

template <class Sample>
std::vector<Sample> read_samples(const sql::Connection& c, const char* table,
                                 std::span<const TraceColumn<Sample>> columns, std::int64_t trial_id,
                                 double from_s, double to_s) {
  std::vector<Sample> out;
  visit_rows<Sample>(c, table, columns, trial_id, from_s, to_s, [&](const Sample& s) { out.push_back(s); });
  return out;
}

}  // namespace

template <class Sample>
void visit_rows(const sql::Connection& c, const char* table, std::span<const TraceColumn<Sample>> columns,
                std::int64_t trial_id, double from_s, double to_s, const std::function<void(const Sample&)>& fn) {
  sql::Statement st(c, select_sql(table, columns));
  st.bind(1, trial_id).bind(2, from_s).bind(3, to_s);
  while (st.step()) {
    Sample s{};
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const int col = static_cast<int>(i);
      double v = 0.0;
      if (st.is_null(col)) {
        v = columns[i].type == ColumnType::real ? std::nan("") : 0.0;
      } else if (columns[i].type == ColumnType::real || columns[i].type == ColumnType::time_s) {
        v = st.real(col);
      } else {
        v = static_cast<double>(st.integer(col));
      }
      columns[i].set(s, v);
    }
    fn(s);
  }
}
template void visit_rows<TelemetrySample>(const sql::Connection&, const char*,
                                          std::span<const TraceColumn<TelemetrySample>>, std::int64_t, double,
                                          double, const std::function<void(const TelemetrySample&)>&);
template void visit_rows<TruthSample>(const sql::Connection&, const char*, std::span<const TraceColumn<TruthSample>>,
                                      std::int64_t, double, double, const std::function<void(const TruthSample&)>&);

template <class Sample>
SampleInsert<Sample>::SampleInsert(const sql::Connection& c, const char* table,
                                   std::span<const TraceColumn<Sample>> columns)
    : c_(&c), table_(table), columns_(columns), st_(c, insert_sql(table, columns, 1)) {}

template <class Sample>
void SampleInsert<Sample>::bind_row(sqlite3_stmt* st, int first_param, std::int64_t trial_id, const Sample& s,
                                    const std::vector<bool>* present) const {
  sqlite3_bind_int64(st, first_param, trial_id);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const int p = first_param + 1 + static_cast<int>(i);
    if (present && !(*present)[i]) {
      sqlite3_bind_null(st, p);
      continue;
    }
    const double v = columns_[i].get(s);
    if (columns_[i].type == ColumnType::real || columns_[i].type == ColumnType::time_s) {
      sqlite3_bind_double(st, p, v);  // NaN becomes NULL
    } else {
      sqlite3_bind_int64(st, p, static_cast<std::int64_t>(v));
    }
  }
}

template <class Sample>
int SampleInsert<Sample>::insert(std::int64_t trial_id, const Sample& s, const std::vector<bool>* present) {
  sqlite3_stmt* st = st_.get();
  bind_row(st, 1, trial_id, s, present);
  int rc = sqlite3_step(st);
  sqlite3_reset(st);
  if (rc != SQLITE_DONE && (rc & 0xff) != SQLITE_CONSTRAINT) st_.fail(rc);
  return rc;
}

template <class Sample>
std::size_t SampleInsert<Sample>::insert_rows(std::optional<sql::Statement>& st, std::size_t k,
                                              std::int64_t trial_id, const Sample* rows) {
  if (!st) st.emplace(*c_, insert_sql(table_, columns_, k));
  const int params_per_row = static_cast<int>(columns_.size()) + 1;
  for (std::size_t j = 0; j < k; ++j)
    bind_row(st->get(), 1 + static_cast<int>(j) * params_per_row, trial_id, rows[j], nullptr);
  const int rc = sqlite3_step(st->get());
  sqlite3_reset(st->get());
  if (rc != SQLITE_DONE) st->fail(rc);
  return k - static_cast<std::size_t>(sqlite3_changes(c_->get()));
}

template <class Sample>
std::size_t SampleInsert<Sample>::insert_all(std::int64_t trial_id, std::span<const Sample> rows) {
  std::size_t refused = 0;
  std::size_t i = 0;
  for (; i + kRowsPerStatement <= rows.size(); i += kRowsPerStatement)
    refused += insert_rows(many_, kRowsPerStatement, trial_id, &rows[i]);
  for (; i + kRowsPerSmallStatement <= rows.size(); i += kRowsPerSmallStatement)
    refused += insert_rows(few_, kRowsPerSmallStatement, trial_id, &rows[i]);
  for (; i < rows.size(); ++i) refused += insert(trial_id, rows[i]) != SQLITE_DONE ? 1 : 0;
  return refused;
}

template class SampleInsert<TelemetrySample>;
template class SampleInsert<TruthSample>;

TelemetryInsert telemetry_insert(const sql::Connection& c) {
  return TelemetryInsert(c, "telemetry", telemetry_columns());
}
TruthInsert truth_insert(const sql::Connection& c) {
  return TruthInsert(c, "truth", truth_columns());
}

EventInsert::EventInsert(const sql::Connection& c)
    : st_(c, "INSERT INTO events (trial_id, t_s, kind, detail) VALUES (?, ?, ?, ?)") {}

int EventInsert::insert(std::int64_t trial_id, const TrialEvent& e) {
  st_.bind(1, trial_id).bind(2, e.t_s).bind(3, std::string(to_string(e.kind))).bind(4, e.detail);
  int rc = st_.step_rc();
  sqlite3_reset(st_.get());
  if (rc != SQLITE_DONE && (rc & 0xff) != SQLITE_CONSTRAINT) st_.fail(rc);
  return rc;
}

FrameInsert::FrameInsert(const sql::Connection& c)
    : st_(c,
          "INSERT INTO roi_frames (trial_id, t_s, width, height, encoding, data) VALUES (?, ?, ?, ?, ?, ?)") {
}

int FrameInsert::insert(std::int64_t trial_id, const RoiFrame& f) {
  st_.bind(1, trial_id).bind(2, f.t_s).bind(3, f.width).bind(4, f.height).bind(5, f.encoding);
  st_.bind_blob(6, f.data.data(), f.data.size());
  int rc = st_.step_rc();
  sqlite3_reset(st_.get());
  if (rc != SQLITE_DONE && (rc & 0xff) != SQLITE_CONSTRAINT) st_.fail(rc);
  return rc;
}

std::vector<TelemetrySample> read_telemetry(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                            double to_s) {
  return read_samples(c, "telemetry", telemetry_columns(), trial_id, from_s, to_s);
}

std::vector<TruthSample> read_truth(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                    double to_s) {
  return read_samples(c, "truth", truth_columns(), trial_id, from_s, to_s);
}

std::vector<TrialEvent> read_events(const sql::Connection& c, std::int64_t trial_id, double from_s,
                                    double to_s) {
  sql::Statement st(c, kEventsSelect);
  st.bind(1, trial_id).bind(2, from_s).bind(3, to_s);
  std::vector<TrialEvent> out;
  while (st.step()) out.push_back(event_from_text(st.real(0), st.text(1), st.text(2)));
  return out;
}

std::vector<RoiFrame> read_frames(const sql::Connection& c, std::int64_t trial_id, double from_s, double to_s,
                                  bool with_data) {
  sql::Statement st(c, kFramesSelect);
  st.bind(1, with_data ? 1 : 0).bind(2, trial_id).bind(3, from_s).bind(4, to_s);
  std::vector<RoiFrame> out;
  while (st.step()) {
    RoiFrame f;
    f.t_s = st.real(0);
    f.width = static_cast<int>(st.integer(1));
    f.height = static_cast<int>(st.integer(2));
    f.encoding = st.text(3);
    if (with_data) f.data = st.blob(4);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::string> read_statements() {
  return {select_sql("telemetry", telemetry_columns()), select_sql("truth", truth_columns()), kEventsSelect,
          kFramesSelect};
}

}  // namespace s2d::db::rows
