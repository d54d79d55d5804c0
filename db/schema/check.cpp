#include "db/schema/check.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "db/schema/schema.hpp"
#include "db/store/sample_chunks.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/store_error.hpp"
#include "db/store/trial_store.hpp"
#include "db/store/wall_clock.hpp"
#include "db/store/writer_identity.hpp"

namespace s2d::db {
namespace {

constexpr int kMaxReported = 20;  // integrity_check rows reported before "..."

// Each row of `query` (one text column) is a problem.
void collect(const sql::Connection& c, const char* query, std::vector<std::string>& out) {
  sql::Statement st(c, query);
  while (st.step()) out.push_back(st.text(0));
}

std::map<std::string, std::string> schema_objects(const sql::Connection& c) {
  std::map<std::string, std::string> out;
  sql::Statement st(c, "SELECT type || ' ' || name, sql FROM sqlite_schema WHERE sql IS NOT NULL");
  while (st.step()) out[st.text(0)] = st.text(1);
  return out;
}

void check_schema(const sql::Connection& c, int version, CheckReport& r) {
  sql::Connection fresh(":memory:", sql::OpenMode::create);
  migrate(fresh, version);
  auto want = schema_objects(fresh), have = schema_objects(c);
  for (const auto& [name, text] : want) {
    auto it = have.find(name);
    if (it == have.end()) {
      r.problems.push_back(fmt::format("schema: {} is missing", name));
    } else if (it->second != text) {
      r.problems.push_back(fmt::format("schema: {} differs from schema version {}", name, version));
    }
  }
  for (const auto& [name, text] : have) {
    if (!want.count(name)) r.problems.push_back(fmt::format("schema: unexpected {}", name));
  }
}

void check_rules(const sql::Connection& c, CheckReport& r) {
  collect(
      c,
      "SELECT printf('trial %d: %s counter says %d rows, the table holds %d', id, stream, stored, actual) "
      "FROM ("
      " SELECT id, 'telemetry' AS stream, n_telemetry AS stored,"
      "  (SELECT count(*) FROM telemetry WHERE trial_id = trials.id) AS actual FROM trials"
      " UNION ALL SELECT id, 'truth', n_truth, (SELECT count(*) FROM truth WHERE trial_id = trials.id) FROM "
      "trials"
      " UNION ALL SELECT id, 'events', n_events, (SELECT count(*) FROM events WHERE trial_id = trials.id) "
      "FROM trials"
      " UNION ALL SELECT id, 'frames', n_frames, (SELECT count(*) FROM roi_frames WHERE trial_id = trials.id)"
      " FROM trials) WHERE stored <> actual",
      r.problems);
  collect(
      c,
      "SELECT printf('label %d of trial %d: outcome ''%s'' is not valid for a %s trial', l.id, l.trial_id, "
      "l.outcome, t.kind) FROM labels l JOIN trials t ON t.id = l.trial_id "
      "WHERE NOT EXISTS (SELECT 1 FROM outcomes o WHERE o.kind = t.kind AND o.outcome = l.outcome)",
      r.problems);
  collect(c,
          "SELECT printf('trial %d: %s/%s labels have revisions 1..%d but %d rows', trial_id, source, coder, "
          "max(revision), count(*)) FROM labels GROUP BY trial_id, source, coder "
          "HAVING max(revision) <> count(*) OR min(revision) <> 1",
          r.problems);
  collect(c,
          "SELECT printf('annotation %d: revisions 1..%d but %d rows over %d trials', annotation_key, "
          "max(revision), count(*), count(DISTINCT trial_id)) FROM annotations GROUP BY annotation_key "
          "HAVING max(revision) <> count(*) OR min(revision) <> 1 OR count(DISTINCT trial_id) <> 1",
          r.problems);
  collect(c,
          "SELECT printf('trial %d: videos have revisions 1..%d but %d rows', trial_id, max(revision), "
          "count(*)) FROM videos GROUP BY trial_id HAVING max(revision) <> count(*) OR min(revision) <> 1",
          r.problems);
  // A moved or deleted video file is not damage to the store, but the blind coder cannot watch it.
  sql::Statement videos(c,
                        "SELECT trial_id, resolved_path FROM videos v WHERE revision = "
                        "(SELECT max(revision) FROM videos w WHERE w.trial_id = v.trial_id) ORDER BY trial_id");
  while (videos.step()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(videos.text(1), ec))
      r.notes.push_back(fmt::format("trial {}: attached video {} does not exist (attach it again with "
                                    "`s2d db attach-video`)",
                                    videos.integer(0), videos.text(1)));
  }
  collect(c,
          "SELECT printf('ROI frame %d of trial %d: bytes do not start like %s', id, trial_id, encoding) "
          "FROM roi_frames WHERE (encoding = 'jpeg' AND substr(data, 1, 3) <> x'FFD8FF') "
          "OR (encoding = 'png' AND substr(data, 1, 8) <> x'89504E470D0A1A0A')",
          r.problems);
  collect(c,
          "SELECT printf('trial %d: status %s but no end time', id, status) FROM trials "
          "WHERE status IN ('finished', 'aborted') AND end_utc_ns IS NULL",
          r.problems);

  sql::Statement running(c,
                         "SELECT id, writer_pid, writer_start_ticks, writer_boot_id FROM trials "
                         "WHERE status = 'running'");
  while (running.step()) {
    WriterIdentity w{running.integer(1), running.integer(2), running.text(3)};
    if (writer_alive(w)) {
      r.notes.push_back(fmt::format("trial {} is being recorded by process {}", running.integer(0), w.pid));
    } else {
      r.notes.push_back(
          fmt::format("trial {} is 'running' but its writer (process {}) is gone; it will be "
                      "marked interrupted when the store is next opened for writing",
                      running.integer(0), w.pid));
    }
  }
}

void check_predictions(const std::string& path, CheckReport& r) {
  auto store = TrialStore::open(path, TrialStore::Access::read_only);
  for (const auto& campaign : store.campaigns()) {
    for (const auto& chk : store.verify_predictions(campaign.name)) {
      const auto& p = chk.prediction;
      if (!chk.hash_ok) {
        r.problems.push_back(
            fmt::format("campaign '{}' prediction {}: hash chain does not verify", campaign.name, p.seq));
      } else if (!chk.registered_before) {
        r.problems.push_back(fmt::format(
            "campaign '{}' prediction {}: registered at {} but trial {} of its cells started at {}",
            campaign.name, p.seq, format_utc(p.registered_utc_ns), *chk.first_trial_id,
            format_utc(*chk.first_trial_start_utc_ns)));
      }
    }
  }
}

}  // namespace

CheckReport check_store(const std::string& path) {
  CheckReport r;
  r.file = path;
  try {
    sql::Connection c(path, sql::OpenMode::read_only);
    r.schema_version = checked_schema_version(c);
    if (r.schema_version == 0) {
      r.problems.push_back("empty file, not an initialized trial store");
      return r;
    }
    std::vector<std::string> integrity;
    collect(c, "PRAGMA integrity_check", integrity);
    if (!(integrity.size() == 1 && integrity[0] == "ok")) {
      for (int i = 0; i < static_cast<int>(integrity.size()) && i < kMaxReported; ++i) {
        r.problems.push_back("integrity: " + integrity[static_cast<std::size_t>(i)]);
      }
      if (integrity.size() > kMaxReported) r.problems.push_back("integrity: ...");
      return r;  // the consistency rules assume readable pages
    }
    collect(c,
            "SELECT printf('foreign key: %s row %d refers to a missing %s row', \"table\", rowid, parent) "
            "FROM pragma_foreign_key_check",
            r.problems);
    check_schema(c, r.schema_version, r);
    if (r.schema_version < kSchemaVersion) {
      r.notes.push_back(
          fmt::format("schema version {} is older than {}: `s2d db migrate --db {}` upgrades it",
                      r.schema_version, kSchemaVersion, path));
      return r;
    }
    check_rules(c, r);
    for (auto& p : chunks::check_chunks(c)) r.problems.push_back(std::move(p));
    check_predictions(path, r);
  } catch (const std::exception& e) {
    // Damage often shows as an error while reading rather than as an integrity_check row.
    r.problems.push_back(e.what());
  }
  return r;
}

}  // namespace s2d::db
