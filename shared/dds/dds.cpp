#include "shared/dds/dds.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <fmt/format.h>

namespace s2d::dds {

dds_entity_t check(dds_entity_t rc, const char* what) {
  if (rc < 0) throw DdsError(fmt::format("{} failed: {}", what, dds_strretcode(rc)));
  return rc;
}

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    if (e_ > 0) dds_delete(e_);
    e_ = std::exchange(o.e_, 0);
  }
  return *this;
}

Entity::~Entity() {
  if (e_ > 0) dds_delete(e_);
}

QosProfile best_effort(int depth) {
  return {false, false, depth, 0};
}
QosProfile reliable_volatile(int depth) {
  return {true, false, depth, 0};
}
QosProfile reliable_transient(int depth) {
  return {true, true, depth, 0};
}

Qos::Qos(const QosProfile& p) : q_(dds_create_qos()) {
  if (p.reliable)
    dds_qset_reliability(q_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  else
    dds_qset_reliability(q_, DDS_RELIABILITY_BEST_EFFORT, 0);
  const int depth = p.history_depth < 1 ? 1 : p.history_depth;
  dds_qset_durability(q_, p.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q_, DDS_HISTORY_KEEP_LAST, depth);
  // Without a durability-service history Cyclone keeps one sample for late joiners, whatever the
  // writer's history depth: a late recorder would see only the last event.
  if (p.transient_local)
    dds_qset_durability_service(q_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  if (p.liveliness_lease_ms > 0)
    dds_qset_liveliness(q_, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(p.liveliness_lease_ms));
}

Qos::~Qos() {
  dds_delete_qos(q_);
}

Participant::Participant(int domain_id) : domain_(domain_id) {
  if (domain_id < 0 || domain_id > 232)
    throw DdsError(fmt::format("DDS domain id {} is out of range: use 0..232 (0 on a real Go2)", domain_id));
  pp_ = Entity(check(dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr),
                     "dds_create_participant (check CYCLONEDDS_URI and the network interface)"));
}

dds_entity_t make_topic(const Participant& pp, const dds_topic_descriptor_t& desc, const std::string& name) {
  return check(dds_create_topic(pp.get(), &desc, name.c_str(), nullptr, nullptr),
               fmt::format("dds_create_topic({})", name).c_str());
}

int publication_matched_count(dds_entity_t writer) {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(writer, &st) < 0) return 0;
  return static_cast<int>(st.current_count);
}

int subscription_matched_count(dds_entity_t reader) {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(reader, &st) < 0) return 0;
  return static_cast<int>(st.current_count);
}

int liveliness_alive_count(dds_entity_t reader) {
  dds_liveliness_changed_status_t st{};
  if (dds_get_liveliness_changed_status(reader, &st) < 0) return 0;
  return static_cast<int>(st.alive_count);
}

bool wait_for_data(dds_entity_t reader, std::chrono::milliseconds timeout) {
  const dds_entity_t pp = dds_get_participant(reader);
  Entity ws(check(dds_create_waitset(pp), "dds_create_waitset"));
  Entity cond(check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  check(dds_waitset_attach(ws.get(), cond.get(), 0), "dds_waitset_attach");
  dds_attach_t xs[1];
  const dds_return_t n = dds_waitset_wait(ws.get(), xs, 1, DDS_MSECS(timeout.count()));
  cond = Entity();  // detach before the waitset goes
  return n > 0;
}

namespace {

void check_realtime_priority(int priority) {
  const int lo = sched_get_priority_min(SCHED_FIFO), hi = sched_get_priority_max(SCHED_FIFO);
  if (priority < lo || priority > hi)
    throw DdsError(fmt::format("real-time priority {} is out of range {}..{}", priority, lo, hi));
}

// Cyclone 0.10.2 names them "recv" (discovery, or everything without MultipleReceiveThreads),
// "recvUC" (unicast data) and "recvMC" (multicast data).
bool is_cyclone_receive_thread(const std::string& name) {
  return name == "recv" || name == "recvUC" || name == "recvMC" || name == "recvMCUC";
}

}  // namespace

RealtimeResult make_current_thread_realtime(int priority) {
  check_realtime_priority(priority);
  sched_param sp{};
  sp.sched_priority = priority;
  RealtimeResult r;
  (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0 ? r.raised : r.refused) = 1;
  return r;
}

RealtimeResult make_receive_threads_realtime(int priority) {
  check_realtime_priority(priority);
  sched_param sp{};
  sp.sched_priority = priority;
  // A Cyclone thread names itself once it runs, which on a busy machine can be a while after
  // dds_create_participant returned: scan until some are found and a further scan finds no more
  // (up to a second).
  std::map<pid_t, bool> seen;  // tid -> raised
  std::size_t before = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
      std::ifstream comm(task.path() / "comm");
      std::string name;
      if (!std::getline(comm, name) || !is_cyclone_receive_thread(name)) continue;
      const pid_t tid = static_cast<pid_t>(std::stol(task.path().filename().string()));
      if (seen.count(tid) == 0) seen[tid] = sched_setscheduler(tid, SCHED_FIFO, &sp) == 0;
    }
    if (!seen.empty() && seen.size() == before) break;
    before = seen.size();
  }
  RealtimeResult r;
  for (const auto& [tid, raised] : seen) (raised ? r.raised : r.refused) += 1;
  return r;
}

bool thread_is_realtime(int tid) {
  return sched_getscheduler(tid == 0 ? static_cast<pid_t>(syscall(SYS_gettid)) : tid) == SCHED_FIFO;
}

void make_current_thread_normal() {
  sched_param sp{};
  sp.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);
}

void set_data_available_listener(dds_entity_t reader, dds_on_data_available_fn fn, void* arg) {
  dds_listener_t* l = nullptr;
  if (fn != nullptr) {
    l = dds_create_listener(arg);
    dds_lset_data_available(l, fn);
  }
  const dds_return_t rc = dds_set_listener(reader, l);  // waits for a callback in progress
  if (l != nullptr) dds_delete_listener(l);             // the reader keeps its own copy
  check(rc, "dds_set_listener");
}

ListenerMutex::ListenerMutex() {
  pthread_mutexattr_t a;
  pthread_mutexattr_init(&a);
  pthread_mutexattr_setprotocol(&a, PTHREAD_PRIO_INHERIT);
  pthread_mutex_init(&m_, &a);
  pthread_mutexattr_destroy(&a);
}
ListenerMutex::~ListenerMutex() {
  pthread_mutex_destroy(&m_);
}
void ListenerMutex::lock() {
  pthread_mutex_lock(&m_);
}
void ListenerMutex::unlock() {
  pthread_mutex_unlock(&m_);
}
bool ListenerMutex::try_lock() {
  return pthread_mutex_trylock(&m_) == 0;
}

std::int64_t wall_clock_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace s2d::dds
