// A thin, typed C++ layer over Cyclone DDS's C API (0.10.2): RAII entities, QoS profiles and
// typed readers/writers for idlc-generated C types. Only the DDS-facing parts of the project
// include this header (it pulls in dds/dds.h).
#pragma once
#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace s2d::dds {

// Thrown when a DDS call fails; the message names the call and Cyclone's reason.
struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
dds_entity_t check(dds_entity_t rc, const char* what);  // throws DdsError if rc < 0

// Owns one DDS entity handle; deleting it deletes its children.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) : e_(e) {}
  Entity(Entity&& o) noexcept : e_(std::exchange(o.e_, 0)) {}
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity();
  dds_entity_t get() const { return e_; }
  explicit operator bool() const { return e_ > 0; }

 private:
  dds_entity_t e_ = 0;
};

// How a topic's endpoints behave. Profiles below are the project's choices.
struct QosProfile {
  bool reliable = false;
  bool transient_local = false;
  int history_depth = 1;                 // KEEP_LAST depth
  std::int64_t liveliness_lease_ms = 0;  // 0 = Cyclone's default (infinite, automatic)
};
QosProfile best_effort(int depth);         // streams: telemetry, ROI, robot state
QosProfile reliable_volatile(int depth);   // requests to the robot (as Unitree's SDK writes them)
QosProfile reliable_transient(int depth);  // commands, events, status: a late joiner still sees them

class Qos {
 public:
  explicit Qos(const QosProfile& p);
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

class Participant {
 public:
  explicit Participant(int domain_id);  // domain 0..232 (Cyclone's port range); throws otherwise
  dds_entity_t get() const { return pp_.get(); }
  int domain_id() const { return domain_; }

 private:
  Entity pp_;
  int domain_;
};

// Creates (or finds) a topic on the participant.
dds_entity_t make_topic(const Participant& pp, const dds_topic_descriptor_t& desc, const std::string& name);

template <class T>
class Writer {
 public:
  Writer(const Participant& pp, const dds_topic_descriptor_t& desc, const std::string& topic,
         const QosProfile& qos)
      : topic_name_(topic) {
    Qos q(qos);
    w_ = Entity(check(dds_create_writer(pp.get(), make_topic(pp, desc, topic), q.get(), nullptr),
                      "dds_create_writer"));
  }
  // Returns false (and counts) if DDS refused the sample (e.g. a reliable writer timed out).
  bool write(const T& sample) {
    const dds_return_t rc = dds_write(w_.get(), &sample);
    if (rc < 0) ++failed_;
    return rc >= 0;
  }
  int matched_readers() const;
  std::uint64_t failed_writes() const { return failed_; }
  dds_entity_t get() const { return w_.get(); }
  const std::string& topic() const { return topic_name_; }

 private:
  Entity w_;
  std::string topic_name_;
  std::uint64_t failed_ = 0;
};

template <class T>
class Reader {
 public:
  Reader(const Participant& pp, const dds_topic_descriptor_t& desc, const std::string& topic,
         const QosProfile& qos)
      : topic_name_(topic) {
    Qos q(qos);
    r_ = Entity(check(dds_create_reader(pp.get(), make_topic(pp, desc, topic), q.get(), nullptr),
                      "dds_create_reader"));
  }
  // Takes up to `max` samples; calls on_sample(const T&, const dds_sample_info_t&) for each
  // valid one and returns how many it took (invalid ones, i.e. instance-state changes, are skipped
  // but counted in invalid_seen()).
  template <class F>
  int take(F&& on_sample, int max = 64) {
    constexpr int kBatch = 64;
    void* buf[kBatch] = {nullptr};
    dds_sample_info_t info[kBatch];
    int total = 0;
    while (total < max) {
      const int want = std::min(kBatch, max - total);
      const dds_return_t n =
          dds_take(r_.get(), buf, info, static_cast<size_t>(want), static_cast<uint32_t>(want));
      if (n <= 0) break;
      for (int i = 0; i < n; ++i) {
        if (info[i].valid_data)
          on_sample(*static_cast<const T*>(buf[i]), info[i]);
        else
          ++invalid_;
      }
      dds_return_loan(r_.get(), buf, n);
      total += n;
      if (n < want) break;
    }
    return total;
  }
  // Blocks until data is available or the timeout passes; true if data is available.
  bool wait(std::chrono::milliseconds timeout);
  int matched_writers() const;
  int alive_writers() const;  // writers whose liveliness is currently asserted
  std::uint64_t invalid_seen() const { return invalid_; }
  dds_entity_t get() const { return r_.get(); }
  const std::string& topic() const { return topic_name_; }

 private:
  Entity r_;
  std::string topic_name_;
  std::uint64_t invalid_ = 0;
};

// Out-of-line helpers the templates use.
int publication_matched_count(dds_entity_t writer);
int subscription_matched_count(dds_entity_t reader);
int liveliness_alive_count(dds_entity_t reader);
bool wait_for_data(dds_entity_t reader, std::chrono::milliseconds timeout);

template <class T>
int Writer<T>::matched_readers() const {
  return publication_matched_count(w_.get());
}
template <class T>
bool Reader<T>::wait(std::chrono::milliseconds timeout) {
  return wait_for_data(r_.get(), timeout);
}
template <class T>
int Reader<T>::matched_writers() const {
  return subscription_matched_count(r_.get());
}
template <class T>
int Reader<T>::alive_writers() const {
  return liveliness_alive_count(r_.get());
}

// Real-time scheduling for the link's latency-critical threads: the thread that writes
// a stream, Cyclone's receive threads (best-effort samples are delivered to readers on them) and the
// thread that takes them. On 2 cores shared with compilers, a normal (SCHED_OTHER) thread woken by a
// sample can wait milliseconds behind a compiler (one 4 ms tick at HZ=250); a SCHED_FIFO thread
// preempts it. Needs root, CAP_SYS_NICE or RLIMIT_RTPRIO >= priority; without that nothing changes
// and the result says so (the link still works, only with normal latency).
inline constexpr int kLinkRealtimePriority = 20;  // SCHED_FIFO 1..99, below threaded interrupts (50)
struct RealtimeResult {
  int raised = 0;   // threads now SCHED_FIFO at the priority
  int refused = 0;  // threads the kernel would not raise (no permission)
  bool complete() const { return raised > 0 && refused == 0; }
};
// The calling thread. Threads it creates afterwards inherit the policy (pthread's default). Throws
// DdsError if priority is outside 1..99.
RealtimeResult make_current_thread_realtime(int priority = kLinkRealtimePriority);
// Cyclone's receive threads of this process ("recv", "recvUC", "recvMC"), found by name in
// /proc/self/task; call it once a Participant of the domain exists. (Cyclone 0.10.2's XML
// <Threads> can set "recv" only, and a realtime class there makes participant creation fail
// without permission.) Throws DdsError if priority is outside 1..99.
RealtimeResult make_receive_threads_realtime(int priority = kLinkRealtimePriority);
// True if the thread with this Linux thread id (0 = the calling thread) runs SCHED_FIFO.
bool thread_is_realtime(int tid = 0);
// The calling thread back to normal scheduling (SCHED_OTHER), e.g. one that does disk work and would
// otherwise inherit a real-time policy; threads it creates afterwards inherit that.
void make_current_thread_normal();

// A data-available listener on `reader`: fn(reader, arg) runs on the Cyclone thread that delivers a
// sample (a receive thread for best-effort data), for each arrival. fn == nullptr removes it. Both
// wait for a callback in progress to return, so after removing none runs. Throws DdsError.
void set_data_available_listener(dds_entity_t reader, dds_on_data_available_fn fn, void* arg);

// A mutex for state a listener (on a receive thread, real-time in a deployment) shares with
// normal-priority threads: priority inheritance, so a normal thread preempted while holding it is
// raised until it lets go instead of stalling the receive thread. Lockable (std::unique_lock).
class ListenerMutex {
 public:
  ListenerMutex();
  ~ListenerMutex();
  ListenerMutex(const ListenerMutex&) = delete;
  ListenerMutex& operator=(const ListenerMutex&) = delete;
  void lock();
  void unlock();
  bool try_lock();

 private:
  pthread_mutex_t m_;  // <pthread.h> comes with dds/dds.h
};

// Wall clock (CLOCK_REALTIME) in ns since the Unix epoch: the `stamp_ns` of every message.
std::int64_t wall_clock_ns();

// Copies a std::string into a bounded IDL string (char[N]), truncating; always NUL-terminated.
template <std::size_t N>
void copy_bounded(char (&dst)[N], const std::string& src) {
  const std::size_t n = std::min(src.size(), N - 1);
  src.copy(dst, n);
  dst[n] = '\0';
}

}  // namespace s2d::dds
