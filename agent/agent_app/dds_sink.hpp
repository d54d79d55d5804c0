// The real-time trial's outputs onto DDS: telemetry, ROI and truth are written directly from the
// loop / camera threads (best-effort writes never wait for readers); events are queued and written by
// the command thread, so a reliable writer can never hold the loop back.
#pragma once
#include <atomic>
#include <deque>
#include <mutex>

#include "agent/runtime/runtime_sink.hpp"
#include "s2d.h"
#include "shared/dds/dds.hpp"

namespace s2d::agent {

struct AgentWriters {
  explicit AgentWriters(const dds::Participant& pp);
  dds::Writer<s2d_msg_Telemetry> telemetry;
  dds::Writer<s2d_msg_RoiImage> roi;
  dds::Writer<s2d_msg_TrialEvent> event;
  dds::Writer<s2d_msg_AgentStatus> status;
  dds::Writer<s2d_msg_SimTruth> truth;
};

class DdsSink final : public runtime::RuntimeSink {
 public:
  explicit DdsSink(AgentWriters& w) : w_(w) {}
  void telemetry(const msg::TelemetryWire& t) override;
  void roi(const msg::RoiImageWire& r) override;
  void event(const TrialEvent& e) override;
  void truth(const msg::TruthWire& t) override;
  std::deque<TrialEvent> take_events();
  std::uint64_t telemetry_published() const { return telemetry_published_; }

 private:
  AgentWriters& w_;
  std::mutex m_;
  std::deque<TrialEvent> events_;
  std::atomic<std::uint64_t> telemetry_published_{0};
  double last_truth_t_s_ = -1e9;  // truth goes out at <= 50 Hz
};

}  // namespace s2d::agent
