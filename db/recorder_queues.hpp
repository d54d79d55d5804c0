// Internal to db/: the recorder's per-stream bounded queues, double-buffered like rosbag2's message
// cache: the producer appends to the front buffers under a short lock while the writer thread commits
// the buffers it swapped out.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

#include "db/records.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db {

// One batch: what the writer takes from the queues in a single swap.
struct RecorderBatch {
  std::vector<TelemetrySample> telemetry;
  std::vector<TruthSample> truth;
  std::vector<TrialEvent> events;
  std::vector<RoiFrame> frames;

  std::size_t size() const { return telemetry.size() + truth.size() + events.size() + frames.size(); }
  void clear() {
    telemetry.clear();
    truth.clear();
    events.clear();
    frames.clear();
  }
  void swap(RecorderBatch& o) {
    telemetry.swap(o.telemetry);
    truth.swap(o.truth);
    events.swap(o.events);
    frames.swap(o.frames);
  }
};

struct RecorderQueues {
  std::mutex m;
  std::condition_variable wake;  // the writer waits on this for a full batch or stop
  RecorderBatch front;           // filled by record()
  StreamCounts dropped;          // rows refused because their queue was full or the writer failed
  bool stop = false;             // finish() was called: commit what is queued and end
  bool closed = false;           // no more rows accepted (finished or writer failed)
  bool writer_failed = false;

  // Appends to `queue` unless it holds `capacity` rows; counts the drop otherwise.
  template <class Row>
  bool push(std::vector<Row>& queue, std::size_t capacity, std::int64_t& drops, Row&& row,
            std::size_t batch_rows) {
    std::unique_lock lock(m);
    if (closed) {
      if (writer_failed) ++drops;
      return false;
    }
    if (queue.size() >= capacity) {
      ++drops;
      return false;
    }
    queue.push_back(std::forward<Row>(row));
    if (front.size() == batch_rows) {
      lock.unlock();
      wake.notify_one();
    }
    return true;
  }
};

}  // namespace s2d::db
