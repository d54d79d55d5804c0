#include "console/dds/dds_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "console/dds/trial_track.hpp"
#include "shared/core/error.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::console {
namespace {

namespace topics = dds::topics;

// A trial event copied out of the DDS loan.
struct EventMsg {
  std::uint64_t trial_uid = 0;
  std::int64_t stamp_ns = 0;
  double t_s = 0.0;
  std::string kind;
  std::string detail;
  std::string json;
};

bool is_end(const std::string& kind) {
  return kind == "finished" || kind == "aborted";
}

// A `started` stamped this long before the recorder began came from the writer's history.
constexpr std::int64_t kHistorySlackNs = 2'000'000'000;
constexpr std::int64_t kJoinWindowNs = 3'000'000'000;  // statuses this early describe the trial we joined
constexpr std::size_t kMaxPendingTrials = 16;
constexpr std::size_t kMaxPendingTruth = 512;

// The recorder's own reader side of a best-effort stream: the topic's QoS with a deeper history, so a
// recording thread starved of CPU for a few seconds (a loaded laptop) loses nothing: ~8 s of 500 Hz
// telemetry, ~4 s of 30 Hz ROI. A reader's KEEP_LAST depth is its own; it never affects the writer.
dds::QosProfile recorder_stream_qos(dds::QosProfile p, int depth) {
  p.history_depth = std::max(p.history_depth, depth);
  return p;
}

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
        start_ns(dds::wall_clock_ns()) {
    waitset = dds::Entity(dds::check(dds_create_waitset(pp.get()), "dds_create_waitset"));
    wake = dds::Entity(dds::check(dds_create_guardcondition(pp.get()), "dds_create_guardcondition"));
    dds::check(dds_waitset_attach(waitset.get(), wake.get(), 0), "dds_waitset_attach");
    for (dds_entity_t r : {telemetry.get(), roi.get(), events.get(), truth.get(), status.get()}) {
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

  // Owned by the recording thread, read under `m` by stats() and trials().
  mutable std::mutex m;
  std::map<std::uint64_t, std::unique_ptr<TrialTrack>> open;
  std::map<std::uint64_t, EventMsg> deferred;                // historic starts awaiting a live sign
  std::map<std::uint64_t, std::vector<TrialEvent>> pending;  // events before their `started`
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

  std::atomic<bool> stopping{false};
  std::thread thread;

  void run();
  void step(SteadyTime now);
  void handle_event(const EventMsg& e, const std::set<std::uint64_t>& ended_in_batch, SteadyTime now);
  void handle_telemetry(const s2d_msg_Telemetry& msg, SteadyTime now);
  void handle_frame(const s2d_msg_RoiImage& msg, SteadyTime now);
  void handle_truth(const s2d_msg_SimTruth& msg);
  void handle_status(const s2d_msg_AgentStatus& msg, SteadyTime now);
  TrialTrack* open_trial(const EventMsg& started, SteadyTime now);
  // The open trial `uid`, opening a deferred or joinable one (at trial time t_s); counts unknown/late.
  TrialTrack* track_for(std::uint64_t uid, SteadyTime now, double t_s);
  void record_truth(TrialTrack& t, PendingTruth p);
  void close(TrialTrack& t, db::TrialStatus status, const std::string& note);
  void check_timers(SteadyTime now);
  TrialRecording live_info(const TrialTrack& t) const;
};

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

TrialTrack* DdsRecorder::Impl::open_trial(const EventMsg& e, SteadyTime now) {
  db::TrialSpec spec;
  const auto j = nlohmann::json::parse(e.json, nullptr, false);
  if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string()) {
    ++st.hostile.bad_start;
    st.last_error =
        fmt::format("trial {}: `started` without a configuration object naming its kind", e.trial_uid);
    refused_uids.insert(e.trial_uid);
    return nullptr;
  }
  spec.kind = j["kind"].get<std::string>();
  spec.config_json = e.json;
  if (j.contains("seed") && j["seed"].is_number_integer()) spec.seed = j["seed"].get<std::int64_t>();
  // Ground truth exists only in simulation: a truth publisher or the agent's own sim backend says so.
  const bool sim_backend =
      agent_backend == "sim" || (j.contains("backend") && j["backend"].is_string() && j["backend"] == "sim");
  spec.origin =
      (truth.matched_writers() > 0 || sim_backend) ? db::TrialOrigin::simulation : db::TrialOrigin::hardware;
  spec.software_version = !agent_version.empty() ? agent_version : "unknown";
  if (j.contains("course") && j["course"].is_string()) spec.course_name = j["course"].get<std::string>();
  auto t = std::make_unique<TrialTrack>();
  try {
    t->store = std::make_unique<db::Recorder>(opt.db_path, spec, opt.recorder);
  } catch (const std::exception& ex) {
    ++st.hostile.bad_start;
    st.last_error = fmt::format("trial {}: {}", e.trial_uid, ex.what());
    refused_uids.insert(e.trial_uid);
    return nullptr;
  }
  t->info.trial_uid = e.trial_uid;
  t->info.trial_id = t->store->trial_id();
  t->info.kind = spec.kind;
  t->last_heard = now;
  t->silence_s = trial_silence_s(e.json, opt.agent_silence_s);
  auto record_event = [&](const TrialEvent& ev) {
    t->store->record(ev);
    ++t->info.received.events;
  };
  record_event(TrialEvent{e.t_s, e.kind, e.detail});
  if (auto p = pending.find(e.trial_uid); p != pending.end()) {
    for (const auto& ev : p->second) record_event(ev);
    pending.erase(p);
  }
  deferred.erase(e.trial_uid);
  order.push_back(e.trial_uid);
  auto* raw = t.get();
  open.emplace(e.trial_uid, std::move(t));
  return raw;
}

TrialTrack* DdsRecorder::Impl::track_for(std::uint64_t uid, SteadyTime now, double t_s) {
  if (auto it = open.find(uid); it != open.end()) return it->second.get();
  if (auto d = deferred.find(uid); d != deferred.end()) {
    const EventMsg started = d->second;  // open_trial erases the entry
    return open_trial(started, now);
  }
  if (closed_uids.count(uid) != 0) {
    ++st.late;
    return nullptr;
  }
  if (refused_uids.count(uid) == 0 && uid == joinable_uid && !joinable_kind.empty()) {
    // Joined mid-trial and its `started` is gone from the agent's history (a late joiner may get only
    // the last events): record the rest under the kind the agent's status names.
    nlohmann::json cfg{{"kind", joinable_kind}, {"trial_uid", uid}, {"joined_mid_trial", true}};
    EventMsg joined{uid,
                    dds::wall_clock_ns(),
                    t_s,
                    "info",
                    "recording joined mid-trial: the trial's configuration was not received",
                    cfg.dump()};
    return open_trial(joined, now);
  }
  ++st.hostile.unknown_trial;
  return nullptr;
}

void DdsRecorder::Impl::handle_event(const EventMsg& e, const std::set<std::uint64_t>& ended_in_batch,
                                     SteadyTime now) {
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
    open_trial(e, now);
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
    q.push_back(TrialEvent{e.t_s, e.kind, e.detail});
    return;
  }
  TrialTrack& t = *it->second;
  t.last_heard = now;
  std::string detail = e.detail;
  if (is_end(e.kind) && !e.json.empty()) {
    detail += detail.empty() ? e.json : " " + e.json;
    t.info.end_summary_json = e.json;
  }
  t.store->record(TrialEvent{e.t_s, e.kind, detail});
  ++t.info.received.events;
  if (is_end(e.kind) && !t.close_at) {
    t.close_at = now + std::chrono::duration_cast<SteadyTime::duration>(
                           std::chrono::duration<double>(opt.close_grace_s));
    t.close_status = e.kind == "finished" ? db::TrialStatus::finished : db::TrialStatus::aborted;
    t.close_note = e.detail.empty() ? e.kind : e.detail;
  }
}

void DdsRecorder::Impl::handle_telemetry(const s2d_msg_Telemetry& msg, SteadyTime now) {
  lat_telemetry.add(dds::wall_clock_ns() - msg.stamp_ns);
  if (msg.trial_uid == 0) {
    ++st.hostile.unknown_trial;
    return;
  }
  TrialTrack* t = track_for(msg.trial_uid, now, msg.t_s);
  if (t == nullptr) return;
  t->last_heard = now;
  SeqVerdict order = SeqVerdict::next;
  const Refusal r = check_telemetry(*t, msg, order);
  if (r != Refusal::none) {
    count_refusal(st.hostile, r);
    return;
  }
  msg::TelemetryWire w;
  try {
    w = msg::from_msg(msg);
  } catch (const msg::WireError&) {
    ++st.hostile.invalid_field;
    return;
  }
  accept(t->telemetry_order, order, msg.seq, msg.t_s);
  t->info.telemetry_seq_gaps = t->telemetry_order.missing;
  t->info.telemetry_late = t->telemetry_order.late;
  if (order == SeqVerdict::next) t->clock.add_telemetry(msg.t_s, msg.stamp_ns);
  t->store->record(w.sample);
  ++t->info.received.telemetry;
  if (!t->pending_truth.empty()) {
    auto held = std::move(t->pending_truth);
    t->pending_truth.clear();
    for (auto& p : held) record_truth(*t, std::move(p));
  }
}

void DdsRecorder::Impl::handle_frame(const s2d_msg_RoiImage& msg, SteadyTime now) {
  lat_roi.add(dds::wall_clock_ns() - msg.stamp_ns);
  if (msg.trial_uid == 0) {
    ++st.hostile.unknown_trial;
    return;
  }
  TrialTrack* t = track_for(msg.trial_uid, now, msg.t_s);
  if (t == nullptr) return;
  t->last_heard = now;
  SeqVerdict order = SeqVerdict::next;
  const Refusal r = check_frame(*t, msg, opt, order);
  if (r != Refusal::none) {
    count_refusal(st.hostile, r);
    return;
  }
  msg::RoiImageWire w;
  try {
    w = msg::from_msg(msg, opt.max_roi_bytes);
  } catch (const msg::WireError&) {
    ++st.hostile.invalid_field;
    return;
  }
  accept(t->frame_order, order, msg.seq, msg.t_s);
  t->info.frame_seq_gaps = t->frame_order.missing;
  t->info.frame_late = t->frame_order.late;
  t->store->record(db::RoiFrame{w.t_s, w.width_px, w.height_px, std::move(w.encoding), std::move(w.data)});
  ++t->info.received.frames;
}

void DdsRecorder::Impl::record_truth(TrialTrack& t, PendingTruth p) {
  const auto trial_t = t.clock.trial_time_s(p.stamp_ns);
  if (!trial_t) {
    if (t.pending_truth.size() < kMaxPendingTruth)
      t.pending_truth.push_back(std::move(p));
    else
      ++st.truth_outside_trial;
    return;
  }
  if (*trial_t < 0.0) {
    ++st.truth_outside_trial;
    return;
  }
  if (*trial_t <= t.last_truth_t_s) {
    ++st.hostile.out_of_order;
    return;
  }
  t.last_truth_t_s = *trial_t;
  p.sample.t_s = *trial_t;
  t.store->record(p.sample);
  ++t.info.received.truth;
}

void DdsRecorder::Impl::handle_truth(const s2d_msg_SimTruth& msg) {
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
  if (open.size() != 1) {
    ++st.truth_outside_trial;
    return;
  }
  record_truth(*open.begin()->second, PendingTruth{msg.stamp_ns, w.sample});
}

void DdsRecorder::Impl::handle_status(const s2d_msg_AgentStatus& msg, SteadyTime now) {
  ++st.status_taken;
  agent_version = msg::bounded_string(msg.version, sizeof msg.version, "agent_status.version");
  agent_backend =
      msg::bounded_string(msg.robot_backend, sizeof msg.robot_backend, "agent_status.robot_backend");
  // Only a trial running when recording began may be joined without its `started`; later trials
  // always bring theirs (reliable), so their early samples are never guessed into a trial.
  if (dds::wall_clock_ns() - start_ns < kJoinWindowNs && msg.trial_uid != 0) {
    joinable_uid = msg.trial_uid;
    joinable_kind = msg::bounded_string(msg.trial_kind, sizeof msg.trial_kind, "agent_status.trial_kind");
  }
  if (msg.trial_uid == 0) return;
  if (auto it = open.find(msg.trial_uid); it != open.end()) {
    it->second->last_heard = now;
  } else if (deferred.count(msg.trial_uid) != 0) {
    track_for(msg.trial_uid, now, 0.0);
  }
}

void DdsRecorder::Impl::close(TrialTrack& t, db::TrialStatus status, const std::string& note) {
  try {
    const auto p = t.store->finish(status, note);
    t.info.committed = p.committed;
    t.info.dropped = p.dropped;
    t.info.rejected = p.rejected;
  } catch (const std::exception& ex) {
    st.last_error = fmt::format("trial {}: closing: {}", t.info.trial_uid, ex.what());
  }
  t.info.status = status;
  t.info.note = note;
  closed.push_back(t.info);
  closed_uids.insert(t.info.trial_uid);
  ++st.closed_trials;
  if (opt.on_trial_closed) opt.on_trial_closed(t.info);
}

void DdsRecorder::Impl::check_timers(SteadyTime now) {
  const bool writers_gone = writers_seen && telemetry.matched_writers() == 0 && events.matched_writers() == 0;
  for (auto it = open.begin(); it != open.end();) {
    TrialTrack& t = *it->second;
    const double quiet_s = std::chrono::duration<double>(now - t.last_heard).count();
    bool done = true;
    if (t.close_at && now >= *t.close_at) {
      close(t, t.close_status, t.close_note);
    } else if (!t.close_at && quiet_s > t.silence_s) {
      close(t, db::TrialStatus::interrupted,
            fmt::format("interrupted: the agent sent no telemetry, event or status for {:.1f} s", quiet_s));
    } else if (!t.close_at && writers_gone) {
      close(t, db::TrialStatus::interrupted, "interrupted: the agent's telemetry and event writers are gone");
    } else {
      done = false;
    }
    it = done ? open.erase(it) : std::next(it);
  }
}

void DdsRecorder::Impl::step(SteadyTime now) {
  std::vector<EventMsg> batch;
  std::int64_t taken = 0, non_finite = 0, invalid = 0;
  events.take(
      [&](const s2d_msg_TrialEvent& m, const dds_sample_info_t&) {
        ++taken;
        if (!std::isfinite(m.t_s) || m.stamp_ns <= 0) {
          ++non_finite;
          return;
        }
        try {
          auto w = msg::from_msg(m);
          batch.push_back(EventMsg{w.trial_uid, w.stamp_ns, w.event.t_s, std::move(w.event.kind),
                                   std::move(w.event.detail), std::move(w.json)});
        } catch (const msg::WireError&) {
          ++invalid;
        }
      },
      4096);
  std::set<std::uint64_t> ended;
  for (const auto& e : batch)
    if (is_end(e.kind)) ended.insert(e.trial_uid);
  std::lock_guard lock(m);
  st.taken.events += taken;
  st.hostile.non_finite_time += non_finite;
  st.hostile.invalid_field += invalid;
  for (const auto& e : batch) handle_event(e, ended, now);
  // Status before the streams: a deferred trial it names opens before its telemetry is judged.
  status.take(
      [&](const s2d_msg_AgentStatus& s, const dds_sample_info_t&) {
        try {
          handle_status(s, now);
        } catch (const msg::WireError&) {
          ++st.hostile.invalid_field;
        }
      },
      64);
  telemetry.take(
      [&](const s2d_msg_Telemetry& s, const dds_sample_info_t&) {
        ++st.taken.telemetry;
        handle_telemetry(s, now);
      },
      4096);
  roi.take(
      [&](const s2d_msg_RoiImage& s, const dds_sample_info_t&) {
        ++st.taken.frames;
        handle_frame(s, now);
      },
      256);
  truth.take(
      [&](const s2d_msg_SimTruth& s, const dds_sample_info_t&) {
        ++st.taken.truth;
        handle_truth(s);
      },
      1024);
  st.telemetry_writers = telemetry.matched_writers();
  st.event_writers = events.matched_writers();
  st.roi_writers = roi.matched_writers();
  st.truth_writers = truth.matched_writers();
  if (st.telemetry_writers > 0 || st.event_writers > 0) writers_seen = true;
  check_timers(now);
  st.open_trials = static_cast<int>(open.size());
}

void DdsRecorder::Impl::run() {
  while (!stopping.load()) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(50));
    step(std::chrono::steady_clock::now());
  }
  std::lock_guard lock(m);
  for (auto& [uid, t] : open)
    close(*t, db::TrialStatus::interrupted, "interrupted: recording stopped before the trial ended");
  open.clear();
  st.open_trials = 0;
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
  impl_ = std::make_unique<Impl>(pp, std::move(options));
  impl_->thread = std::thread([this] { impl_->run(); });
}

DdsRecorder::~DdsRecorder() {
  stop();
}

void DdsRecorder::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->stopping.store(true);
  dds_set_guardcondition(impl_->wake.get(), true);
  impl_->thread.join();
}

DdsRecorderStats DdsRecorder::stats() const {
  std::lock_guard lock(impl_->m);
  DdsRecorderStats s = impl_->st;
  s.telemetry_latency = impl_->lat_telemetry.summary();
  s.roi_latency = impl_->lat_roi.summary();
  s.event_latency = impl_->lat_event.summary();
  s.truth_latency = impl_->lat_truth.summary();
  return s;
}

std::vector<TrialRecording> DdsRecorder::trials() const {
  std::lock_guard lock(impl_->m);
  std::vector<TrialRecording> out;
  for (std::uint64_t uid : impl_->order) {
    if (auto it = impl_->open.find(uid); it != impl_->open.end()) {
      out.push_back(impl_->live_info(*it->second));
    } else {
      for (const auto& c : impl_->closed)
        if (c.trial_uid == uid) out.push_back(c);
    }
  }
  return out;
}

}  // namespace s2d::console
