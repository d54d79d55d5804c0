// Two-process test helpers: a child process (s2d-agent, s2d-sim) killed at scope exit, and a test
// console on DDS that sends trial commands, heartbeats at 10 Hz and collects the agent's events.
#pragma once
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "s2d.h"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::test {

inline std::string bin(const std::string& name) {
  return std::string(S2D_BINARY_DIR) + "/bin/" + name;
}

// A child process started with argv; SIGTERM then SIGKILL at destruction.
class Child {
 public:
  // `stderr_file`: where the child's stderr goes ("" = inherited).
  explicit Child(std::vector<std::string> argv, const std::string& stderr_file = "") {
    pid_ = fork();
    if (pid_ == 0) {
      if (!stderr_file.empty()) {
        const int fd = open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) dup2(fd, 2);
      }
      std::vector<char*> a;
      for (auto& s : argv) a.push_back(s.data());
      a.push_back(nullptr);
      execv(a[0], a.data());
      _exit(127);
    }
  }
  ~Child() { stop(); }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 300; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  bool running() { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
};

class TestConsole {
 public:
  TestConsole(int domain, std::string id)
      : id_(std::move(id)),
        pp_(domain),
        cmd_(pp_, s2d_msg_TrialCommand_desc, dds::topics::kTrialCommand, dds::topics::trial_command_qos()),
        hb_(pp_, s2d_msg_Heartbeat_desc, dds::topics::kHeartbeat, dds::topics::heartbeat_qos()),
        ev_(pp_, s2d_msg_TrialEvent_desc, dds::topics::kTrialEvent, dds::topics::trial_event_qos()),
        tel_(pp_, s2d_msg_Telemetry_desc, dds::topics::kTelemetry, dds::topics::telemetry_qos()),
        status_(pp_, s2d_msg_AgentStatus_desc, dds::topics::kAgentStatus, dds::topics::agent_status_qos()) {
    hb_thread_ = std::thread([this] {
      std::uint64_t seq = 0;
      while (running_) {
        if (heartbeat_) {
          s2d_msg_Heartbeat h{};
          dds::copy_bounded(h.console_id, id_);
          h.seq = ++seq;
          h.stamp_ns = dds::wall_clock_ns();
          hb_.write(h);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  ~TestConsole() {
    running_ = false;
    hb_thread_.join();
  }
  const std::string& id() const { return id_; }
  void set_heartbeat(bool on) { heartbeat_ = on; }

  std::uint64_t send(const std::string& kind, const std::string& config_json = "") {
    msg::TrialCommandWire w;
    w.console_id = id_;
    w.command_seq = ++seq_;
    w.stamp_ns = dds::wall_clock_ns();
    w.kind = kind;
    w.config_json = config_json;
    cmd_.write(msg::to_msg(w));
    return w.command_seq;
  }

  // Waits until the agent's status is seen (the agent is up and matched).
  bool wait_agent(double timeout_s) {
    return poll_until(timeout_s, [&] {
      bool seen = false;
      status_.take([&](const s2d_msg_AgentStatus& s, const dds_sample_info_t&) {
        seen = true;
        last_status_ = s;
      });
      return seen;
    });
  }
  // Waits for a robot stream to be fresh in the agent's status (the backend is delivering).
  bool wait_robot_ready(double timeout_s) {
    return poll_until(timeout_s, [&] {
      bool ready = false;
      status_.take([&](const s2d_msg_AgentStatus& s, const dds_sample_info_t&) {
        last_status_ = s;
        ready = s.lowstate_age_s >= 0 && s.lowstate_age_s < 0.05;
      });
      return ready;
    });
  }

  // Collects events until one satisfies `pred` (answering any console); returns it or fails.
  std::optional<msg::TrialEventWire> wait_event(const std::function<bool(const msg::TrialEventWire&)>& pred,
                                                double timeout_s) {
    std::optional<msg::TrialEventWire> hit;
    poll_until(timeout_s, [&] {
      drain();
      for (std::size_t i = scanned_; i < events_.size(); ++i)
        if (pred(events_[i])) {
          hit = events_[i];
          scanned_ = i + 1;
          return true;
        }
      scanned_ = events_.size();
      return false;
    });
    return hit;
  }
  std::optional<msg::TrialEventWire> wait_kind(const std::string& kind, double timeout_s) {
    return wait_event([&](const msg::TrialEventWire& e) { return to_string(e.event.kind) == kind; }, timeout_s);
  }
  // The first terminal event (finished | aborted) of trial `uid`.
  std::optional<msg::TrialEventWire> wait_end(std::uint64_t uid, double timeout_s) {
    return wait_event(
        [&](const msg::TrialEventWire& e) {
          return e.trial_uid == uid && (e.event.kind == EventKind::finished || e.event.kind == EventKind::aborted);
        },
        timeout_s);
  }
  const std::vector<msg::TrialEventWire>& events() {
    drain();
    return events_;
  }
  std::size_t telemetry_for(std::uint64_t uid) {
    tel_.take(
        [&](const s2d_msg_Telemetry& t, const dds_sample_info_t&) {
          if (t.trial_uid == uid) ++telemetry_;
        },
        100000);
    return telemetry_;
  }
  const s2d_msg_AgentStatus& last_status() const { return last_status_; }

 private:
  void drain() {
    ev_.take(
        [&](const s2d_msg_TrialEvent& e, const dds_sample_info_t&) { events_.push_back(msg::from_msg(e)); });
  }
  bool poll_until(double timeout_s, const std::function<bool()>& f) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (f()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return f();
  }

  std::string id_;
  dds::Participant pp_;
  dds::Writer<s2d_msg_TrialCommand> cmd_;
  dds::Writer<s2d_msg_Heartbeat> hb_;
  dds::Reader<s2d_msg_TrialEvent> ev_;
  dds::Reader<s2d_msg_Telemetry> tel_;
  dds::Reader<s2d_msg_AgentStatus> status_;
  std::atomic<bool> running_{true}, heartbeat_{true};
  std::thread hb_thread_;
  std::uint64_t seq_ = 0;
  std::vector<msg::TrialEventWire> events_;
  std::size_t scanned_ = 0;
  std::size_t telemetry_ = 0;
  s2d_msg_AgentStatus last_status_{};
};

}  // namespace s2d::test
