#include "db/recording/recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <future>
#include <span>
#include <thread>

#include "db/recording/recorder_queues.hpp"
#include "db/store/sample_chunks.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/wall_clock.hpp"
#include "db/store/writer_identity.hpp"

namespace s2d::db {
namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

bool refused(int rc) {
  return rc != SQLITE_DONE;
}

// Both buffers reserve their stream's whole capacity up front, so a queue never reallocates and copies
// while the loop is recording (under a flood, growth-by-copy was ~10% of the recorder's CPU). The
// memory is virtual until rows are written into it.
void reserve_batch(RecorderBatch& b, const RecorderOptions& o) {
  b.telemetry.reserve(o.telemetry_capacity);
  b.truth.reserve(o.truth_capacity);
  b.events.reserve(o.event_capacity);
  b.frames.reserve(o.frame_capacity);
}

}  // namespace

// Everything the writer runs per commit, prepared once: parsing BEGIN/COMMIT and the counter update
// anew each time was a visible share of the cost of a small (500 Hz) commit.
struct WriterStatements {
  explicit WriterStatements(const sql::Connection& c)
      : begin(c, "BEGIN IMMEDIATE"),
        commit(c, "COMMIT"),
        telemetry(rows::telemetry_insert(c)),
        truth(rows::truth_insert(c)),
        events(c),
        frames(c),
        counts(c) {}
  sql::Statement begin;
  sql::Statement commit;
  rows::TelemetryInsert telemetry;
  rows::TruthInsert truth;
  rows::EventInsert events;
  rows::FrameInsert frames;
  rows::CountsUpdate counts;
};

struct Recorder::State {
  std::string path;
  TrialSpec spec;
  RecorderOptions options;
  RecorderQueues queues;
  std::thread writer;
  std::int64_t trial_id = 0;
  // The trial's end time is its start time plus the steady time since: a wall clock stepped during the
  // trial (NTP, an operator) changes neither its length nor puts its end before its start.
  std::int64_t start_utc_ns = 0;
  std::chrono::steady_clock::time_point start_steady;
  std::int64_t end_utc_ns() const {
    return start_utc_ns +
           std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_steady).count();
  }

  // Set by finish(), read by the writer after `stop`.
  TrialStatus end_status = TrialStatus::finished;
  std::string end_note;

  // Guarded by queues.m: the writer publishes these after every commit.
  RecorderProgress progress;
  std::string error;  // the writer's failure, if any

  void run(std::promise<std::int64_t>& started);
  // Writes one batch and the counters, and commits; the last commit of the recording also ends the trial.
  void write_batch(const sql::Connection& c, WriterStatements& st, const RecorderBatch& batch,
                   const StreamCounts& dropped, bool final_commit);
};

void Recorder::State::write_batch(const sql::Connection& c, WriterStatements& st, const RecorderBatch& batch,
                                  const StreamCounts& dropped, bool final_commit) {
  RecorderProgress next;
  {
    std::lock_guard lock(queues.m);
    next = progress;
  }
  next.dropped = dropped;
  const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.commit_interval_s));
  auto opened_at = std::chrono::steady_clock::now();
  bool open = false;
  auto begin = [&] {
    st.begin.run();
    open = true;
    opened_at = std::chrono::steady_clock::now();
  };
  // The counters go into the same transaction as the rows they count.
  auto commit = [&](bool last) {
    st.counts.write(trial_id, next.committed, next.dropped, next.rejected);
    // The trial's chunks go into its last commit: from then on no row can come, and a crash before
    // it leaves the trial running, to be marked interrupted (and chunked) when the file is reopened.
    if (last && final_commit) chunks::write_trial_chunks(c, trial_id);
    if (last && final_commit)
      rows::end_trial(c, trial_id, end_status, end_note,
                      end_status == TrialStatus::interrupted ? std::optional<std::int64_t>() : end_utc_ns());
    st.commit.run();
    open = false;
    ++next.commits;
    next.writer_cpu_s = thread_cpu_s();
    {
      std::lock_guard lock(queues.m);
      progress = next;
    }
    if (options.on_commit) options.on_commit(next);
  };
  // A batch that took longer than the interval to queue (a flood the writer fell behind) is committed
  // in several transactions, so that no transaction stays open longer than about the interval: the
  // window a crash can lose stays bounded by time, not by how far the writer fell behind.
  auto commit_if_due = [&] {
    if (std::chrono::steady_clock::now() - opened_at < interval) return;
    commit(false);
    begin();
  };
  // A refused row (duplicate or NaN time) fails only its own statement; the batch goes on.
  auto samples = [&](auto& insert, const auto& rows, std::int64_t& committed, std::int64_t& rejected) {
    for (std::size_t i = 0; i < rows.size(); i += kRowsBetweenClockChecks) {
      commit_if_due();
      const std::size_t n = std::min(kRowsBetweenClockChecks, rows.size() - i);
      const auto n_refused =
          static_cast<std::int64_t>(insert.insert_all(trial_id, std::span(rows).subspan(i, n)));
      rejected += n_refused;
      committed += static_cast<std::int64_t>(n) - n_refused;
    }
  };
  auto one_by_one = [&](auto& insert, const auto& rows, std::int64_t& committed, std::int64_t& rejected) {
    for (const auto& row : rows) {
      commit_if_due();
      ++(refused(insert.insert(trial_id, row)) ? rejected : committed);
    }
  };
  try {
    begin();
    samples(st.telemetry, batch.telemetry, next.committed.telemetry, next.rejected.telemetry);
    samples(st.truth, batch.truth, next.committed.truth, next.rejected.truth);
    one_by_one(st.events, batch.events, next.committed.events, next.rejected.events);
    one_by_one(st.frames, batch.frames, next.committed.frames, next.rejected.frames);
    commit(true);
  } catch (...) {
    if (open) sqlite3_exec(c.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Recorder::State::run(std::promise<std::int64_t>& started) {
  std::optional<TrialStore> store;
  try {
    store.emplace(TrialStore::open(path, TrialStore::Access::create));
    const sql::Connection& c = store->impl().conn;
    const WriterIdentity me = current_writer();
    sql::Transaction tx(c);
    start_utc_ns = now_utc_ns();
    start_steady = std::chrono::steady_clock::now();
    trial_id = rows::insert_trial(c, spec, start_utc_ns, &me);
    tx.commit();
  } catch (...) {
    started.set_exception(std::current_exception());
    return;
  }
  started.set_value(trial_id);

  const sql::Connection& c = store->impl().conn;
  // The rows reference only this trial, inserted above on this connection: checking the parent key of
  // every row would cost ~5% of the insert rate and prove nothing. `s2d db check` runs the full
  // foreign-key check.
  c.exec("PRAGMA foreign_keys = OFF", "recorder connection");
  bool failed = false;
  try {
    WriterStatements st(c);
    const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.commit_interval_s));
    RecorderBatch batch;
    reserve_batch(batch, options);
    StreamCounts dropped, dropped_committed;
    for (bool stopping = false; !stopping;) {
      {
        std::unique_lock lock(queues.m);
        queues.wake.wait_until(lock, std::chrono::steady_clock::now() + interval,
                               [&] { return queues.stop || queues.front.size() >= options.batch_rows; });
        batch.swap(queues.front);
        dropped = queues.dropped;
        stopping = queues.stop;
        if (stopping) queues.closed = true;
      }
      const bool drops_changed =
          dropped.telemetry != dropped_committed.telemetry || dropped.truth != dropped_committed.truth ||
          dropped.events != dropped_committed.events || dropped.frames != dropped_committed.frames;
      if (batch.size() > 0 || drops_changed || stopping) {
        write_batch(c, st, batch, dropped, stopping);
        dropped_committed = dropped;
      }
      batch.clear();
    }
  } catch (const std::exception& e) {
    failed = true;
    std::lock_guard lock(queues.m);
    error = e.what();
    progress.failure = error;
    queues.closed = true;
    queues.writer_failed = true;
  }
  if (failed) {
    // Best effort: the file may be full or gone; what was committed stays committed. The recording
    // ended before the trial did: interrupted. On a full disk the failed transaction's pages are free
    // again and this one-row update fits where the trial's column chunks (their own transaction,
    // after it) may not: a trial without chunks reads from its rows. If even the update fails, the
    // trial stays 'running' and the next writer to open the file once this process is gone marks it.
    std::string why;
    {
      std::lock_guard lock(queues.m);
      why = error;
    }
    try {
      sql::Transaction tx(c);
      rows::end_trial(c, trial_id, TrialStatus::interrupted, "interrupted: recorder failed: " + why, std::nullopt);
      tx.commit();
      sql::Transaction chunk_tx(c);
      chunks::write_trial_chunks(c, trial_id);
      chunk_tx.commit();
    } catch (const std::exception&) {
    }
  }
}

Recorder::Recorder(const std::string& db_path, const TrialSpec& spec, RecorderOptions options)
    : state_(std::make_unique<State>()) {
  if (!(options.commit_interval_s > 0.0 && options.commit_interval_s <= 86400.0) || options.batch_rows == 0) {
    throw ConfigError(
        fmt::format("recorder: commit interval {} s must be in (0, 86400] and batch rows {} > 0",
                    options.commit_interval_s, options.batch_rows));
  }
  state_->path = db_path;
  state_->spec = spec;
  state_->options = std::move(options);
  reserve_batch(state_->queues.front, state_->options);
  std::promise<std::int64_t> started;
  auto id = started.get_future();
  state_->writer = std::thread([this, &started] { state_->run(started); });
  try {
    trial_id_ = id.get();
  } catch (...) {
    state_->writer.join();
    throw;
  }
}

Recorder::~Recorder() {
  if (state_ && state_->writer.joinable()) {
    try {
      finish(TrialStatus::aborted, "recorder destroyed before finish()");
    } catch (const std::exception&) {
    }
  }
}

bool Recorder::record(const TelemetrySample& s) {
  auto& q = state_->queues;
  return q.push(q.front.telemetry, state_->options.telemetry_capacity, q.dropped.telemetry,
                TelemetrySample(s), state_->options.batch_rows);
}
bool Recorder::record(const TruthSample& s) {
  auto& q = state_->queues;
  return q.push(q.front.truth, state_->options.truth_capacity, q.dropped.truth, TruthSample(s),
                state_->options.batch_rows);
}
bool Recorder::record(const TrialEvent& e) {
  auto& q = state_->queues;
  return q.push(q.front.events, state_->options.event_capacity, q.dropped.events, TrialEvent(e),
                state_->options.batch_rows);
}
bool Recorder::record(RoiFrame frame) {
  auto& q = state_->queues;
  return q.push(q.front.frames, state_->options.frame_capacity, q.dropped.frames, std::move(frame),
                state_->options.batch_rows);
}

RecorderProgress Recorder::finish(TrialStatus status, const std::string& note) {
  // interrupted: the producer vanished mid-trial (e.g. the agent's DDS writers are gone); the
  // recording keeps what arrived and, like a crashed recorder's trial, has no end time.
  if (status == TrialStatus::running)
    throw ConfigError("a recording ends as finished, aborted or interrupted");
  if (!state_->writer.joinable())
    throw StoreError(fmt::format("{}: recording already finished", state_->path));
  {
    std::lock_guard lock(state_->queues.m);
    state_->end_status = status;
    state_->end_note = note;
    state_->queues.stop = true;
  }
  state_->queues.wake.notify_one();
  state_->writer.join();
  std::lock_guard lock(state_->queues.m);
  if (!state_->error.empty()) throw StoreError("recorder failed: " + state_->error);
  return state_->progress;
}

RecorderProgress Recorder::progress() const {
  std::lock_guard lock(state_->queues.m);
  return state_->progress;
}

}  // namespace s2d::db
