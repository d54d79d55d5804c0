#include "console/dds/dds_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "console/dds/trial_track.hpp"
#include "shared/core/error.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::console {
namespace {

namespace topics = dds::topics;

// A `started` stamped this long before the recorder began came from the writer's history.
constexpr std::int64_t kHistorySlackNs = 2'000'000'000;
constexpr std::int64_t kJoinWindowNs = 3'000'000'000;  // statuses this early describe the trial we joined
constexpr std::size_t kMaxPendingTrials = 16;

// The recorder's own reader side of a best-effort stream: the topic's QoS with a deeper history, so a
// listener that cannot keep up for a moment loses nothing: ~8 s of 500 Hz telemetry, ~4 s of 30 Hz
// ROI. A reader's KEEP_LAST depth is its own; it never affects the writer.
dds::QosProfile recorder_stream_qos(dds::QosProfile p, int depth) {
  p.history_depth = std::max(p.history_depth, depth);
  return p;
}

using Lock = std::unique_lock<dds::ListenerMutex>;

}  // namespace

struct DdsRecorder::Impl {
  Impl(const dds::Participant& pp, DdsRecorderOptions o)
      : opt(std::move(o)),
        telemetry(pp, s2d_msg_Telemetry_desc, topics::kTelemetry,
                  recorder_stream_qos(topics::telemetry_qos(), 4096)),
        roi(pp, s2d_msg_RoiImage_desc, topics::kRoi, recorder_stream_qos(topics::roi_qos(), 128)),
        events(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos()),
        truth(pp, s2d_msg_SimTruth_desc, topics::kSimTruth, topics::sim_truth_qos()),
        status(pp, s2d_msg_AgentStatus_desc, topics::kAgentStatus, topics::agent_status_qos()),
        start_ns(dds::wall_clock_ns()),
        hold(opt.hold_s, opt.max_held_per_trial, opt.max_held_bytes) {
    waitset = dds::Entity(dds::check(dds_create_waitset(pp.get()), "dds_create_waitset"));
    wake = dds::Entity(dds::check(dds_create_guardcondition(pp.get()), "dds_create_guardcondition"));
    dds::check(dds_waitset_attach(waitset.get(), wake.get(), 0), "dds_waitset_attach");
    // The streams are taken by their listeners; the recording thread waits for events and status.
    for (dds_entity_t r : {events.get(), status.get()}) {
      conditions.emplace_back(
          dds::check(dds_create_readcondition(r, DDS_ANY_STATE), "dds_create_readcondition"));
      dds::check(dds_waitset_attach(waitset.get(), conditions.back().get(), 0), "dds_waitset_attach");
    }
  }

  DdsRecorderOptions opt;
  dds::Reader<s2d_msg_Telemetry> telemetry;
  dds::Reader<s2d_msg_RoiImage> roi;
  dds::Reader<s2d_msg_TrialEvent> events;
  dds::Reader<s2d_msg_SimTruth> truth;
  dds::Reader<s2d_msg_AgentStatus> status;
  dds::Entity waitset;
  dds::Entity wake;
  std::vector<dds::Entity> conditions;
  std::int64_t start_ns;  // wall clock when recording began: older `started` events are history

  // Shared by the listeners, the recording thread, stats() and trials(), all under `m`. Only the
  // recording thread adds to or removes from `open` and the uid sets.
  mutable dds::ListenerMutex m;  // priority inheritance: see dds.hpp
  std::map<std::uint64_t, std::unique_ptr<TrialTrack>> open;
  std::map<std::uint64_t, std::unique_ptr<TrialTrack>> closing;  // being finished in the store
  std::map<std::uint64_t, EventMsg> deferred;                    // historic starts awaiting a live sign
  std::map<std::uint64_t, std::vector<TrialEvent>> pending;      // events before their `started`
  SampleHold hold;  // stream samples before their `started`, truth while no trial is open
  std::set<std::uint64_t> closed_uids;
  std::set<std::uint64_t> refused_uids;
  std::vector<TrialRecording> closed;
  std::vector<std::uint64_t> order;  // trial uids in the order they opened
  std::string agent_version;         // from the agent's status
  std::string agent_backend;
  std::uint64_t joinable_uid = 0;  // a trial already running when recording began (from the status)
  std::string joinable_kind;
  DdsRecorderStats st;
  LatencyHistogram lat_telemetry, lat_roi, lat_event, lat_truth;
  bool writers_seen = false;  // some telemetry or event writer has matched
  bool wake_wanted = false;   // a listener held samples of a trial the recording thread can open

  std::atomic<bool> stopping{false};
  std::thread thread;

  // Listener side: Cyclone's receive thread, or the constructor's first drain.
  template <class T, dds::Reader<T> Impl::*R, void (Impl::*Handle)(const T&, SteadyTime),
            std::int64_t db::StreamCounts::*Taken>
  static void available(dds_entity_t, void* self);  // a stream's data-available listener
  // The three streams' readers and listeners (telemetry, ROI, truth).
  std::array<std::pair<dds_entity_t, dds_on_data_available_fn>, 3> stream_listeners();
  void drain_streams();  // what arrived before the listeners were set (a later arrival takes it too)
  void set_listeners(bool on);
  template <class F>
  void take_streams(F&& take);
  template <class Msg, class Convert, class Record>
  void handle_stream(const Msg& msg, LatencyHistogram& latency, Refusal refusal, SteadyTime now,
                     Convert convert, Record record);
  void handle_telemetry(const s2d_msg_Telemetry& msg, SteadyTime now);
  void handle_frame(const s2d_msg_RoiImage& msg, SteadyTime now);
  void handle_truth(const s2d_msg_SimTruth& msg, SteadyTime now);
  bool may_hold(std::uint64_t uid);  // false (and counted) for a closed or refused trial
  void hold_sample(std::uint64_t uid, StreamSample s, SteadyTime now);

  // Recording thread. `lock` holds `m`; opening a trial releases it while the store opens.
  void run();
  void step(SteadyTime now);
  void handle_event(const EventMsg& e, const std::set<std::uint64_t>& ended_in_batch, SteadyTime now,
                    Lock& lock);
  void handle_status(const StatusMsg& s, SteadyTime now, Lock& lock);
  TrialTrack* open_trial(const EventMsg& started, SteadyTime now, Lock& lock);
  void open_held(SteadyTime now, Lock& lock);  // deferred or joinable trials whose samples came
  void replay_held(TrialTrack& t, SteadyTime now);
  void expire_held(SteadyTime now);
  std::vector<std::uint64_t> due_to_close(SteadyTime now, bool writers_gone);
  void begin_close(std::uint64_t uid, db::TrialStatus status, const std::string& note);
  void finish_closing(const std::vector<std::uint64_t>& uids, Lock& lock);
  TrialRecording live_info(const TrialTrack& t) const;
};

// ---- listeners -------------------------------------------------------------------------------------

template <class T, dds::Reader<T> DdsRecorder::Impl::*R,
          void (DdsRecorder::Impl::*Handle)(const T&, SteadyTime), std::int64_t db::StreamCounts::*Taken>
void DdsRecorder::Impl::available(dds_entity_t, void* self) {
  auto* me = static_cast<Impl*>(self);
  me->take_streams([me](SteadyTime now) {
    (me->*R).take(
        [&](const T& s, const dds_sample_info_t&) {
          ++(me->st.taken.*Taken);
          (me->*Handle)(s, now);
        },
        4096);
  });
}

// Takes and handles under `m`, so that samples of one stream are handled in the order taken even
// when two receive threads (or the first drain) deliver at once. Nothing here waits on SQLite.
template <class F>
void DdsRecorder::Impl::take_streams(F&& take) {
  bool wake_now = false;
  try {
    Lock lock(m);
    take(std::chrono::steady_clock::now());
    wake_now = std::exchange(wake_wanted, false);
  } catch (const std::exception& ex) {  // never into Cyclone's C code
    Lock lock(m);
    st.last_error = fmt::format("taking a stream sample: {}", ex.what());
  }
  if (wake_now) dds_set_guardcondition(wake.get(), true);
}

std::array<std::pair<dds_entity_t, dds_on_data_available_fn>, 3> DdsRecorder::Impl::stream_listeners() {
  return {
      {{telemetry.get(), &available<s2d_msg_Telemetry, &Impl::telemetry, &Impl::handle_telemetry,
                                    &db::StreamCounts::telemetry>},
       {roi.get(), &available<s2d_msg_RoiImage, &Impl::roi, &Impl::handle_frame, &db::StreamCounts::frames>},
       {truth.get(),
        &available<s2d_msg_SimTruth, &Impl::truth, &Impl::handle_truth, &db::StreamCounts::truth>}}};
}

void DdsRecorder::Impl::drain_streams() {
  for (const auto& [reader, fn] : stream_listeners()) fn(reader, this);
}

void DdsRecorder::Impl::set_listeners(bool on) {
  for (const auto& [reader, fn] : stream_listeners())
    dds::set_data_available_listener(reader, on ? fn : nullptr, this);
}

bool DdsRecorder::Impl::may_hold(std::uint64_t uid) {
  if (closed_uids.count(uid) != 0) {
    ++st.late;
    return false;
  }
  if (refused_uids.count(uid) != 0) {
    ++st.hostile.unknown_trial;
    return false;
  }
  return true;
}

void DdsRecorder::Impl::hold_sample(std::uint64_t uid, StreamSample s, SteadyTime now) {
  if (!hold.hold(uid, std::move(s), now)) {
    ++st.held_overflow;
    return;
  }
  if (deferred.count(uid) != 0 || (uid == joinable_uid && !joinable_kind.empty())) wake_wanted = true;
}

// Telemetry and ROI alike: counted, judged, copied out of the loan, then recorded into the open
// trial or held for one not started yet.
template <class Msg, class Convert, class Record>
void DdsRecorder::Impl::handle_stream(const Msg& msg, LatencyHistogram& latency, Refusal refusal,
                                      SteadyTime now, Convert convert, Record record) {
  latency.add(dds::wall_clock_ns() - msg.stamp_ns);
  if (msg.trial_uid == 0) {
    ++st.hostile.unknown_trial;
    return;
  }
  auto it = open.find(msg.trial_uid);
  if (it != open.end())
    it->second->last_heard = now;
  else if (!may_hold(msg.trial_uid))
    return;
  if (refusal != Refusal::none) {
    count_refusal(st.hostile, refusal);
    return;
  }
  decltype(convert(msg)) w;
  try {
    w = convert(msg);
  } catch (const msg::WireError&) {
    ++st.hostile.invalid_field;
    return;
  }
  if (it == open.end())
    hold_sample(msg.trial_uid, std::move(w), now);
  else
    record(*it->second, std::move(w));
}

void DdsRecorder::Impl::handle_telemetry(const s2d_msg_Telemetry& msg, SteadyTime now) {
  handle_stream(
      msg, lat_telemetry, check_telemetry(msg), now,
      [](const s2d_msg_Telemetry& m) { return msg::from_msg(m); },
      [this](TrialTrack& t, msg::TelemetryWire w) { record_telemetry(t, w, st); });
}

void DdsRecorder::Impl::handle_frame(const s2d_msg_RoiImage& msg, SteadyTime now) {
  handle_stream(
      msg, lat_roi, check_frame(msg, opt), now,
      [this](const s2d_msg_RoiImage& m) { return msg::from_msg(m, opt.max_roi_bytes); },  // a copy
      [this](TrialTrack& t, msg::RoiImageWire w) { record_frame(t, std::move(w), st); });
}

void DdsRecorder::Impl::handle_truth(const s2d_msg_SimTruth& msg, SteadyTime now) {
  lat_truth.add(dds::wall_clock_ns() - msg.stamp_ns);
  if (!finite_time(msg.sim_t_s, msg.stamp_ns)) {
    ++st.hostile.non_finite_time;
    return;
  }
  msg::TruthWire w;
  try {
    w = msg::from_msg(msg);
  } catch (const msg::WireError&) {
    ++st.hostile.invalid_field;
    return;
  }
  if (open.size() == 1) {
    record_truth(*open.begin()->second, PendingTruth{msg.stamp_ns, w.sample}, st);
  } else if (!open.empty()) {
    ++st.truth_outside_trial;
  } else {  // perhaps a trial whose `started` is still on its way
    if (!hold.hold_truth(PendingTruth{msg.stamp_ns, w.sample}, now)) ++st.truth_outside_trial;
  }
}

// ---- recording thread ------------------------------------------------------------------------------

TrialRecording DdsRecorder::Impl::live_info(const TrialTrack& t) const {
  TrialRecording r = t.info;
  if (t.store) {
    const auto p = t.store->progress();
    r.committed = p.committed;
    r.dropped = p.dropped;
    r.rejected = p.rejected;
  }
  return r;
}

TrialTrack* DdsRecorder::Impl::open_trial(const EventMsg& e, SteadyTime now, Lock& lock) {
  auto refuse = [&](std::string why) {
    ++st.hostile.bad_start;
    st.last_error = std::move(why);
    refused_uids.insert(e.trial_uid);
    deferred.erase(e.trial_uid);
    std::int64_t expired = 0;
    st.hostile.unknown_trial += static_cast<std::int64_t>(hold.release(e.trial_uid, now, expired).size());
    st.hostile.unknown_trial += expired;
    return nullptr;
  };
  std::string why;
  const auto spec = trial_spec(e, st.truth_writers > 0 || agent_backend == "sim", agent_version, why);
  if (!spec) return refuse(std::move(why));
  // Opening the store waits on SQLite: the listeners go on meanwhile (this trial's samples are held).
  std::unique_ptr<db::Recorder> store;
  std::string error;
  lock.unlock();
  try {
    store = std::make_unique<db::Recorder>(opt.db_path, *spec, opt.recorder);
  } catch (const std::exception& ex) {
    error = ex.what();
  }
  lock.lock();
  if (!store) return refuse(fmt::format("trial {}: {}", e.trial_uid, error));
  auto t = std::make_unique<TrialTrack>();
  t->store = std::move(store);
  t->info.trial_uid = e.trial_uid;
  t->info.trial_id = t->store->trial_id();
  t->info.kind = spec->kind;
  t->last_heard = now;
  t->silence_s = trial_silence_s(e.json, opt.agent_silence_s);
  t->tap = opt.tap;
  if (opt.tap) opt.tap->trial_opened(e.trial_uid, t->info.trial_id, t->info.kind, e.json);
  auto store_event = [&](const TrialEvent& ev) {
    t->store->record(ev);
    if (opt.tap) opt.tap->event(e.trial_uid, ev);
    ++t->info.received.events;
  };
  store_event(event_from_text(e.t_s, e.kind, e.detail));
  if (auto p = pending.find(e.trial_uid); p != pending.end()) {
    for (const auto& ev : p->second) store_event(ev);
    pending.erase(p);
  }
  deferred.erase(e.trial_uid);
  order.push_back(e.trial_uid);
  auto* raw = t.get();
  open.emplace(e.trial_uid, std::move(t));
  replay_held(*raw, now);
  return raw;
}

void DdsRecorder::Impl::replay_held(TrialTrack& t, SteadyTime now) {
  std::int64_t expired = 0;
  for (auto& s : hold.release(t.info.trial_uid, now, expired)) {
    ++st.held_replayed;
    if (auto* w = std::get_if<msg::TelemetryWire>(&s))
      record_telemetry(t, *w, st);
    else
      record_frame(t, std::move(std::get<msg::RoiImageWire>(s)), st);
  }
  st.hostile.unknown_trial += expired;  // came more than hold_s before their `started`
  std::int64_t truth_expired = 0;
  auto truth_held = hold.release_truth(now, truth_expired);
  st.truth_outside_trial += truth_expired;
  if (open.size() != 1) {  // truth belongs to the one open trial only
    st.truth_outside_trial += static_cast<std::int64_t>(truth_held.size());
    return;
  }
  for (auto& p : truth_held) record_truth(t, std::move(p), st);
}

void DdsRecorder::Impl::expire_held(SteadyTime now) {
  const auto expired = hold.expire(now);
  st.hostile.unknown_trial += expired.streams;
  st.truth_outside_trial += expired.truth;
}

void DdsRecorder::Impl::open_held(SteadyTime now, Lock& lock) {
  for (std::uint64_t uid : hold.uids()) {
    if (open.count(uid) != 0 || refused_uids.count(uid) != 0) continue;
    if (auto d = deferred.find(uid); d != deferred.end()) {
      const EventMsg started = d->second;  // open_trial erases the entry
      open_trial(started, now, lock);
    } else if (uid == joinable_uid && !joinable_kind.empty()) {
      // Joined mid-trial and its `started` is gone from the agent's history (a late joiner may get
      // only the last events): record the rest under the kind the agent's status names.
      const EventMsg joined = joined_mid_trial(uid, joinable_kind, hold.first_t_s(uid));
      open_trial(joined, now, lock);
    }
  }
}

void DdsRecorder::Impl::handle_event(const EventMsg& e, const std::set<std::uint64_t>& ended_in_batch,
                                     SteadyTime now, Lock& lock) {
  lat_event.add(dds::wall_clock_ns() - e.stamp_ns);
  if (e.trial_uid == 0) {
    ++st.events_without_trial;
    return;
  }
  if (closed_uids.count(e.trial_uid) != 0) {
    ++st.late;
    return;
  }
  if (refused_uids.count(e.trial_uid) != 0) {
    ++st.hostile.unknown_trial;
    return;
  }
  if (e.kind == "started") {
    if (open.count(e.trial_uid) != 0) return;  // a repeat from history
    if (e.stamp_ns < start_ns - kHistorySlackNs) {
      // From the agent's history: a trial that is already over (its end in the same delivery) is not
      // recorded; one still running opens on its first live telemetry or status.
      if (ended_in_batch.count(e.trial_uid) == 0) deferred[e.trial_uid] = e;
      return;
    }
    open_trial(e, now, lock);
    return;
  }
  auto it = open.find(e.trial_uid);
  if (it == open.end()) {
    if (is_end(e.kind)) {
      deferred.erase(e.trial_uid);
      pending.erase(e.trial_uid);
      return;
    }
    auto& q = pending[e.trial_uid];
    if (q.size() >= opt.max_pending_events || pending.size() > kMaxPendingTrials) {
      ++st.hostile.unknown_trial;
      if (q.empty()) pending.erase(e.trial_uid);
      return;
    }
    q.push_back(event_from_text(e.t_s, e.kind, e.detail));
    return;
  }
  record_event(*it->second, e, now, opt.close_grace_s);
}

void DdsRecorder::Impl::handle_status(const StatusMsg& s, SteadyTime now, Lock& lock) {
  agent_version = s.version;
  agent_backend = s.backend;
  // Only a trial running when recording began may be joined without its `started`; later trials
  // always bring theirs (reliable), so their early samples are never guessed into a trial.
  if (dds::wall_clock_ns() - start_ns < kJoinWindowNs && s.trial_uid != 0) {
    joinable_uid = s.trial_uid;
    joinable_kind = s.trial_kind;
  }
  if (s.trial_uid == 0) return;
  if (auto it = open.find(s.trial_uid); it != open.end()) {
    it->second->last_heard = now;
  } else if (auto d = deferred.find(s.trial_uid); d != deferred.end()) {
    const EventMsg started = d->second;
    open_trial(started, now, lock);
  }
}

void DdsRecorder::Impl::begin_close(std::uint64_t uid, db::TrialStatus status, const std::string& note) {
  auto it = open.find(uid);
  it->second->close_status = status;
  it->second->close_note = note;
  closing.emplace(uid, std::move(it->second));
  open.erase(it);
  closed_uids.insert(uid);  // from now on its samples count as late
}

std::vector<std::uint64_t> DdsRecorder::Impl::due_to_close(SteadyTime now, bool writers_gone) {
  std::vector<std::pair<std::uint64_t, CloseReason>> due;
  for (const auto& [uid, t] : open)
    if (auto why = close_reason(*t, now, writers_gone)) due.emplace_back(uid, std::move(*why));
  std::vector<std::uint64_t> uids;
  for (auto& [uid, why] : due) {
    begin_close(uid, why.status, why.note);
    uids.push_back(uid);
  }
  return uids;
}

// Finishing a trial in the store waits on SQLite: done without the lock, the trial parked in
// `closing` meanwhile (its samples already count as late).
void DdsRecorder::Impl::finish_closing(const std::vector<std::uint64_t>& uids, Lock& lock) {
  for (std::uint64_t uid : uids) {
    TrialTrack* t = closing.at(uid).get();
    const db::TrialStatus status = t->close_status;
    const std::string note = t->close_note;
    lock.unlock();
    db::RecorderProgress p;
    std::string error;
    try {
      p = t->store->finish(status, note);
    } catch (const std::exception& ex) {
      error = ex.what();
    }
    lock.lock();
    if (error.empty()) {
      t->info.committed = p.committed;
      t->info.dropped = p.dropped;
      t->info.rejected = p.rejected;
    } else {
      st.last_error = fmt::format("trial {}: closing: {}", uid, error);
      const db::RecorderProgress last = t->store->progress();  // what its last good commit holds
      t->info.committed = last.committed;
      t->info.dropped = last.dropped;
      t->info.rejected = last.rejected;
    }
    t->info.status = status;
    t->info.note = note;
    closed.push_back(t->info);
    ++st.closed_trials;
    closing.erase(uid);
    if (opt.on_trial_closed || opt.tap) {
      const TrialRecording info = closed.back();
      lock.unlock();
      if (opt.tap) opt.tap->trial_closed(info);
      if (opt.on_trial_closed) opt.on_trial_closed(info);
      lock.lock();
    }
  }
}

void DdsRecorder::Impl::step(SteadyTime now) {
  // DDS calls first, without the lock the listeners need.
  const int telemetry_writers = telemetry.matched_writers();
  const int event_writers = events.matched_writers();
  const int roi_writers = roi.matched_writers();
  const int truth_writers = truth.matched_writers();
  HostileCounts refused;  // counted under the lock below
  std::vector<EventMsg> batch;
  std::int64_t taken = 0;
  events.take(
      [&](const s2d_msg_TrialEvent& m, const dds_sample_info_t&) {
        ++taken;
        if (auto e = copy_event(m, refused)) batch.push_back(std::move(*e));
      },
      4096);
  std::vector<StatusMsg> statuses;
  std::int64_t statuses_taken = 0;
  status.take(
      [&](const s2d_msg_AgentStatus& m, const dds_sample_info_t&) {
        ++statuses_taken;
        if (auto s = copy_status(m, refused)) statuses.push_back(std::move(*s));
      },
      64);
  std::set<std::uint64_t> ended;
  for (const auto& e : batch)
    if (is_end(e.kind)) ended.insert(e.trial_uid);

  Lock lock(m);
  st.telemetry_writers = telemetry_writers;
  st.event_writers = event_writers;
  st.roi_writers = roi_writers;
  st.truth_writers = truth_writers;
  if (telemetry_writers > 0 || event_writers > 0) writers_seen = true;
  st.taken.events += taken;
  st.status_taken += statuses_taken;
  st.hostile.non_finite_time += refused.non_finite_time;
  st.hostile.invalid_field += refused.invalid_field;
  for (const auto& e : batch) handle_event(e, ended, now, lock);
  // Status before the held samples are judged: a deferred trial it names opens and takes them.
  for (const auto& s : statuses) handle_status(s, now, lock);
  open_held(now, lock);
  expire_held(now);
  const bool writers_gone = writers_seen && telemetry_writers == 0 && event_writers == 0;
  const auto due = due_to_close(now, writers_gone);
  st.open_trials = static_cast<int>(open.size());
  finish_closing(due, lock);
}

void DdsRecorder::Impl::run() {
  dds::make_current_thread_normal();  // disk work (and the store's writers it starts) never real-time
  while (!stopping.load()) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(50));
    bool woken = false;
    dds_take_guardcondition(wake.get(), &woken);  // re-armed: a listener may set it again
    step(std::chrono::steady_clock::now());
  }
  // The listeners are gone (stop() removed them): what is still held never got its trial.
  Lock lock(m);
  const auto dropped = hold.clear();
  st.hostile.unknown_trial += dropped.streams;
  st.truth_outside_trial += dropped.truth;
  std::vector<std::uint64_t> all;
  for (const auto& [uid, t] : open) all.push_back(uid);
  for (std::uint64_t uid : all)
    begin_close(uid, db::TrialStatus::interrupted, "interrupted: recording stopped before the trial ended");
  st.open_trials = 0;
  finish_closing(all, lock);
}

DdsRecorder::DdsRecorder(const dds::Participant& pp, DdsRecorderOptions options) {
  if (options.db_path.empty()) throw ConfigError("DDS recorder: no database file given");
  if (!(options.agent_silence_s >= 0.1 && options.agent_silence_s <= 3600.0))
    throw ConfigError(
        fmt::format("DDS recorder: agent silence {} s must be in [0.1, 3600]", options.agent_silence_s));
  if (!(options.close_grace_s >= 0.0 && options.close_grace_s <= 10.0))
    throw ConfigError(
        fmt::format("DDS recorder: close grace {} s must be in [0, 10]", options.close_grace_s));
  if (options.max_roi_bytes == 0 || options.max_roi_side_px <= 0)
    throw ConfigError("DDS recorder: the ROI image limits must be positive");
  if (!(options.hold_s >= 0.0 && options.hold_s <= 60.0))
    throw ConfigError(fmt::format("DDS recorder: hold {} s must be in [0, 60]", options.hold_s));
  if (options.max_held_per_trial > 1'000'000 || options.max_held_bytes > (std::size_t{1} << 30))
    throw ConfigError("DDS recorder: the hold bounds must be at most 1e6 samples and 1 GiB");
  impl_ = std::make_unique<Impl>(pp, std::move(options));
  impl_->thread = std::thread([this] { impl_->run(); });
  try {
    impl_->set_listeners(true);
  } catch (...) {
    stop();
    throw;
  }
  impl_->drain_streams();
}

DdsRecorder::~DdsRecorder() {
  stop();
}

void DdsRecorder::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  try {
    impl_->set_listeners(false);
  } catch (const dds::DdsError&) {  // the reader is gone already: no callback can run
  }
  impl_->stopping.store(true);
  dds_set_guardcondition(impl_->wake.get(), true);
  impl_->thread.join();
}

DdsRecorderStats DdsRecorder::stats() const {
  Lock lock(impl_->m);
  DdsRecorderStats s = impl_->st;
  s.telemetry_latency = impl_->lat_telemetry.summary();
  s.roi_latency = impl_->lat_roi.summary();
  s.event_latency = impl_->lat_event.summary();
  s.truth_latency = impl_->lat_truth.summary();
  return s;
}

std::vector<TrialRecording> DdsRecorder::trials() const {
  Lock lock(impl_->m);
  std::vector<TrialRecording> out;
  for (std::uint64_t uid : impl_->order) {
    if (auto it = impl_->open.find(uid); it != impl_->open.end()) {
      out.push_back(impl_->live_info(*it->second));
    } else if (auto c = impl_->closing.find(uid); c != impl_->closing.end()) {
      out.push_back(c->second->info);
    } else {
      for (const auto& c : impl_->closed)
        if (c.trial_uid == uid) out.push_back(c);
    }
  }
  return out;
}

}  // namespace s2d::console
