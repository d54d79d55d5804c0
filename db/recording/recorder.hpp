// Records one trial into the store while it runs. The producer (the loop driver, the simulator) calls
// record() from its own thread; a single writer thread owns the SQLite connection and commits what has
// queued at least every commit_interval_s, and earlier when batch_rows are waiting (WAL,
// synchronous=NORMAL, prepared multi-row statements); a backlog that takes longer than the interval to
// write is split into transactions of about the interval. Each stream has its own bounded queue: when a queue
// is full the new row is dropped and counted, never blocking the control loop. Row, drop and reject counters
// are written with the trial in every commit, so they survive a crash along with the rows. If the process
// dies, at most the rows of the last commit window are lost; the trial stays 'running' in the file until a
// TrialStore opens it for writing and marks it 'interrupted'. If the store refuses a commit (the disk is
// full, the file gone), the writer stops: every row of the earlier commits stays, the trial is marked
// 'interrupted' with the failure where the file still takes that one-row update (else it stays
// 'running', as after a crash), progress().failure says why, and record() returns false from then on.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "db/store/records.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db {

// Where the recording stands, as of the last commit.
struct RecorderProgress {
  StreamCounts committed;     // rows durably in the file, per stream
  StreamCounts dropped;       // rows lost to a full queue, per stream
  StreamCounts rejected;      // rows the store refused (duplicate or NaN trial time), per stream
  std::int64_t commits = 0;   // transactions committed
  double writer_cpu_s = 0.0;  // CPU time the writer thread has used, s (CLOCK_THREAD_CPUTIME_ID)
  std::string failure;        // why the writer stopped early ("" while it writes): e.g. the disk is full
};

struct RecorderOptions {
  double commit_interval_s = 0.1;          // longest a queued row waits for its commit to start, s
  std::size_t batch_rows = 4096;           // commit early once this many rows wait (all streams together)
  std::size_t telemetry_capacity = 65536;  // rows each queue holds before it drops: ~130 s at 500 Hz
  std::size_t truth_capacity = 65536;
  std::size_t event_capacity = 4096;
  std::size_t frame_capacity = 256;  // ROI frames (~10 kB each)
  // Called on the writer thread after every commit (for progress displays and crash tests).
  std::function<void(const RecorderProgress&)> on_commit;
};

class Recorder {
 public:
  // Opens (creating or migrating) the store on the writer thread and inserts the trial as 'running'.
  // Throws what the store throws (ConfigError for a bad spec or an unusable file).
  Recorder(const std::string& db_path, const TrialSpec& spec, RecorderOptions options = {});
  ~Recorder();  // without finish(): finishes the trial as 'aborted'
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  std::int64_t trial_id() const { return trial_id_; }

  // Thread-safe, never block on the disk. False if the row was dropped (queue full, writer failed) or
  // the recording is finished.
  bool record(const TelemetrySample& s);
  bool record(const TruthSample& s);
  bool record(const TrialEvent& e);
  bool record(RoiFrame frame);

  // Commits everything queued, writes the end time and status (finished or aborted) and stops the
  // writer. Throws StoreError if the writer failed; the message names the file and the failure.
  RecorderProgress finish(TrialStatus status = TrialStatus::finished, const std::string& note = "");
  RecorderProgress progress() const;

  struct State;

 private:
  std::unique_ptr<State> state_;
  std::int64_t trial_id_ = 0;
};

}  // namespace s2d::db
