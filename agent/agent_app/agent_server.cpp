#include "agent/agent_app/agent_server.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_summary.hpp"
#include "agent/robot/clock.hpp"
#include "shared/core/error.hpp"
#include "shared/dds/topics.hpp"

#ifndef S2D_VERSION
#define S2D_VERSION "0.0.0"
#endif

namespace s2d::agent {

namespace t = dds::topics;
using robot::steady_now_s;

AgentServer::AgentServer(AgentOptions o, robot::RobotBackend& backend)
    : o_(std::move(o)),
      backend_(backend),
      pp_(o_.domain),
      writers_(pp_),
      sink_(writers_),
      commands_(pp_, s2d_msg_TrialCommand_desc, t::kTrialCommand, t::trial_command_qos()),
      heartbeats_(pp_, s2d_msg_Heartbeat_desc, t::kHeartbeat, t::heartbeat_qos()) {
  publish_status();
}

AgentServer::~AgentServer() {
  if (trial_) {
    controls_.stop_by = "agent shutdown";
    controls_.stop = true;
    trial_->join();
    finish_trial();
  }
}

void AgentServer::publish(EventKind kind, const std::string& detail, std::uint64_t trial_uid,
                          const std::string& console_id, std::uint64_t command_seq, double t_s,
                          const std::string& json) {
  msg::TrialEventWire w;
  w.trial_uid = trial_uid;
  w.console_id = console_id;
  w.command_seq = command_seq;
  w.stamp_ns = dds::wall_clock_ns();
  w.event = TrialEvent{t_s, kind, detail};
  w.json = json;
  writers_.event.write(msg::to_msg(w));
}

void AgentServer::reject(const msg::TrialCommandWire& c, const std::string& why) {
  publish(EventKind::rejected, fmt::format("{}: {}", c.kind, why), c.kind == "start" ? 0 : trial_uid_, c.console_id,
          c.command_seq);
}

void AgentServer::poll(int wait_ms) {
  commands_.wait(std::chrono::milliseconds(wait_ms));
  const double now = steady_now_s();
  heartbeats_.take([&](const s2d_msg_Heartbeat& h, const dds_sample_info_t&) {
    if (!std::memchr(h.console_id, '\0', sizeof h.console_id)) return;
    safety::note_alive(lease_, h.console_id, now);
  });
  std::vector<msg::TrialCommandWire> cmds;
  commands_.take([&](const s2d_msg_TrialCommand& m, const dds_sample_info_t&) {
    try {
      cmds.push_back(msg::from_msg(m));
    } catch (const msg::WireError&) {
      ++commands_hostile_;
    }
  });
  for (const auto& c : cmds) on_command(c);
  controls_.heartbeat_rx_s = lease_.heartbeat_rx_s;

  for (const auto& e : sink_.take_events())
    publish(e.kind, e.detail, trial_uid_, lease_.holder, lease_.start_seq, e.t_s);
  if (trial_ && trial_->done()) {
    trial_->join();
    for (const auto& e : sink_.take_events())
      publish(e.kind, e.detail, trial_uid_, lease_.holder, lease_.start_seq, e.t_s);
    finish_trial();
  }
  if (steady_now_s() >= next_status_s_) publish_status();
}

void AgentServer::on_command(const msg::TrialCommandWire& c) {
  const double now = steady_now_s();
  auto& last = last_seq_[c.console_id];
  if (c.command_seq != 0 && c.command_seq <= last) return;  // a replay of a command already answered
  last = std::max(last, c.command_seq);
  const double age_s = (dds::wall_clock_ns() - c.stamp_ns) * 1e-9;
  if (age_s > o_.command_max_age_s) {
    reject(c,
           fmt::format("stale command: stamped {:.1f} s ago (limit {:.1f} s)", age_s, o_.command_max_age_s));
    return;
  }
  safety::note_alive(lease_, c.console_id, now);
  if (c.kind == "start") {
    start_trial(c);
  } else if (c.kind == "stop") {
    if (auto why = safety::admit_stop(lease_, c.console_id)) return reject(c, *why);
    controls_.stop_by = c.console_id;
    controls_.stop = true;
  } else if (c.kind == "estop") {
    const bool was = estop_.latched;
    safety::latch_estop(estop_, c.console_id, now);
    controls_.estop = true;
    backend_.send(SportCommand{});  // at once, whether or not a trial runs
    publish(EventKind::estop,
            was ? fmt::format("e-stop already latched by console {}", estop_.by)
                : fmt::format("e-stop latched by console {}: robot holding", c.console_id),
            trial_uid_, c.console_id, c.command_seq);
  } else if (c.kind == "clear") {
    if (!safety::clear_estop(estop_)) return reject(c, "no e-stop is latched");
    controls_.estop = false;
    publish(EventKind::cleared, fmt::format("e-stop cleared by console {}", c.console_id), 0, c.console_id,
            c.command_seq);
  } else {
    reject(c, fmt::format("unknown command kind '{}' (start | stop | estop | clear)", c.kind));
  }
}

void AgentServer::start_trial(const msg::TrialCommandWire& c) {
  const double now = steady_now_s();
  safety::StartContext ctx;
  ctx.console_id = c.console_id;
  ctx.trial_running = trial_ != nullptr;
  ctx.running_trial_uid = trial_uid_;
  ctx.now_s = now;
  ctx.lowstate_rx_s = backend_.snapshot().rx.lowstate_rx_s;
  if (auto why = safety::admit_start(o_.safety, lease_, estop_, ctx)) return reject(c, *why);
  runtime::TrialRequest req;
  try {
    req = runtime::parse_trial_request(c.config_json, o_.trial_defaults);
  } catch (const std::exception& e) {
    return reject(c, e.what());
  }
  const std::uint64_t uid = static_cast<std::uint64_t>(dds::wall_clock_ns() / 1000);
  safety::take_lease(lease_, c.console_id, c.command_seq, now);
  trial_uid_ = uid;
  trial_kind_ = to_string(req.options.kind);
  publish(EventKind::accepted, fmt::format("trial {} accepted", uid), uid, c.console_id, c.command_seq);

  robot::TrialSetup setup{req.options.kind, req.options.seed, req.params.line_pipeline};
  try {
    backend_.prepare_trial(setup);
  } catch (const std::exception& e) {
    publish(EventKind::aborted, fmt::format("robot backend could not prepare the trial: {}", e.what()), uid,
            c.console_id, c.command_seq);
    safety::release_lease(lease_);
    trial_uid_ = 0;
    return;
  }
  // The backend may have restarted its streams: wait (bounded) for a fresh lowstate.
  for (int i = 0; i < 100; ++i) {
    const double rx = backend_.snapshot().rx.lowstate_rx_s;
    if (rx >= 0 && steady_now_s() - rx < o_.safety.lowstate_stale_s / 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // Heartbeats that arrived while preparing.
  heartbeats_.take([&](const s2d_msg_Heartbeat& h, const dds_sample_info_t&) {
    if (std::memchr(h.console_id, '\0', sizeof h.console_id))
      safety::note_alive(lease_, h.console_id, steady_now_s());
  });
  controls_.stop = false;
  controls_.estop = estop_.latched;
  controls_.heartbeat_rx_s = lease_.heartbeat_rx_s;

  runtime::RealtimeTrialConfig cfg;
  cfg.trial_uid = uid;
  cfg.kind = req.options.kind;
  cfg.seed = req.options.seed;
  cfg.params = req.params;
  cfg.course = req.course;
  cfg.max_duration_s = req.max_duration_s;
  cfg.camera = trial::kind_uses_camera(req.options.kind);
  cfg.safety = o_.safety;
  trial_rate_hz_ = req.params.loop.rate_hz;
  publish(EventKind::started,
          fmt::format("trial {} started: {} seed {} at {} Hz", uid, to_string(cfg.kind), cfg.seed, trial_rate_hz_), uid,
          c.console_id, c.command_seq, 0.0, runtime::accepted_config_json(req, uid, backend_.name()));
  trial_ = std::make_unique<runtime::RealtimeTrial>(backend_, std::move(cfg), sink_, controls_);
  trial_->take_window();
  trial_->start();
}

void AgentServer::finish_trial() {
  const trial::TrialRecord& r = trial_->record();
  nlohmann::json j = trial::to_json(trial::summarize(r));
  j["trial_uid"] = trial_uid_;
  j["camera_frames"] = r.camera_frames;
  j["iterations"] = r.telemetry.size();
  const std::string& why = trial_->abort_reason();
  if (!why.empty()) j["abort_reason"] = why;
  const double t_end = r.telemetry.empty() ? 0.0 : r.telemetry.back().t_s;
  if (!why.empty())
    publish(EventKind::aborted, why, trial_uid_, lease_.holder, lease_.start_seq, t_end, j.dump());
  else
    publish(EventKind::finished,
            j["success"].get<bool>() ? "success"
                                     : fmt::format("failure: {}", j["failure_mode"].is_string()
                                                                      ? j["failure_mode"].get<std::string>()
                                                                      : "incomplete"),
            trial_uid_, lease_.holder, lease_.start_seq, t_end, j.dump());
  backend_.end_trial();
  trial_.reset();
  safety::release_lease(lease_);
  controls_.stop = false;
  trial_uid_ = 0;
  trial_kind_.clear();
}

void AgentServer::publish_status() {
  const double now = steady_now_s();
  next_status_s_ = now + o_.status_period_s;
  s2d_msg_AgentStatus s{};
  dds::copy_bounded(s.agent_id, o_.agent_id);
  dds::copy_bounded(s.version, S2D_VERSION);
  dds::copy_bounded(s.robot_backend, backend_.name());
  dds::copy_bounded(s.lease_holder, lease_.holder);
  s.stamp_ns = dds::wall_clock_ns();
  s.trial_uid = trial_uid_;
  dds::copy_bounded(s.trial_kind, trial_kind_);
  s.estop_latched = estop_.latched;
  s.loop_rate_target_hz = static_cast<float>(trial_ ? trial_rate_hz_ : o_.loop_rate_target_hz);
  if (trial_) {
    const runtime::LoopWindow w = trial_->take_window();
    last_rate_hz_ = w.seconds > 0 ? w.iterations / w.seconds : 0.0;
    last_max_period_s_ = w.max_period_s;
    s.upper_state = trial_->upper_state();
  } else {
    last_rate_hz_ = 0.0;
    last_max_period_s_ = 0.0;
  }
  s.loop_rate_measured_hz = static_cast<float>(last_rate_hz_);
  s.loop_period_max_s = static_cast<float>(last_max_period_s_);
  const robot::SensorSnapshot snap = backend_.snapshot();
  auto age = [&](double rx) { return static_cast<float>(rx < 0 ? -1.0 : now - rx); };
  s.lowstate_age_s = age(snap.rx.lowstate_rx_s);
  s.sportstate_age_s = age(snap.rx.sportstate_rx_s);
  s.range_age_s = age(snap.rx.range_rx_s);
  s.camera_age_s = age(snap.rx.camera_rx_s);
  s.hostile_samples = static_cast<std::uint32_t>(snap.hostile.total() + commands_hostile_);
  s.telemetry_published = static_cast<std::uint32_t>(sink_.telemetry_published());
  writers_.status.write(s);
}

}  // namespace s2d::agent
