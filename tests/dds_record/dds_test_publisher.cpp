// The tests' stand-in for an agent: a separate process that publishes one trial of trial_script.hpp
// over DDS (started, telemetry, truth, ROI, events, finished), or the same trial without an end until
// it is killed ("hang"), or the hostile mix ("hostile"), or the trial with its first --early
// iterations published before its `started` ("early": as when the reliable event reaches the
// recorder after the best-effort streams), optionally with a pause of --start-delay-ms before the
// `started` (the trial's clock resumes after it). It prints "ready" once its writers have matched the
// recorder's readers and waits for "go" on stdin, so no best-effort sample is sent before anyone
// listens.
//   dds_test_publisher --domain D --mode trial|hang|hostile|early [--uid U] [--iterations N]
//                      [--early K] [--start-delay-ms D] [--linger-s S] [--no-match] [--status]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <thread>

#include "s2d.h"
#include "shared/dds/topics.hpp"
#include "tests/dds_record/trial_script.hpp"

using namespace s2d;
namespace topics = s2d::dds::topics;

namespace {

s2d_msg_Telemetry to_wire(const TelemetrySample& s, std::uint64_t uid, std::uint32_t seq) {
  s2d_msg_Telemetry m{};
  m.trial_uid = uid;
  m.seq = seq;
  m.stamp_ns = dds::wall_clock_ns();
  m.t_s = s.t_s;
  m.upper_state = static_cast<std::uint8_t>(s.upper_state);
  m.sub_state = s.sub_state;
  m.imu_pitch_deg = s.imu_pitch_deg;
  m.imu_roll_deg = s.imu_roll_deg;
  m.imu_yaw_deg = s.imu_yaw_deg;
  m.gyro_rps[0] = s.gyro_x_rps;
  m.gyro_rps[1] = s.gyro_y_rps;
  m.gyro_rps[2] = s.gyro_z_rps;
  for (int f = 0; f < 4; ++f) m.foot_force[f] = s.foot_force[static_cast<std::size_t>(f)];
  m.range_front_m = s.range_front_m;
  m.range_left_m = s.range_left_m;
  m.range_right_m = s.range_right_m;
  m.odom_x_m = s.odom_x_m;
  m.odom_y_m = s.odom_y_m;
  m.cmd_vx_mps = s.cmd_vx_mps;
  m.cmd_vy_mps = s.cmd_vy_mps;
  m.cmd_vyaw_rps = s.cmd_vyaw_rps;
  m.loop_period_s = s.loop_period_s;
  m.line_offset_m = s.line_offset_m;
  m.line_slope = s.line_slope;
  m.line_valid = s.line_valid;
  m.stair_min_pitch_deg = s.stair_min_pitch_deg;
  m.stair_margin_deg = s.stair_margin_deg;
  m.stair_peak_events = s.stair_peak_events;
  return m;
}

s2d_msg_SimTruth truth_to_wire(const TruthSample& g, double sim_t_s) {
  s2d_msg_SimTruth m{};
  m.stamp_ns = dds::wall_clock_ns();
  m.sim_t_s = sim_t_s;
  m.x_m = g.x_m;
  m.y_m = g.y_m;
  m.z_m = g.z_m;
  m.yaw_deg = g.yaw_deg;
  m.pitch_deg = g.pitch_deg;
  m.roll_deg = g.roll_deg;
  m.vx_mps = g.vx_mps;
  for (int f = 0; f < 4; ++f) m.foot_level[f] = g.foot_level[static_cast<std::size_t>(f)];
  m.on_top = g.on_top;
  m.contact = g.contact;
  m.penetration_m = g.penetration_m;
  m.fall = g.fall;
  m.far_edge_m = g.far_edge_m;
  for (int f = 0; f < 4; ++f) {
    m.foot_x_m[f] = g.foot_x_m[static_cast<std::size_t>(f)];
    m.foot_y_m[f] = g.foot_y_m[static_cast<std::size_t>(f)];
    m.foot_z_m[f] = g.foot_z_m[static_cast<std::size_t>(f)];
  }
  return m;
}

struct Link {
  explicit Link(int domain)
      : pp(domain),
        telemetry(pp, s2d_msg_Telemetry_desc, topics::kTelemetry, topics::telemetry_qos()),
        roi(pp, s2d_msg_RoiImage_desc, topics::kRoi, topics::roi_qos()),
        events(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos()),
        truth(pp, s2d_msg_SimTruth_desc, topics::kSimTruth, topics::sim_truth_qos()),
        status(pp, s2d_msg_AgentStatus_desc, topics::kAgentStatus, topics::agent_status_qos()) {}
  dds::Participant pp;
  dds::Writer<s2d_msg_Telemetry> telemetry;
  dds::Writer<s2d_msg_RoiImage> roi;
  dds::Writer<s2d_msg_TrialEvent> events;
  dds::Writer<s2d_msg_SimTruth> truth;
  dds::Writer<s2d_msg_AgentStatus> status;
  bool with_status = false;  // publish the agent's status every 100 iterations

  void publish_status(std::uint64_t uid) {
    s2d_msg_AgentStatus st{};
    dds::copy_bounded(st.agent_id, "dds_test_publisher");
    dds::copy_bounded(st.version, "test");
    dds::copy_bounded(st.robot_backend, "sim");
    st.stamp_ns = dds::wall_clock_ns();
    st.trial_uid = uid;
    dds::copy_bounded(st.trial_kind, "stair");
    status.write(st);
  }

  void event(std::uint64_t uid, double t_s, const std::string& kind, const std::string& detail,
             const std::string& json = "") {
    s2d_msg_TrialEvent e{};
    e.trial_uid = uid;
    e.stamp_ns = dds::wall_clock_ns();
    e.t_s = t_s;
    dds::copy_bounded(e.kind, kind);
    std::string d = detail, j = json;
    e.detail = d.data();
    e.json = j.data();
    events.write(e);
  }
  void frame(std::uint64_t uid, std::uint32_t seq, const db::RoiFrame& f, const char* encoding = nullptr) {
    s2d_msg_RoiImage m{};
    m.trial_uid = uid;
    m.seq = seq;
    m.stamp_ns = dds::wall_clock_ns();
    m.t_s = f.t_s;
    m.width_px = static_cast<std::uint16_t>(f.width);
    m.height_px = static_cast<std::uint16_t>(f.height);
    dds::copy_bounded(m.encoding, encoding ? std::string(encoding) : f.encoding);
    m.data._buffer = const_cast<std::uint8_t*>(f.data.data());
    m.data._length = static_cast<std::uint32_t>(f.data.size());
    m.data._maximum = m.data._length;
    m.data._release = false;
    roi.write(m);
  }
};

void pace(std::chrono::steady_clock::time_point start, int i) {
  std::this_thread::sleep_until(start +
                                std::chrono::microseconds(static_cast<std::int64_t>(i * test::kDt * 1e6)));
}

// One iteration i of the scripted trial: telemetry, and truth / frame / events when they fall due.
void publish_iteration(Link& l, std::uint64_t uid, int i) {
  if (l.with_status && i % 100 == 0) l.publish_status(uid);
  l.telemetry.write(to_wire(test::expected_telemetry(i), uid, static_cast<std::uint32_t>(i)));
  if (i % test::kTruthEvery == 0)
    l.truth.write(truth_to_wire(test::expected_truth(i), 100.0 + test::iteration_t_s(i)));
  if (i % test::kFrameEvery == 0) {
    const int k = i / test::kFrameEvery;
    l.frame(uid, static_cast<std::uint32_t>(k), test::expected_frame(k));
  }
  if (i == test::kStairFrom)
    l.event(uid, test::iteration_t_s(i), "transition", "LINE_FOLLOW -> STAIR_TRAVERSAL");
  if (i == test::kArrivalAt) l.event(uid, test::iteration_t_s(i), "sub_transition", "UP -> SUMMIT_STOP");
}

void run_trial(Link& l, std::uint64_t uid, long iterations) {
  l.event(0, 0.0, "info", "an event about no trial");
  l.event(uid, 0.0, "started", "stair trial", test::trial_config_json(7));
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; iterations < 0 || i < iterations; ++i) {
    pace(start, static_cast<int>(i));
    publish_iteration(l, uid, static_cast<int>(i));
  }
  l.event(uid, test::iteration_t_s(static_cast<int>(iterations)), "finished", "arrived", test::kSummaryJson);
}

void run_early(Link& l, std::uint64_t uid, long iterations, int early, int start_delay_ms) {
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < iterations; ++i) {
    if (i == early) {
      if (start_delay_ms > 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(start_delay_ms));
        start = std::chrono::steady_clock::now() -
                std::chrono::microseconds(static_cast<std::int64_t>(i * test::kDt * 1e6));
      }
      l.event(uid, 0.0, "started", "stair trial", test::trial_config_json(7));
    }
    pace(start, i);
    publish_iteration(l, uid, i);
  }
  l.event(uid, test::iteration_t_s(static_cast<int>(iterations)), "finished", "arrived", test::kSummaryJson);
}

void run_hostile(Link& l, std::uint64_t uid) {
  using namespace test;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  l.event(uid, 0.0, "started", "stair trial", trial_config_json(9));
  auto gap = [] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); };
  int i = 0;
  for (; i < kHostileValidBefore; ++i, gap()) publish_iteration(l, uid, i);
  for (int k = 0; k < kHostileNanTime; ++k, gap()) {
    auto m = to_wire(expected_telemetry(i), uid, static_cast<std::uint32_t>(i));
    m.t_s = k == 0 ? nan : (k == 1 ? std::numeric_limits<double>::infinity() : -1.0);
    l.telemetry.write(m);
  }
  for (int k = 0; k < kHostileZeroStamp; ++k, gap()) {
    auto m = to_wire(expected_telemetry(i), uid, static_cast<std::uint32_t>(i));
    m.stamp_ns = 0;
    l.telemetry.write(m);
  }
  l.event(uid, nan, "info", "an event with a NaN time");
  gap();
  auto bad_truth = truth_to_wire(expected_truth(0), nan);
  l.truth.write(bad_truth);
  gap();
  for (int k = 0; k < kHostileOutOfOrder;
       ++k, gap())  // an earlier iteration again, and an old seq with a new time
    l.telemetry.write(to_wire(k % 2 == 0 ? expected_telemetry(5 + k) : expected_telemetry(i + 50), uid,
                              static_cast<std::uint32_t>(k % 2 == 0 ? 5 + k : 3)));
  for (int k = 0; k < kHostileUnknownTrial; ++k, gap())
    l.telemetry.write(to_wire(expected_telemetry(i), k == 0 ? 0 : uid + 1000 + static_cast<std::uint64_t>(k),
                              static_cast<std::uint32_t>(i)));
  {
    db::RoiFrame big = expected_frame(1);
    big.data.assign(kHostileRoiLimitBytes + 1, 0x55);
    l.frame(uid, 1000, big);
    gap();
    big.data.assign(3 * kHostileRoiLimitBytes, 0x66);
    l.frame(uid, 1001, big);
    gap();
    db::RoiFrame wide = expected_frame(2);
    wide.width = 60000;
    l.frame(uid, 1002, wide);
    gap();
    db::RoiFrame gif = expected_frame(3);
    l.frame(uid, 1003, gif, "gif");
    gap();
    db::RoiFrame empty = expected_frame(4);
    empty.data.clear();
    l.frame(uid, 1004, empty);
    gap();
  }
  for (int k = 0; k < kHostileInvalidField; ++k, gap()) {
    auto m = to_wire(expected_telemetry(i), uid, static_cast<std::uint32_t>(i));
    m.upper_state = 9;
    l.telemetry.write(m);
  }
  for (int k = 0; k < kHostileAbsurdValues; ++k, ++i, gap()) {
    auto m = to_wire(expected_telemetry(i), uid, static_cast<std::uint32_t>(i));
    m.imu_pitch_deg = std::numeric_limits<float>::quiet_NaN();
    m.foot_force[0] = 1e30f;
    l.telemetry.write(m);
  }
  // Two valid iterations delivered in swapped order (as a network may): both belong in the trial.
  l.telemetry.write(to_wire(expected_telemetry(i + 1), uid, static_cast<std::uint32_t>(i + 1)));
  gap();
  l.telemetry.write(to_wire(expected_telemetry(i), uid, static_cast<std::uint32_t>(i)));
  gap();
  i += 2;
  for (int k = 2; k < kHostileValidAfter; ++k, ++i, gap()) publish_iteration(l, uid, i);
  l.event(uid, iteration_t_s(i), "finished", "done", kSummaryJson);
}

bool all_matched(const Link& l) {
  return l.telemetry.matched_readers() > 0 && l.roi.matched_readers() > 0 && l.events.matched_readers() > 0 &&
         l.truth.matched_readers() > 0;
}

}  // namespace

int main(int argc, char** argv) {
  int domain = -1;
  std::string mode = "trial";
  std::uint64_t uid = 4242;
  long iterations = 400;
  double linger_s = 0.3;
  bool need_match = true;
  bool with_status = false;
  int early = 0;
  int start_delay_ms = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto next = [&]() -> std::string { return a + 1 < argc ? argv[++a] : ""; };
    if (k == "--domain")
      domain = std::stoi(next());
    else if (k == "--mode")
      mode = next();
    else if (k == "--uid")
      uid = std::stoull(next());
    else if (k == "--iterations")
      iterations = std::stol(next());
    else if (k == "--linger-s")
      linger_s = std::stod(next());
    else if (k == "--no-match")
      need_match = false;
    else if (k == "--status")
      with_status = true;
    else if (k == "--early")
      early = std::stoi(next());
    else if (k == "--start-delay-ms")
      start_delay_ms = std::stoi(next());
    else {
      std::fprintf(stderr, "dds_test_publisher: unknown argument %s\n", k.c_str());
      return 2;
    }
  }
  if (domain < 0 || (mode != "trial" && mode != "hang" && mode != "hostile" && mode != "early") ||
      (mode == "early" && (early <= 0 || early >= iterations)) || start_delay_ms < 0) {
    std::fprintf(stderr,
                 "dds_test_publisher: --domain D --mode trial|hang|hostile|early (early: 0 < --early < "
                 "--iterations, --start-delay-ms >= 0)\n");
    return 2;
  }
  Link link(domain);
  link.with_status = with_status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (need_match && !all_matched(link)) {
    if (std::chrono::steady_clock::now() > deadline) {
      std::fprintf(stderr, "dds_test_publisher: no recorder matched within 20 s\n");
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::cout << "ready" << std::endl;
  std::string go;
  if (!std::getline(std::cin, go)) return 4;
  if (mode == "trial") run_trial(link, uid, iterations);
  if (mode == "hang") run_trial(link, uid, -1);
  if (mode == "hostile") run_hostile(link, uid);
  if (mode == "early") run_early(link, uid, iterations, early, start_delay_ms);
  dds_wait_for_acks(link.events.get(), DDS_SECS(5));
  std::cout << "done" << std::endl;
  std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(linger_s * 1000)));
  return 0;
}
