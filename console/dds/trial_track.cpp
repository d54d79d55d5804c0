#include "console/dds/trial_track.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "shared/dds/dds.hpp"

namespace s2d::console {

void count_refusal(HostileCounts& c, Refusal r) {
  switch (r) {
    case Refusal::none:
      break;
    case Refusal::non_finite_time:
      ++c.non_finite_time;
      break;
    case Refusal::out_of_order:
      ++c.out_of_order;
      break;
    case Refusal::oversized_image:
      ++c.oversized_image;
      break;
    case Refusal::malformed_image:
      ++c.malformed_image;
      break;
  }
}

namespace {

// The store's rule (db check): the bytes begin with their encoding's signature.
bool starts_like_encoding(const s2d_msg_RoiImage& m) {
  static constexpr std::uint8_t kJpeg[] = {0xFF, 0xD8, 0xFF};
  static constexpr std::uint8_t kPng[] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A};
  auto starts = [&](const std::uint8_t* sig, std::uint32_t n) {
    return m.data._length >= n && std::memcmp(m.data._buffer, sig, n) == 0;
  };
  if (std::strcmp(m.encoding, "jpeg") == 0) return starts(kJpeg, sizeof kJpeg);
  if (std::strcmp(m.encoding, "png") == 0) return starts(kPng, sizeof kPng);
  return false;
}

}  // namespace

bool finite_time(double t_s, std::int64_t stamp_ns) {
  return std::isfinite(t_s) && t_s >= 0.0 && stamp_ns > 0;
}

SeqVerdict classify(const SeqCursor& c, std::int64_t seq, double t_s) {
  if (seq > c.last_seq) return t_s > c.last_t_s ? SeqVerdict::next : SeqVerdict::repeat;
  if (c.last_seq - seq >= SeqCursor::kWindow || c.seen[static_cast<std::size_t>(seq % SeqCursor::kWindow)])
    return SeqVerdict::repeat;
  return t_s < c.last_t_s ? SeqVerdict::late : SeqVerdict::repeat;
}

void accept(SeqCursor& c, SeqVerdict v, std::int64_t seq, double t_s) {
  const auto slot = [](std::int64_t s) { return static_cast<std::size_t>(s % SeqCursor::kWindow); };
  if (v == SeqVerdict::late) {
    c.seen[slot(seq)] = true;
    --c.missing;
    ++c.late;
    return;
  }
  if (seq - c.last_seq > SeqCursor::kWindow) {
    std::fill(c.seen.begin(), c.seen.end(), false);
  } else {
    for (std::int64_t s = c.last_seq + 1; s < seq; ++s) c.seen[slot(s)] = false;
  }
  c.missing += seq - c.last_seq - 1;
  c.seen[slot(seq)] = true;
  c.last_seq = seq;
  c.last_t_s = t_s;
}

bool is_end(const std::string& event_kind) {
  return event_kind == "finished" || event_kind == "aborted";
}

std::optional<EventMsg> copy_event(const s2d_msg_TrialEvent& m, HostileCounts& refused) {
  if (!std::isfinite(m.t_s) || m.stamp_ns <= 0) {
    ++refused.non_finite_time;
    return std::nullopt;
  }
  try {
    auto w = msg::from_msg(m);
    return EventMsg{
        w.trial_uid,      w.stamp_ns, w.event.t_s, to_string(w.event.kind), std::move(w.event.detail),
        std::move(w.json)};
  } catch (const msg::WireError&) {
    ++refused.invalid_field;
    return std::nullopt;
  }
}

std::optional<StatusMsg> copy_status(const s2d_msg_AgentStatus& m, HostileCounts& refused) {
  try {
    return StatusMsg{
        m.trial_uid, msg::bounded_string(m.version, sizeof m.version, "agent_status.version"),
        msg::bounded_string(m.robot_backend, sizeof m.robot_backend, "agent_status.robot_backend"),
        msg::bounded_string(m.trial_kind, sizeof m.trial_kind, "agent_status.trial_kind")};
  } catch (const msg::WireError&) {
    ++refused.invalid_field;
    return std::nullopt;
  }
}

std::optional<db::TrialSpec> trial_spec(const EventMsg& e, bool simulation, const std::string& agent_version,
                                        std::string& why) {
  const auto j = nlohmann::json::parse(e.json, nullptr, false);
  if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string()) {
    why = fmt::format("trial {}: `started` without a configuration object naming its kind", e.trial_uid);
    return std::nullopt;
  }
  db::TrialSpec spec;
  spec.kind = j["kind"].get<std::string>();
  spec.config_json = e.json;
  if (j.contains("seed") && j["seed"].is_number_integer()) spec.seed = j["seed"].get<std::int64_t>();
  // Ground truth exists only in simulation.
  const bool sim_backend = j.contains("backend") && j["backend"].is_string() && j["backend"] == "sim";
  spec.origin = (simulation || sim_backend) ? db::TrialOrigin::simulation : db::TrialOrigin::hardware;
  spec.software_version = !agent_version.empty() ? agent_version : "unknown";
  if (j.contains("course") && j["course"].is_string()) spec.course_name = j["course"].get<std::string>();
  return spec;
}

EventMsg joined_mid_trial(std::uint64_t uid, const std::string& kind, double t_s) {
  const nlohmann::json cfg{{"kind", kind}, {"trial_uid", uid}, {"joined_mid_trial", true}};
  return EventMsg{uid,
                  dds::wall_clock_ns(),
                  t_s,
                  "info",
                  "recording joined mid-trial: the trial's configuration was not received",
                  cfg.dump()};
}

void record_event(TrialTrack& t, const EventMsg& e, SteadyTime now, double grace_s) {
  t.last_heard = now;
  std::string detail = e.detail;
  if (is_end(e.kind) && !e.json.empty()) {
    detail += detail.empty() ? e.json : " " + e.json;
    t.info.end_summary_json = e.json;
  }
  const TrialEvent ev = event_from_text(e.t_s, e.kind, detail);
  t.store->record(ev);
  if (t.tap) t.tap->event(t.info.trial_uid, ev);
  ++t.info.received.events;
  if (is_end(e.kind) && !t.close_at) {
    t.close_at =
        now + std::chrono::duration_cast<SteadyTime::duration>(std::chrono::duration<double>(grace_s));
    t.close_status = e.kind == "finished" ? db::TrialStatus::finished : db::TrialStatus::aborted;
    t.close_note = e.detail.empty() ? e.kind : e.detail;
  }
}

std::optional<CloseReason> close_reason(const TrialTrack& t, SteadyTime now, bool writers_gone) {
  if (t.close_at) {
    if (now >= *t.close_at) return CloseReason{t.close_status, t.close_note};
    return std::nullopt;
  }
  // The store stopped taking this trial's rows (e.g. the disk is full): close it now with what is in
  // the file, rather than go on handing it rows that can only be dropped.
  if (t.store)
    if (const std::string failure = t.store->progress().failure; !failure.empty())
      return CloseReason{db::TrialStatus::interrupted, "interrupted: the store stopped taking rows: " + failure};
  const double quiet_s = std::chrono::duration<double>(now - t.last_heard).count();
  if (quiet_s > t.silence_s)
    return CloseReason{
        db::TrialStatus::interrupted,
        fmt::format("interrupted: the agent sent no telemetry, event or status for {:.1f} s", quiet_s)};
  if (writers_gone)
    return CloseReason{db::TrialStatus::interrupted,
                       "interrupted: the agent's telemetry and event writers are gone"};
  return std::nullopt;
}

Refusal check_telemetry(const s2d_msg_Telemetry& m) {
  return finite_time(m.t_s, m.stamp_ns) ? Refusal::none : Refusal::non_finite_time;
}

Refusal check_frame(const s2d_msg_RoiImage& m, const DdsRecorderOptions& o) {
  if (!finite_time(m.t_s, m.stamp_ns)) return Refusal::non_finite_time;
  if (m.data._length > o.max_roi_bytes || m.width_px > o.max_roi_side_px || m.height_px > o.max_roi_side_px)
    return Refusal::oversized_image;
  if (m.data._buffer == nullptr || m.width_px == 0 || m.height_px == 0 || !starts_like_encoding(m))
    return Refusal::malformed_image;
  return Refusal::none;
}

void record_telemetry(TrialTrack& t, const msg::TelemetryWire& w, DdsRecorderStats& st) {
  const double t_s = w.sample.t_s;
  const SeqVerdict order = classify(t.telemetry_order, w.seq, t_s);
  if (order == SeqVerdict::repeat) {
    ++st.hostile.out_of_order;
    return;
  }
  accept(t.telemetry_order, order, w.seq, t_s);
  t.info.telemetry_seq_gaps = t.telemetry_order.missing;
  t.info.telemetry_late = t.telemetry_order.late;
  if (order == SeqVerdict::next) t.clock.add_telemetry(t_s, w.stamp_ns);
  t.store->record(w.sample);
  if (t.tap) t.tap->telemetry(t.info.trial_uid, w.sample, w.stamp_ns);
  ++t.info.received.telemetry;
  if (!t.pending_truth.empty()) {
    auto held = std::move(t.pending_truth);
    t.pending_truth.clear();
    for (auto& p : held) record_truth(t, std::move(p), st);
  }
}

void record_frame(TrialTrack& t, msg::RoiImageWire w, DdsRecorderStats& st) {
  const SeqVerdict order = classify(t.frame_order, w.seq, w.t_s);
  if (order == SeqVerdict::repeat) {
    ++st.hostile.out_of_order;
    return;
  }
  accept(t.frame_order, order, w.seq, w.t_s);
  t.info.frame_seq_gaps = t.frame_order.missing;
  t.info.frame_late = t.frame_order.late;
  db::RoiFrame f{w.t_s, w.width_px, w.height_px, std::move(w.encoding), std::move(w.data)};
  if (t.tap) t.tap->frame(t.info.trial_uid, f);
  t.store->record(std::move(f));
  ++t.info.received.frames;
}

void record_truth(TrialTrack& t, PendingTruth p, DdsRecorderStats& st) {
  constexpr std::size_t kMaxPendingTruth = 512;  // ~10 s of 50 Hz truth waiting for the first telemetry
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
  if (t.tap) t.tap->truth(t.info.trial_uid, p.sample);
  ++t.info.received.truth;
}

double trial_silence_s(const std::string& config_json, double option_s) {
  const auto j = nlohmann::json::parse(config_json, nullptr, false);
  if (j.is_object() && j.contains("rate_hz") && j["rate_hz"].is_number()) {
    const double rate_hz = j["rate_hz"].get<double>();
    if (std::isfinite(rate_hz) && rate_hz > 0.0) return std::max(option_s, 3.0 / rate_hz);
  }
  return option_s;
}

SampleHold::SampleHold(double hold_s, std::size_t max_per_trial, std::size_t max_bytes)
    : hold_(std::chrono::duration_cast<SteadyTime::duration>(std::chrono::duration<double>(hold_s))),
      max_per_trial_(max_per_trial),
      max_bytes_(max_bytes) {}

bool SampleHold::hold(std::uint64_t uid, StreamSample s, SteadyTime now) {
  const auto* frame = std::get_if<msg::RoiImageWire>(&s);
  const std::size_t bytes = frame ? frame->data.size() : 0;
  auto it = by_uid_.find(uid);
  if (it == by_uid_.end()) {
    if (by_uid_.size() >= kMaxHeldTrials) return false;
  } else if (it->second.size() >= max_per_trial_) {
    return false;
  }
  if (bytes_ + bytes > max_bytes_) return false;
  if (it == by_uid_.end()) it = by_uid_.emplace(uid, std::deque<Held>{}).first;
  it->second.push_back(Held{now, bytes, std::move(s)});
  bytes_ += bytes;
  return true;
}

std::vector<StreamSample> SampleHold::release(std::uint64_t uid, SteadyTime now, std::int64_t& expired) {
  std::vector<StreamSample> out;
  auto it = by_uid_.find(uid);
  if (it == by_uid_.end()) return out;
  out.reserve(it->second.size());
  for (auto& h : it->second) {
    bytes_ -= h.bytes;
    if (now - h.taken > hold_)
      ++expired;
    else
      out.push_back(std::move(h.sample));
  }
  by_uid_.erase(it);
  return out;
}

bool SampleHold::hold_truth(PendingTruth p, SteadyTime now) {
  const bool room = truth_.size() < kMaxHeldTruth;
  if (!room) truth_.pop_front();
  truth_.emplace_back(now, std::move(p));
  return room;
}

std::vector<PendingTruth> SampleHold::release_truth(SteadyTime now, std::int64_t& expired) {
  std::vector<PendingTruth> out;
  for (auto& [taken, p] : truth_) {
    if (now - taken > hold_)
      ++expired;
    else
      out.push_back(std::move(p));
  }
  truth_.clear();
  return out;
}

SampleHold::Dropped SampleHold::expire(SteadyTime now) {
  Dropped d;
  for (auto it = by_uid_.begin(); it != by_uid_.end();) {
    auto& q = it->second;
    while (!q.empty() && now - q.front().taken > hold_) {  // in arrival order: the oldest first
      bytes_ -= q.front().bytes;
      q.pop_front();
      ++d.streams;
    }
    it = q.empty() ? by_uid_.erase(it) : std::next(it);
  }
  while (!truth_.empty() && now - truth_.front().first > hold_) {
    truth_.pop_front();
    ++d.truth;
  }
  return d;
}

SampleHold::Dropped SampleHold::clear() {
  Dropped d;
  for (const auto& [uid, q] : by_uid_) d.streams += static_cast<std::int64_t>(q.size());
  d.truth = static_cast<std::int64_t>(truth_.size());
  by_uid_.clear();
  truth_.clear();
  bytes_ = 0;
  return d;
}

std::vector<std::uint64_t> SampleHold::uids() const {
  std::vector<std::uint64_t> out;
  for (const auto& [uid, q] : by_uid_) out.push_back(uid);
  return out;
}

double SampleHold::first_t_s(std::uint64_t uid) const {
  auto it = by_uid_.find(uid);
  if (it == by_uid_.end() || it->second.empty()) return 0.0;
  return std::visit(
      [](const auto& w) {
        if constexpr (std::is_same_v<std::decay_t<decltype(w)>, msg::TelemetryWire>)
          return w.sample.t_s;
        else
          return w.t_s;
      },
      it->second.front().sample);
}

}  // namespace s2d::console
