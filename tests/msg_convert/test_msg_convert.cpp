// Records <-> rt/s2d/ wire types: field-by-field round trips (in memory and through Cyclone's
// serializer on loopback), and hostile received samples rejected with the field named.
// Domain id 140 belongs to this file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

using namespace s2d;
using namespace s2d::msg;

namespace {

TelemetrySample sample_telemetry() {
  TelemetrySample s;
  s.t_s = 12.345;
  s.upper_state = UpperState::STAIR_TRAVERSAL;
  s.sub_state = 3;
  s.imu_pitch_deg = -24.7f;
  s.imu_roll_deg = 1.5f;
  s.imu_yaw_deg = 91.0f;
  s.gyro_x_rps = 0.1f;
  s.gyro_y_rps = -0.2f;
  s.gyro_z_rps = 0.3f;
  s.foot_force = {30, 0, 31, 2};
  s.range_front_m = 0.5f;
  s.range_left_m = 0.27f;
  s.range_right_m = 2.0f;
  s.odom_x_m = 3.2f;
  s.odom_y_m = -0.4f;
  s.cmd_vx_mps = 0.3f;
  s.cmd_vy_mps = 0.01f;
  s.cmd_vyaw_rps = -0.5f;
  s.loop_period_s = 0.0667f;
  s.line_offset_m = 0.02f;
  s.line_slope = -0.1f;
  s.line_valid = 1;
  s.stair_min_pitch_deg = -26.0f;
  s.stair_margin_deg = 12.5f;
  s.stair_peak_events = 4;
  return s;
}

void expect_same(const TelemetrySample& a, const TelemetrySample& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.upper_state, b.upper_state);
  EXPECT_EQ(a.sub_state, b.sub_state);
  EXPECT_EQ(a.imu_pitch_deg, b.imu_pitch_deg);
  EXPECT_EQ(a.imu_roll_deg, b.imu_roll_deg);
  EXPECT_EQ(a.imu_yaw_deg, b.imu_yaw_deg);
  EXPECT_EQ(a.gyro_x_rps, b.gyro_x_rps);
  EXPECT_EQ(a.gyro_y_rps, b.gyro_y_rps);
  EXPECT_EQ(a.gyro_z_rps, b.gyro_z_rps);
  EXPECT_EQ(a.foot_force, b.foot_force);
  EXPECT_EQ(a.range_front_m, b.range_front_m);
  EXPECT_EQ(a.range_left_m, b.range_left_m);
  EXPECT_EQ(a.range_right_m, b.range_right_m);
  EXPECT_EQ(a.odom_x_m, b.odom_x_m);
  EXPECT_EQ(a.odom_y_m, b.odom_y_m);
  EXPECT_EQ(a.cmd_vx_mps, b.cmd_vx_mps);
  EXPECT_EQ(a.cmd_vy_mps, b.cmd_vy_mps);
  EXPECT_EQ(a.cmd_vyaw_rps, b.cmd_vyaw_rps);
  EXPECT_EQ(a.loop_period_s, b.loop_period_s);
  EXPECT_EQ(a.line_offset_m, b.line_offset_m);
  EXPECT_EQ(a.line_slope, b.line_slope);
  EXPECT_EQ(a.line_valid, b.line_valid);
  EXPECT_EQ(a.stair_min_pitch_deg, b.stair_min_pitch_deg);
  EXPECT_EQ(a.stair_margin_deg, b.stair_margin_deg);
  EXPECT_EQ(a.stair_peak_events, b.stair_peak_events);
}

}  // namespace

TEST(MsgConvert, TelemetryRoundTripsEveryField) {
  const TelemetryWire w{77, 12, 1234567890123, sample_telemetry()};
  const TelemetryWire back = from_msg(to_msg(w));
  EXPECT_EQ(back.trial_uid, 77u);
  EXPECT_EQ(back.seq, 12u);
  EXPECT_EQ(back.stamp_ns, 1234567890123);
  expect_same(back.sample, w.sample);
}

TEST(MsgConvert, TruthRoundTripsEveryField) {
  TruthWire w;
  w.stamp_ns = 5;
  w.sample = {3.5,  1.0f, 2.0f, 0.3f, 45.0f, -20.0f, 1.0f, 0.25f, {-1, 0, 1, 2}, 1, 1, 0.004f, 0, 0.12f,
              {1.19f, 1.18f, 0.81f, 0.8f}, {1.9f, 2.1f, 1.91f, 2.09f}, {0.0f, 0.15f, 0.3f, 0.45f}};
  const TruthWire b = from_msg(to_msg(w));
  EXPECT_EQ(b.stamp_ns, 5);
  EXPECT_EQ(b.sample.t_s, 3.5);
  EXPECT_EQ(b.sample.x_m, 1.0f);
  EXPECT_EQ(b.sample.y_m, 2.0f);
  EXPECT_EQ(b.sample.z_m, 0.3f);
  EXPECT_EQ(b.sample.yaw_deg, 45.0f);
  EXPECT_EQ(b.sample.pitch_deg, -20.0f);
  EXPECT_EQ(b.sample.roll_deg, 1.0f);
  EXPECT_EQ(b.sample.vx_mps, 0.25f);
  EXPECT_EQ(b.sample.foot_level, w.sample.foot_level);
  EXPECT_EQ(b.sample.on_top, 1);
  EXPECT_EQ(b.sample.contact, 1);
  EXPECT_EQ(b.sample.penetration_m, 0.004f);
  EXPECT_EQ(b.sample.fall, 0);
  EXPECT_EQ(b.sample.far_edge_m, 0.12f);
  EXPECT_EQ(b.sample.foot_x_m, w.sample.foot_x_m);
  EXPECT_EQ(b.sample.foot_y_m, w.sample.foot_y_m);
  EXPECT_EQ(b.sample.foot_z_m, w.sample.foot_z_m);
}

TEST(MsgConvert, EventAndCommandRoundTripTheirStrings) {
  TrialEventWire e;
  e.trial_uid = 9;
  e.console_id = "laptop-1";
  e.command_seq = 4;
  e.stamp_ns = 99;
  e.event = upper_transition(1.25, UpperState::LINE_FOLLOW, UpperState::OBSTACLE_DETECTED,
                             EventReason::obstacle_ahead,
                             "LINE_FOLLOW -> OBSTACLE_DETECTED: front range 0.48 m < 0.50 m");
  e.json = R"({"a":1})";
  const TrialEventWire b = from_msg(to_msg(e));
  EXPECT_EQ(b.trial_uid, 9u);
  EXPECT_EQ(b.console_id, "laptop-1");
  EXPECT_EQ(b.command_seq, 4u);
  EXPECT_EQ(b.event.t_s, 1.25);
  EXPECT_EQ(b.event.kind, EventKind::transition);
  EXPECT_EQ(b.event.detail, e.event.detail);
  // The wire carries the kind's name and the text; the transition's states are read back from it.
  EXPECT_EQ(b.event.machine, EventMachine::upper);
  EXPECT_EQ(b.event.from_state, e.event.from_state);
  EXPECT_EQ(b.event.to_state, e.event.to_state);
  EXPECT_EQ(b.json, e.json);

  TrialCommandWire c{"laptop-1", 3, 100, "start", R"({"kind":"stair","seed":1})"};
  const TrialCommandWire cb = from_msg(to_msg(c));
  EXPECT_EQ(cb.console_id, c.console_id);
  EXPECT_EQ(cb.command_seq, 3u);
  EXPECT_EQ(cb.kind, "start");
  EXPECT_EQ(cb.config_json, c.config_json);
}

TEST(MsgConvert, AnUnknownEventKindIsAWireError) {
  TrialEventWire e;
  e.stamp_ns = 1;
  e.event = {0.5, EventKind::info, "x"};
  s2d_msg_TrialEvent m = to_msg(e);
  std::strncpy(m.kind, "teleport", sizeof m.kind);
  EXPECT_THROW(from_msg(m), WireError);
}

TEST(MsgConvert, LongConsoleIdIsTruncatedToItsBound) {
  TrialCommandWire c;
  c.console_id = std::string(100, 'x');
  c.kind = "stop";
  EXPECT_EQ(from_msg(to_msg(c)).console_id, std::string(63, 'x'));
}

TEST(MsgConvert, RoiRoundTripsAndHostileImagesAreRejected) {
  RoiImageWire w;
  w.trial_uid = 1;
  w.seq = 2;
  w.t_s = 0.5;
  w.width_px = 640;
  w.height_px = 240;
  w.encoding = "jpeg";
  w.data = {0xff, 0xd8, 1, 2, 3, 0xff, 0xd9};
  const RoiImageWire b = from_msg(to_msg(w));
  EXPECT_EQ(b.data, w.data);
  EXPECT_EQ(b.width_px, 640);
  EXPECT_EQ(b.height_px, 240);
  EXPECT_EQ(b.encoding, "jpeg");
  EXPECT_THROW(from_msg(to_msg(w), 4), WireError);  // oversized for this receiver
  RoiImageWire bad = w;
  bad.encoding = "bmp";
  EXPECT_THROW(from_msg(to_msg(bad)), WireError);
  bad = w;
  bad.width_px = 0;
  EXPECT_THROW(from_msg(to_msg(bad)), WireError);
  bad = w;
  bad.data.clear();
  EXPECT_THROW(from_msg(to_msg(bad)), WireError);
}

TEST(MsgConvert, HostileTelemetryIsRejectedWithTheFieldNamed) {
  TelemetryWire w{1, 0, 0, sample_telemetry()};
  auto m = to_msg(w);
  m.t_s = std::nan("");
  try {
    from_msg(m);
    FAIL() << "NaN time accepted";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("t_s"), std::string::npos);
  }
  m = to_msg(w);
  m.upper_state = 42;
  EXPECT_THROW(from_msg(m), WireError);
  s2d_msg_TrialEvent ev = to_msg(TrialEventWire{});
  std::memset(ev.kind, 'k', sizeof ev.kind);  // no terminating NUL
  EXPECT_THROW(from_msg(ev), WireError);
}

TEST(MsgConvert, TelemetryAndRoiSurviveCycloneSerialization) {
  dds::Participant pp(140);
  dds::Writer<s2d_msg_Telemetry> tw(pp, s2d_msg_Telemetry_desc, dds::topics::kTelemetry,
                                    dds::topics::telemetry_qos());
  dds::Reader<s2d_msg_Telemetry> tr(pp, s2d_msg_Telemetry_desc, dds::topics::kTelemetry,
                                    dds::topics::telemetry_qos());
  dds::Writer<s2d_msg_RoiImage> rw(pp, s2d_msg_RoiImage_desc, dds::topics::kRoi, dds::topics::roi_qos());
  dds::Reader<s2d_msg_RoiImage> rr(pp, s2d_msg_RoiImage_desc, dds::topics::kRoi, dds::topics::roi_qos());
  const TelemetryWire w{5, 6, 7, sample_telemetry()};
  RoiImageWire roi;
  roi.trial_uid = 5;
  roi.width_px = 4;
  roi.height_px = 2;
  roi.encoding = "png";
  roi.data.assign(3000, 0xab);
  std::optional<TelemetryWire> got;
  std::optional<RoiImageWire> got_roi;
  for (int i = 0; i < 200 && (!got || !got_roi); ++i) {
    tw.write(to_msg(w));
    rw.write(to_msg(roi));
    tr.wait(std::chrono::milliseconds(10));
    tr.take([&](const s2d_msg_Telemetry& m, const dds_sample_info_t&) { got = from_msg(m); });
    rr.take([&](const s2d_msg_RoiImage& m, const dds_sample_info_t&) { got_roi = from_msg(m); });
  }
  ASSERT_TRUE(got);
  ASSERT_TRUE(got_roi);
  EXPECT_EQ(got->trial_uid, 5u);
  expect_same(got->sample, w.sample);
  EXPECT_EQ(got_roi->data, roi.data);
}
