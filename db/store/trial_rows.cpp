#include "db/store/trial_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "db/schema/trace_columns.hpp"
#include "db/store/store_error.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db::rows {
namespace {

const char* kTrialSelect =
    "SELECT t.id, t.kind, t.origin, t.config_json, t.seed, t.software_version, t.course_name, "
    "t.start_utc_ns, t.end_utc_ns, t.status, t.status_note, "
    "t.n_telemetry, t.n_truth, t.n_events, t.n_frames, "
    "t.dropped_telemetry, t.dropped_truth, t.dropped_events, t.dropped_frames, "
    "t.rejected_telemetry, t.rejected_truth, t.rejected_events, t.rejected_frames, "
    "t.telemetry_columns, t.imported_utc_ns, c.name, m.cell_key "
    "FROM trials t LEFT JOIN campaign_trials m ON m.trial_id = t.id "
    "LEFT JOIN campaigns c ON c.id = m.campaign_id";

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= s.size()) {
    auto end = s.find(',', begin);
    if (end == std::string::npos) end = s.size();
    out.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

TrialInfo trial_from_row(const sql::Statement& st) {
  TrialInfo t;
  t.id = st.integer(0);
  t.kind = st.text(1);
  t.origin = parse_trial_origin(st.text(2)).value_or(TrialOrigin::simulation);
  t.config_json = st.text(3);
  t.seed = st.integer(4);
  t.software_version = st.text(5);
  t.course_name = st.text(6);
  t.start_utc_ns = st.integer(7);
  if (!st.is_null(8)) t.end_utc_ns = st.integer(8);
  t.status = parse_trial_status(st.text(9)).value_or(TrialStatus::interrupted);
  t.status_note = st.text(10);
  t.rows = {st.integer(11), st.integer(12), st.integer(13), st.integer(14)};
  t.dropped = {st.integer(15), st.integer(16), st.integer(17), st.integer(18)};
  t.rejected = {st.integer(19), st.integer(20), st.integer(21), st.integer(22)};
  if (st.is_null(23)) {
    for (const auto& col : telemetry_columns()) t.telemetry_columns.emplace_back(col.name);
  } else {
    t.telemetry_columns = split_commas(st.text(23));
  }
  if (!st.is_null(24)) t.imported_utc_ns = st.integer(24);
  t.campaign = st.text(25);
  t.cell_key = st.text(26);
  return t;
}

}  // namespace

std::vector<std::string> trial_kinds(const sql::Connection& c) {
  sql::Statement st(c, "SELECT kind FROM trial_kinds ORDER BY rowid");
  std::vector<std::string> out;
  while (st.step()) out.push_back(st.text(0));
  return out;
}

std::int64_t insert_trial(const sql::Connection& c, const TrialSpec& spec, std::int64_t start_utc_ns,
                          const WriterIdentity* writer) {
  auto kinds = trial_kinds(c);
  if (std::find(kinds.begin(), kinds.end(), spec.kind) == kinds.end()) {
    throw ConfigError(
        fmt::format("{}: trial kind '{}' is not one of: {}", c.file(), spec.kind, fmt::join(kinds, ", ")));
  }
  if (!nlohmann::json::accept(spec.config_json)) {
    throw ConfigError(fmt::format("{}: the trial configuration is not valid JSON", c.file()));
  }
  std::int64_t campaign_id = 0;
  if (!spec.campaign.empty()) {
    sql::Statement find(c, "SELECT id FROM campaigns WHERE name = ?");
    find.bind(1, spec.campaign);
    if (!find.step()) throw ConfigError(fmt::format("{}: no campaign named '{}'", c.file(), spec.campaign));
    campaign_id = find.integer(0);
    if (spec.cell_key.empty()) {
      throw ConfigError(
          fmt::format("{}: a trial of campaign '{}' needs a cell key", c.file(), spec.campaign));
    }
  }
  if (campaign_id != 0)
    require_start_after_predictions(c, campaign_id, spec.campaign, spec.cell_key, start_utc_ns);
  sql::Statement ins(c,
                     "INSERT INTO trials (kind, origin, config_json, seed, software_version, course_name, "
                     "start_utc_ns, status, writer_pid, writer_start_ticks, writer_boot_id) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, 'running', ?, ?, ?)");
  ins.bind(1, spec.kind).bind(2, to_string(spec.origin)).bind(3, spec.config_json).bind(4, spec.seed);
  ins.bind(5, spec.software_version).bind(6, spec.course_name).bind(7, start_utc_ns);
  if (writer) {
    ins.bind(8, writer->pid).bind(9, writer->start_ticks).bind(10, writer->boot_id);
  }
  ins.run();
  const std::int64_t id = sqlite3_last_insert_rowid(c.get());
  if (campaign_id != 0) {
    sql::Statement member(c,
                          "INSERT INTO campaign_trials (campaign_id, trial_id, cell_key) VALUES (?, ?, ?)");
    member.bind(1, campaign_id).bind(2, id).bind(3, spec.cell_key).run();
  }
  return id;
}

void require_start_after_predictions(const sql::Connection& c, std::int64_t campaign_id,
                                     const std::string& campaign, const std::string& cell_key,
                                     std::int64_t start_utc_ns) {
  sql::Statement st(
      c,
      "SELECT seq, registered_utc_ns FROM predictions p WHERE campaign_id = ? "
      "AND registered_utc_ns >= ? AND EXISTS (SELECT 1 FROM json_each(p.cells_json) WHERE value = ?) "
      "ORDER BY seq LIMIT 1");
  st.bind(1, campaign_id).bind(2, start_utc_ns).bind(3, cell_key);
  if (st.step()) {
    throw ConfigError(fmt::format(
        "{}: a trial starting {} cannot join cell '{}' of campaign '{}': prediction {} for that cell was "
        "registered later ({}), so it would not precede its data",
        c.file(), format_utc(start_utc_ns), cell_key, campaign, st.integer(0), format_utc(st.integer(1))));
  }
}

CountsUpdate::CountsUpdate(const sql::Connection& c)
    : st_(c,
          "UPDATE trials SET n_telemetry = ?, n_truth = ?, n_events = ?, n_frames = ?, "
          "dropped_telemetry = ?, dropped_truth = ?, dropped_events = ?, dropped_frames = ?, "
          "rejected_telemetry = ?, rejected_truth = ?, rejected_events = ?, rejected_frames = ? "
          "WHERE id = ?") {}

void CountsUpdate::write(std::int64_t trial_id, const StreamCounts& rows, const StreamCounts& dropped,
                         const StreamCounts& rejected) {
  int i = 1;
  for (const StreamCounts* s : {&rows, &dropped, &rejected}) {
    st_.bind(i, s->telemetry).bind(i + 1, s->truth).bind(i + 2, s->events).bind(i + 3, s->frames);
    i += 4;
  }
  st_.bind(i, trial_id).run();
}

void write_counts(const sql::Connection& c, std::int64_t trial_id, const StreamCounts& rows,
                  const StreamCounts& dropped, const StreamCounts& rejected) {
  CountsUpdate(c).write(trial_id, rows, dropped, rejected);
}

void end_trial(const sql::Connection& c, std::int64_t trial_id, TrialStatus status, const std::string& note,
               std::optional<std::int64_t> end_utc_ns) {
  sql::Statement st(c, "UPDATE trials SET status = ?, status_note = ?, end_utc_ns = ? WHERE id = ?");
  st.bind(1, to_string(status)).bind(2, note);
  if (end_utc_ns)
    st.bind(3, *end_utc_ns);
  else
    st.bind_null(3);
  st.bind(4, trial_id).run();
}

std::optional<TrialInfo> read_trial(const sql::Connection& c, std::int64_t trial_id) {
  sql::Statement st(c, std::string(kTrialSelect) + " WHERE t.id = ?");
  st.bind(1, trial_id);
  if (!st.step()) return std::nullopt;
  return trial_from_row(st);
}

std::vector<TrialInfo> read_trials(const sql::Connection& c) {
  sql::Statement st(c, std::string(kTrialSelect) + " ORDER BY t.id");
  std::vector<TrialInfo> out;
  while (st.step()) out.push_back(trial_from_row(st));
  return out;
}

}  // namespace s2d::db::rows
