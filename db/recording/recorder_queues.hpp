// Internal to db/: the recorder's per-stream bounded queues, double-buffered like rosbag2's message
// cache: the producer appends to the front buffers under a short lock while the writer thread commits
// the buffers it swapped out.
#pragma once
#include <sys/mman.h>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <new>
#include <vector>

#include "db/store/records.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db {

// Sample rows the writer inserts between two looks at the clock (~2 ms of work): a batch that takes
// longer than the commit interval to write is committed in several transactions.
inline constexpr std::size_t kRowsBetweenClockChecks = 1024;

// Allocator of the sample queues: 2 MiB-aligned memory advised as transparent huge pages. A queue's
// memory is touched for the first time by record(), on the control loop's thread; in 4 KiB pages a
// 500k-row flood took ~13k page faults there, ~90% of record()'s CPU time. With huge pages it is a
// fault per 2 MiB. Where the kernel gives no huge pages, this is plain anonymous memory.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  static std::size_t mapped_bytes(std::size_t n) {
    return (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
  }

  T* allocate(std::size_t n) {
    const std::size_t bytes = mapped_bytes(n);
    // Map one huge page more than needed and trim both ends to a 2 MiB boundary.
    void* raw = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > base) munmap(raw, aligned - base);
    if (const std::size_t tail = base + kHugePage - aligned; tail > 0)
      munmap(reinterpret_cast<void*>(aligned + bytes), tail);
    madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);  // advice only: may be refused
    return reinterpret_cast<T*>(aligned);
  }
  void deallocate(T* p, std::size_t n) { munmap(p, mapped_bytes(n)); }

  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

template <class T>
using SampleQueue = std::vector<T, HugePageAllocator<T>>;

// One batch: what the writer takes from the queues in a single swap.
struct RecorderBatch {
  SampleQueue<TelemetrySample> telemetry;
  SampleQueue<TruthSample> truth;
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
  template <class Queue, class Row>
  bool push(Queue& queue, std::size_t capacity, std::int64_t& drops, Row&& row, std::size_t batch_rows) {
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
