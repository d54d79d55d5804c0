#include "db/store/trial_store.hpp"

#include <fmt/format.h>

#include "db/schema/schema.hpp"
#include "db/store/sample_chunks.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/wall_clock.hpp"
#include "db/store/writer_identity.hpp"

namespace s2d::db {
namespace {

// Trials left 'running' by a process that is gone were interrupted: say so, once, on reopening.
std::vector<std::int64_t> mark_interrupted(const sql::Connection& c) {
  sql::Transaction tx(c);
  sql::Statement running(c,
                         "SELECT id, writer_pid, writer_start_ticks, writer_boot_id FROM trials "
                         "WHERE status = 'running'");
  std::vector<std::pair<std::int64_t, std::int64_t>> dead;  // trial id, writer pid
  while (running.step()) {
    WriterIdentity w{running.integer(1), running.integer(2), running.text(3)};
    if (running.is_null(1) || !writer_alive(w)) dead.emplace_back(running.integer(0), w.pid);
  }
  sql::Statement mark(c, "UPDATE trials SET status = 'interrupted', status_note = ? WHERE id = ?");
  const std::string when = format_utc(now_utc_ns());
  std::vector<std::int64_t> ids;
  for (auto [id, pid] : dead) {
    mark.bind(1, fmt::format("recording process {} ended without finishing the trial; marked interrupted "
                             "when the store was reopened at {}",
                             pid, when));
    mark.bind(2, id).run();
    chunks::write_trial_chunks(c, id);  // it can get no more rows now
    ids.push_back(id);
  }
  tx.commit();
  return ids;
}

}  // namespace

void TrialStore::Impl::require_writable(const char* what) const {
  if (!writable) throw StoreError(fmt::format("{}: opened read-only, cannot {}", conn.file(), what));
}

void TrialStore::Impl::require_trial(std::int64_t trial_id) const {
  sql::Statement st(conn, "SELECT 1 FROM trials WHERE id = ?");
  st.bind(1, trial_id);
  if (!st.step()) throw ConfigError(fmt::format("{}: no trial with id {}", conn.file(), trial_id));
}

std::int64_t TrialStore::Impl::campaign_id(const std::string& name) const {
  sql::Statement st(conn, "SELECT id FROM campaigns WHERE name = ?");
  st.bind(1, name);
  if (!st.step()) throw ConfigError(fmt::format("{}: no campaign named '{}'", conn.file(), name));
  return st.integer(0);
}

TrialStore TrialStore::open(const std::string& path, Access access) {
  const auto mode = access == Access::read_only    ? sql::OpenMode::read_only
                    : access == Access::read_write ? sql::OpenMode::read_write
                                                   : sql::OpenMode::create;
  auto impl = std::make_unique<Impl>(path, mode);
  const sql::Connection& c = impl->conn;
  int version = checked_schema_version(c);
  if (access == Access::read_only) {
    if (version == 0) throw ConfigError(fmt::format("{}: empty file, not an initialized trial store", path));
    if (version < kSchemaVersion) {
      throw ConfigError(fmt::format(
          "{}: trial store schema version {} is older than this s2d's (version {}); upgrade it with "
          "`s2d db migrate --db {}`",
          path, version, kSchemaVersion, path));
    }
  } else {
    impl->writable = true;
    if (version == 0) c.exec(fmt::format("PRAGMA page_size = {}", kNewStorePageSize), "set page size");
    c.configure_for_writing();
    migrate(c);
    version = kSchemaVersion;
    impl->marked_interrupted = mark_interrupted(c);
  }
  impl->schema_version = version;
  return TrialStore(std::move(impl));
}

TrialStore::TrialStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TrialStore::~TrialStore() = default;
TrialStore::TrialStore(TrialStore&&) noexcept = default;
TrialStore& TrialStore::operator=(TrialStore&&) noexcept = default;

const std::string& TrialStore::path() const {
  return impl_->conn.file();
}
int TrialStore::schema_version() const {
  return impl_->schema_version;
}
const std::vector<std::int64_t>& TrialStore::marked_interrupted() const {
  return impl_->marked_interrupted;
}

std::vector<TrialInfo> TrialStore::trials() const {
  return rows::read_trials(impl_->conn);
}

TrialInfo TrialStore::trial(std::int64_t id) const {
  auto t = rows::read_trial(impl_->conn, id);
  if (!t) throw ConfigError(fmt::format("{}: no trial with id {}", path(), id));
  return *t;
}

std::vector<std::string> TrialStore::trial_kinds() const {
  return rows::trial_kinds(impl_->conn);
}

std::vector<TelemetrySample> TrialStore::telemetry(std::int64_t trial_id, TimeRange r) const {
  if (auto v = chunks::read_telemetry(impl_->conn, trial_id, r.from_s, r.to_s)) return std::move(*v);
  return rows::read_telemetry(impl_->conn, trial_id, r.from_s, r.to_s);
}
std::vector<TruthSample> TrialStore::truth(std::int64_t trial_id, TimeRange r) const {
  if (auto v = chunks::read_truth(impl_->conn, trial_id, r.from_s, r.to_s)) return std::move(*v);
  return rows::read_truth(impl_->conn, trial_id, r.from_s, r.to_s);
}
bool TrialStore::read_chunks(std::int64_t trial_id, SampleStream stream,
                             const std::function<void(const ColumnChunk&)>& fn, TimeRange r) const {
  if (!chunks::chunked_rows(impl_->conn, trial_id, stream)) return false;
  chunks::for_each_chunk(impl_->conn, trial_id, stream, r.from_s, r.to_s, fn);
  return true;
}
std::vector<TrialEvent> TrialStore::events(std::int64_t trial_id, TimeRange r) const {
  return rows::read_events(impl_->conn, trial_id, r.from_s, r.to_s);
}
std::vector<RoiFrame> TrialStore::frames(std::int64_t trial_id, TimeRange r, bool with_data) const {
  return rows::read_frames(impl_->conn, trial_id, r.from_s, r.to_s, with_data);
}

std::vector<std::string> TrialStore::read_query_plans() const {
  std::vector<std::string> plans;
  for (const auto& sql_text : rows::read_statements()) {
    sql::Statement st(impl_->conn, "EXPLAIN QUERY PLAN " + sql_text);
    std::string plan;
    while (st.step()) plan += (plan.empty() ? "" : "; ") + st.text(3);
    plans.push_back(plan);
  }
  return plans;
}

}  // namespace s2d::db
