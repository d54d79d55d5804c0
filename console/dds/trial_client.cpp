#include "console/dds/trial_client.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include "shared/core/error.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::console {
namespace {

namespace topics = dds::topics;
constexpr auto kHeartbeatPeriod = std::chrono::milliseconds(100);

AgentEvent event_from_wire(const s2d_msg_TrialEvent& m) {  // throws msg::WireError
  auto w = msg::from_msg(m);
  return AgentEvent{w.trial_uid,
                    std::move(w.console_id),
                    w.command_seq,
                    w.stamp_ns,
                    w.event.t_s,
                    to_string(w.event.kind),
                    std::move(w.event.detail),
                    std::move(w.json)};
}

}  // namespace

struct TrialClient::Impl {
  Impl(const dds::Participant& pp, std::string id)
      : console_id(std::move(id)),
        commands(pp, s2d_msg_TrialCommand_desc, topics::kTrialCommand, topics::trial_command_qos()),
        heartbeat(pp, s2d_msg_Heartbeat_desc, topics::kHeartbeat, topics::heartbeat_qos()),
        events(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos()),
        status(pp, s2d_msg_AgentStatus_desc, topics::kAgentStatus, topics::agent_status_qos()) {
    waitset = dds::Entity(dds::check(dds_create_waitset(pp.get()), "dds_create_waitset"));
    wake = dds::Entity(dds::check(dds_create_guardcondition(pp.get()), "dds_create_guardcondition"));
    dds::check(dds_waitset_attach(waitset.get(), wake.get(), 0), "dds_waitset_attach");
    for (dds_entity_t r : {events.get(), status.get()}) {
      conditions.emplace_back(
          dds::check(dds_create_readcondition(r, DDS_ANY_STATE), "dds_create_readcondition"));
      dds::check(dds_waitset_attach(waitset.get(), conditions.back().get(), 0), "dds_waitset_attach");
    }
  }

  std::string console_id;
  dds::Writer<s2d_msg_TrialCommand> commands;
  dds::Writer<s2d_msg_Heartbeat> heartbeat;
  dds::Reader<s2d_msg_TrialEvent> events;
  dds::Reader<s2d_msg_AgentStatus> status;
  dds::Entity waitset;
  dds::Entity wake;
  std::vector<dds::Entity> conditions;

  mutable std::mutex m;
  std::condition_variable changed;
  std::vector<AgentEvent> received;
  std::optional<AgentStatusInfo> last_status;
  std::map<std::string, std::pair<AgentStatusInfo, std::chrono::steady_clock::time_point>> by_agent;
  std::optional<std::chrono::steady_clock::time_point> last_heard;
  std::uint64_t next_seq = 1;
  std::uint64_t heartbeats = 0;
  std::mutex write_m;  // commands and heartbeats come from two threads

  std::atomic<bool> stopping{false};
  std::thread thread;

  void send_heartbeat() {
    s2d_msg_Heartbeat hb{};
    dds::copy_bounded(hb.console_id, console_id);
    std::lock_guard w(write_m);
    hb.seq = heartbeats + 1;
    hb.stamp_ns = dds::wall_clock_ns();
    if (heartbeat.write(hb)) {
      std::lock_guard lock(m);
      ++heartbeats;
    }
  }

  void run() {
    auto next_beat = std::chrono::steady_clock::now();
    while (!stopping.load()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_beat) {
        send_heartbeat();
        next_beat = now + kHeartbeatPeriod;
      }
      const auto wait_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(next_beat - now).count();
      dds_waitset_wait(waitset.get(), nullptr, 0, std::max<std::int64_t>(wait_ns, 0));
      std::vector<AgentEvent> got;
      // A sample the conversion refuses (non-finite time, a string without its NUL) is skipped.
      events.take(
          [&](const s2d_msg_TrialEvent& e, const dds_sample_info_t&) {
            try {
              got.push_back(event_from_wire(e));
            } catch (const msg::WireError&) {
            }
          },
          1024);
      std::optional<AgentStatusInfo> st;
      std::vector<AgentStatusInfo> all;
      status.take(
          [&](const s2d_msg_AgentStatus& s, const dds_sample_info_t&) {
            try {
              st = status_from_wire(s);
              all.push_back(*st);
            } catch (const msg::WireError&) {
            }
          },
          64);
      if (!got.empty() || st) {
        std::lock_guard lock(m);
        received.insert(received.end(), got.begin(), got.end());
        const auto now = std::chrono::steady_clock::now();
        for (auto& a : all) by_agent[a.agent_id] = {std::move(a), now};
        if (st) last_status = st;
        last_heard = std::chrono::steady_clock::now();
        changed.notify_all();
      }
    }
  }

  template <class Pred>
  std::optional<AgentEvent> wait_event(Pred pred, std::chrono::milliseconds timeout) {
    std::unique_lock lock(m);
    std::size_t scanned = 0;
    std::optional<AgentEvent> found;
    changed.wait_for(lock, timeout, [&] {
      for (; scanned < received.size(); ++scanned) {
        if (pred(received[scanned])) {
          found = received[scanned];
          return true;
        }
      }
      return false;
    });
    return found;
  }
};

TrialClient::TrialClient(const dds::Participant& pp, std::string console_id) {
  if (console_id.empty() || console_id.size() > 63)
    throw ConfigError(fmt::format("console id '{}' must have 1..63 characters", console_id));
  impl_ = std::make_unique<Impl>(pp, std::move(console_id));
  impl_->thread = std::thread([this] { impl_->run(); });
}

TrialClient::~TrialClient() {
  impl_->stopping.store(true);
  dds_set_guardcondition(impl_->wake.get(), true);
  impl_->thread.join();
}

const std::string& TrialClient::console_id() const {
  return impl_->console_id;
}

std::uint64_t TrialClient::send(const std::string& kind, const std::string& config_json) {
  if (kind != "start" && kind != "stop" && kind != "estop" && kind != "clear")
    throw ConfigError(fmt::format("trial command '{}' is not one of: start, stop, estop, clear", kind));
  s2d_msg_TrialCommand c{};
  dds::copy_bounded(c.console_id, impl_->console_id);
  dds::copy_bounded(c.kind, kind);
  std::string json = config_json;
  c.config_json = json.data();
  std::lock_guard w(impl_->write_m);
  {
    std::lock_guard lock(impl_->m);
    c.command_seq = impl_->next_seq++;
  }
  c.stamp_ns = dds::wall_clock_ns();
  if (!impl_->commands.write(c))
    throw dds::DdsError(fmt::format("trial command '{}' (seq {}) could not be written", kind, c.command_seq));
  return c.command_seq;
}

bool TrialClient::wait_for_agent(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (impl_->commands.matched_readers() == 0) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::optional<AgentEvent> TrialClient::wait_answer(std::uint64_t seq, const std::vector<std::string>& kinds,
                                                   std::chrono::milliseconds timeout) {
  const std::string& me = impl_->console_id;
  return impl_->wait_event(
      [&](const AgentEvent& e) {
        return e.console_id == me && e.command_seq == seq &&
               (kinds.empty() || std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end());
      },
      timeout);
}

std::optional<AgentEvent> TrialClient::wait_trial_end(std::uint64_t trial_uid,
                                                      std::chrono::milliseconds timeout) {
  return impl_->wait_event(
      [&](const AgentEvent& e) {
        return e.trial_uid == trial_uid && (e.kind == "finished" || e.kind == "aborted");
      },
      timeout);
}

std::optional<AgentStatusInfo> TrialClient::wait_status(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->m);
  impl_->changed.wait_for(lock, timeout, [&] { return impl_->last_status.has_value(); });
  return impl_->last_status;
}

std::optional<AgentStatusInfo> TrialClient::latest_status() const {
  std::lock_guard lock(impl_->m);
  return impl_->last_status;
}

double TrialClient::seconds_since_agent_heard() const {
  std::lock_guard lock(impl_->m);
  if (!impl_->last_heard) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - *impl_->last_heard).count();
}

std::vector<AgentEvent> TrialClient::events() const {
  std::lock_guard lock(impl_->m);
  return impl_->received;
}

std::vector<AgentEvent> TrialClient::events_from(std::size_t first) const {
  std::lock_guard lock(impl_->m);
  if (first >= impl_->received.size()) return {};
  return {impl_->received.begin() + static_cast<std::ptrdiff_t>(first), impl_->received.end()};
}

std::vector<AgentSeen> TrialClient::agents() const {
  std::lock_guard lock(impl_->m);
  std::vector<AgentSeen> out;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [id, p] : impl_->by_agent)
    out.push_back({p.first, std::chrono::duration<double>(now - p.second).count()});
  return out;
}

std::uint64_t TrialClient::heartbeats_sent() const {
  std::lock_guard lock(impl_->m);
  return impl_->heartbeats;
}

}  // namespace s2d::console
