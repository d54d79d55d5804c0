#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "db/interchange/import.hpp"
#include "db/interchange/trial_csv.hpp"
#include "db/store/annotation_rows.hpp"
#include "db/store/sample_chunks.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

std::string join_columns(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

}  // namespace

std::int64_t import_trial_csv(TrialStore& store, const ImportRequest& req) {
  auto& impl = store.impl();
  impl.require_writable("import a trial");
  const sql::Connection& c = impl.conn;

  // Read and check everything before touching the store.
  if (req.telemetry_csv.empty()) throw ConfigError("import: a telemetry CSV is required");
  auto tel = trial_csv::read_telemetry(csv::read_file(req.telemetry_csv), req.telemetry_csv);
  std::vector<TruthSample> truth;
  std::vector<TrialEvent> events;
  std::vector<Label> labels;
  std::vector<Annotation> annotations;
  if (!req.truth_csv.empty()) truth = trial_csv::read_truth(csv::read_file(req.truth_csv), req.truth_csv);
  if (!req.events_csv.empty())
    events = trial_csv::read_events(csv::read_file(req.events_csv), req.events_csv);
  if (!req.labels_csv.empty())
    labels = trial_csv::read_labels(csv::read_file(req.labels_csv), req.labels_csv);
  if (!req.annotations_csv.empty()) {
    annotations = trial_csv::read_annotations(csv::read_file(req.annotations_csv), req.annotations_csv);
  }
  std::vector<RoiFrame> frames;
  if (!req.frames_csv.empty())
    frames = trial_csv::read_frames(csv::read_file(req.frames_csv), req.frames_csv);
  if (req.status == TrialStatus::running) throw ConfigError("import: an imported trial cannot be 'running'");
  const std::int64_t imported = now_utc_ns();
  const std::int64_t start = req.start_utc_ns.value_or(imported);

  sql::Transaction tx(c);
  const std::int64_t id = rows::insert_trial(c, req.spec, start, nullptr);
  StreamCounts n;
  auto tel_insert = rows::telemetry_insert(c);
  for (const auto& s : tel.rows) {
    if (tel_insert.insert(id, s, &tel.present) != SQLITE_DONE) {
      throw StoreError(
          fmt::format("{}: telemetry row at t_s {} refused by the store", req.telemetry_csv, s.t_s));
    }
    ++n.telemetry;
  }
  auto truth_insert = rows::truth_insert(c);
  for (const auto& s : truth) {
    if (truth_insert.insert(id, s) != SQLITE_DONE) {
      throw StoreError(fmt::format("{}: truth row at t_s {} refused by the store", req.truth_csv, s.t_s));
    }
    ++n.truth;
  }
  rows::EventInsert ev(c);
  for (const auto& e : events) {
    if (ev.insert(id, e) != SQLITE_DONE) throw StoreError(fmt::format("{}: event refused", req.events_csv));
    ++n.events;
  }
  rows::FrameInsert fr(c);
  for (const auto& f : frames) {
    if (fr.insert(id, f) != SQLITE_DONE) throw StoreError(fmt::format("{}: frame refused", req.frames_csv));
    ++n.frames;
  }
  const auto outcomes = store.outcomes(req.spec.kind);
  sql::Statement label_ins(
      c,
      "INSERT INTO labels (trial_id, source, coder, revision, outcome, labelled_utc_ns, note) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const auto& l : labels) {
    if (std::find(outcomes.begin(), outcomes.end(), l.outcome) == outcomes.end()) {
      throw ConfigError(fmt::format("{}:{}: column outcome: '{}' is not valid for a {} trial (one of: {})",
                                    req.labels_csv, l.id, l.outcome, req.spec.kind,
                                    fmt::join(outcomes, ", ")));
    }
    label_ins.bind(1, id).bind(2, l.source).bind(3, l.coder).bind(4, l.revision).bind(5, l.outcome);
    label_ins.bind(6, l.labelled_utc_ns).bind(7, l.note).run();
  }
  for (auto a : annotations) {  // each becomes revision 1 of a new annotation of this trial
    a.trial_id = id;
    a.revision = 1;
    a.removed = false;
    annotation_rows::insert(c, a);
  }
  rows::write_counts(c, id, n, {}, {});
  // The trace's own span gives the end; an empty trace ends where it started.
  double span_s = tel.rows.empty() ? 0.0 : tel.rows.back().t_s - tel.rows.front().t_s;
  rows::end_trial(c, id, req.status, fmt::format("imported from {}", req.telemetry_csv),
                  start + static_cast<std::int64_t>(std::llround(span_s * 1e9)));
  sql::Statement meta(c, "UPDATE trials SET telemetry_columns = ?, imported_utc_ns = ? WHERE id = ?");
  if (tel.columns.size() == telemetry_columns().size()) {
    meta.bind_null(1);
  } else {
    meta.bind(1, join_columns(tel.columns));
  }
  meta.bind(2, imported).bind(3, id).run();
  chunks::write_trial_chunks(c, id);
  tx.commit();
  return id;
}

}  // namespace s2d::db
