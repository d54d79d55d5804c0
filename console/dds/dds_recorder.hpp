// Records every trial an agent runs, from DDS into the trial store. It reads
// rt/s2d/trial/event, rt/s2d/telemetry, rt/s2d/roi and rt/s2d/sim/truth (when a simulator publishes
// it) and writes each trial with the store's db::Recorder:
//   - a trial opens on its `started` event (kind, seed and the configuration from the event's JSON)
//     and closes as finished or aborted on its `finished` / `aborted` event, after a short grace so
//     the iterations published just before the event still land;
//   - stream samples that come before their trial's `started` (events are reliable, streams
//     best-effort: nothing orders the two topics) are held per trial uid, bounded in age (hold_s) and
//     count, and replayed in order into the trial when its `started` comes; only what ages out (or
//     is still held at stop()) counts as an unknown trial, what passes the bounds as held_overflow;
//   - if the agent goes quiet mid-trial (no telemetry, event or status naming the trial for
//     agent_silence_s, or every telemetry and event writer gone), the trial is closed as interrupted
//     with what arrived;
//   - truth has no trial id: it goes to the one open trial, on that trial's time through the
//     telemetry's (stamp_ns, t_s) pairs (truth_clock.hpp); while no trial is open it is held too;
//   - hostile samples (non-finite times, out-of-order stamps, oversized or malformed images, unknown
//     trial ids) are counted and dropped, never trusted.
// Threads, for latency: the streams are taken in data-available listeners, on Cyclone's
// receive thread the moment a sample arrives, checked and handed to the store's queues there (never
// waiting on SQLite: each db::Recorder writes on its own thread). Events and the agent's status are
// taken on the recorder's own thread, which also opens and closes trials in the store (that waits
// on SQLite) without holding the lock the listeners take. The recorder's thread, and through it the
// store's writer threads, run at normal priority (SCHED_OTHER) whatever the creating thread's
// policy, so disk work never competes with real-time receive threads
// (dds::make_receive_threads_realtime).
// The console embeds this same class; `s2d record` is a thin command around it.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "console/dds/latency_histogram.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/records.hpp"

namespace s2d::dds {
class Participant;
}

namespace s2d::console {

struct TrialRecording;

// What the recorder hands to the store, also handed to a watcher (the live console's plots), so the
// live view holds exactly the samples the store was given. Called with the recorder's lock held, on
// Cyclone's receive thread (streams) or the recorder's thread (opened, events): keep it short and never
// call back into the recorder. trial_closed comes after the store has the trial, with no lock held.
struct RecorderTap {
  virtual ~RecorderTap() = default;
  virtual void trial_opened(std::uint64_t trial_uid, std::int64_t trial_id, const std::string& kind,
                            const std::string& config_json) = 0;
  // stamp_ns: the agent's wall clock when it published the iteration (for latency figures).
  virtual void telemetry(std::uint64_t trial_uid, const TelemetrySample& s, std::int64_t stamp_ns) = 0;
  virtual void truth(std::uint64_t trial_uid, const TruthSample& s) = 0;  // on trial time
  virtual void frame(std::uint64_t trial_uid, const db::RoiFrame& f) = 0;
  virtual void event(std::uint64_t trial_uid, const TrialEvent& e) = 0;
  virtual void trial_closed(const TrialRecording& r) = 0;
};

struct DdsRecorderOptions {
  std::string db_path;                   // the trial store (created if missing)
  double agent_silence_s = 1.5;          // quiet this long mid-trial -> interrupted, s
  double close_grace_s = 0.2;            // finished/aborted: keep taking the trial's samples this long, s
  std::size_t max_roi_bytes = 2u << 20;  // larger ROI images are hostile
  int max_roi_side_px = 4096;            // width or height beyond this is hostile
  std::size_t max_pending_events = 64;   // events held for a trial whose `started` has not come
  // Stream samples held for a trial whose `started` has not come: at most this long, this many per
  // trial (2 s of 500 Hz telemetry plus 30 Hz ROI is 1060) and this many image bytes in all.
  double hold_s = 2.0;
  std::size_t max_held_per_trial = 1200;
  std::size_t max_held_bytes = 16u << 20;
  // Per-trial store recorder (commit window, queues). Commits every 50 ms: a recorder killed mid-trial
  // loses what queued since the last commit plus what was in flight, which stays within 100 ms of samples.
  db::RecorderOptions recorder{.commit_interval_s = 0.05};
  // Called on the recording thread when a trial closes (for progress displays and `s2d record`), with
  // no lock held: it may call stats() and trials(), never stop().
  std::function<void(const TrialRecording&)> on_trial_closed;
  // Sees every sample and event recorded (nullptr: none); must outlive the recorder's stop().
  RecorderTap* tap = nullptr;
};

// Samples refused before they reach the store, by reason.
struct HostileCounts {
  std::int64_t non_finite_time = 0;  // t_s or the stamp NaN, infinite, negative or zero
  std::int64_t out_of_order = 0;     // seq or t_s not increasing within the trial
  std::int64_t oversized_image = 0;  // beyond max_roi_bytes / max_roi_side_px
  std::int64_t malformed_image = 0;  // empty, zero-sized, not jpeg | png, or bytes not starting like it
  std::int64_t unknown_trial = 0;    // trial_uid 0, or held hold_s (or until stop()) and never started
  std::int64_t bad_start = 0;        // `started` whose configuration the store refuses
  std::int64_t invalid_field = 0;    // a field the wire conversion refuses (e.g. an unknown upper state)
  std::int64_t total() const {
    return non_finite_time + out_of_order + oversized_image + malformed_image + unknown_trial + bad_start +
           invalid_field;
  }
};

// One trial as the recorder saw it.
struct TrialRecording {
  std::uint64_t trial_uid = 0;  // the agent's id of the trial
  std::int64_t trial_id = 0;    // its id in the store
  std::string kind;             // stair | corridor | line | e2e
  db::TrialStatus status = db::TrialStatus::running;
  std::string note;                     // why it ended
  db::StreamCounts received;            // samples handed to the store's recorder
  db::StreamCounts committed;           // rows durably in the file (at close: final)
  db::StreamCounts dropped;             // rows the store's recorder dropped (queue full)
  db::StreamCounts rejected;            // rows the store refused
  std::int64_t telemetry_seq_gaps = 0;  // iterations missing by seq (lost on the wire)
  std::int64_t frame_seq_gaps = 0;      // ROI frames missing by seq
  std::int64_t telemetry_late = 0;      // iterations that came after a later one (recorded)
  std::int64_t frame_late = 0;          // ROI frames that came after a later one (recorded)
  std::string end_summary_json;         // the finished/aborted event's JSON ("" if none)
};

// Counters over the recorder's whole life.
struct DdsRecorderStats {
  db::StreamCounts taken;                 // valid samples taken from DDS, per stream
  std::int64_t status_taken = 0;          // agent status samples
  std::int64_t events_without_trial = 0;  // trial_uid 0 (accepted/rejected/estop while idle): not stored
  std::int64_t late = 0;                  // samples of a trial already closed
  std::int64_t truth_outside_trial = 0;   // truth while no trial (or several) was open, or before t = 0
  std::int64_t held_replayed = 0;  // stream samples that came before their trial's `started`, then recorded
  std::int64_t held_overflow = 0;  // stream samples before their `started` beyond the hold's bounds: dropped
  HostileCounts hostile;
  LatencySummary telemetry_latency;  // one-way, stamp_ns -> taken from DDS (in the listener)
  LatencySummary roi_latency;
  LatencySummary event_latency;
  LatencySummary truth_latency;
  int open_trials = 0;
  int closed_trials = 0;
  int telemetry_writers = 0;  // matched writers now, per topic
  int event_writers = 0;
  int roi_writers = 0;
  int truth_writers = 0;
  std::string last_error;  // the last failure to open or close a trial in the store ("" if none)
};

class DdsRecorder {
 public:
  // Creates the readers on `pp` (which must outlive this), starts the recording thread and sets the
  // stream listeners. Throws ConfigError for bad options; the store itself is opened per trial.
  DdsRecorder(const dds::Participant& pp, DdsRecorderOptions options);
  ~DdsRecorder();  // stop()
  DdsRecorder(const DdsRecorder&) = delete;
  DdsRecorder& operator=(const DdsRecorder&) = delete;

  // Removes the listeners (waiting for one running), stops the thread; open trials are closed as
  // interrupted ("recording stopped").
  void stop();

  DdsRecorderStats stats() const;
  std::vector<TrialRecording> trials() const;  // every trial seen, open ones with live counts, in order

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2d::console
