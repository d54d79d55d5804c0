#include "agent/agent_app/dds_sink.hpp"

#include "shared/dds/topics.hpp"

namespace s2d::agent {

namespace t = dds::topics;

AgentWriters::AgentWriters(const dds::Participant& pp)
    : telemetry(pp, s2d_msg_Telemetry_desc, t::kTelemetry, t::telemetry_qos()),
      roi(pp, s2d_msg_RoiImage_desc, t::kRoi, t::roi_qos()),
      event(pp, s2d_msg_TrialEvent_desc, t::kTrialEvent, t::trial_event_qos()),
      status(pp, s2d_msg_AgentStatus_desc, t::kAgentStatus, t::agent_status_qos()),
      truth(pp, s2d_msg_SimTruth_desc, t::kSimTruth, t::sim_truth_qos()) {}

void DdsSink::telemetry(const msg::TelemetryWire& tw) {
  msg::TelemetryWire w = tw;
  w.stamp_ns = dds::wall_clock_ns();
  const auto m = msg::to_msg(w);
  if (w_.telemetry.write(m)) ++telemetry_published_;
}

void DdsSink::roi(const msg::RoiImageWire& r) {
  auto m = msg::to_msg(r);
  m.stamp_ns = dds::wall_clock_ns();
  w_.roi.write(m);
}

void DdsSink::event(const TrialEvent& e) {
  std::lock_guard lk(m_);
  events_.push_back(e);
}

void DdsSink::truth(const msg::TruthWire& tw) {
  // A new trial restarts trial time at 0.
  if (tw.sample.t_s >= last_truth_t_s_ && tw.sample.t_s - last_truth_t_s_ < 0.02) return;
  last_truth_t_s_ = tw.sample.t_s;
  msg::TruthWire w = tw;
  w.stamp_ns = dds::wall_clock_ns();
  w_.truth.write(msg::to_msg(w));
}

std::deque<TrialEvent> DdsSink::take_events() {
  std::lock_guard lk(m_);
  return std::exchange(events_, {});
}

}  // namespace s2d::agent
