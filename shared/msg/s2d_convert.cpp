#include "shared/msg/s2d_convert.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace s2d::msg {
namespace {

template <std::size_t N>
void put(char (&dst)[N], const std::string& src) {
  const std::size_t n = std::min(src.size(), N - 1);
  src.copy(dst, n);
  std::memset(dst + n, 0, N - n);
}

template <std::size_t N>
std::string get(const char (&src)[N], const char* field) {
  return bounded_string(src, N, field);
}

char* borrow(const std::string& s) {
  return const_cast<char*>(s.c_str());
}  // dds_write only reads

void require_finite(double v, const char* field) {
  if (!std::isfinite(v)) throw WireError(fmt::format("{}: not a finite number ({})", field, v));
}

}  // namespace

std::string bounded_string(const char* data, std::size_t capacity, const char* field) {
  const void* nul = std::memchr(data, '\0', capacity);
  if (!nul)
    throw WireError(fmt::format("{}: bounded string of {} bytes has no terminating NUL", field, capacity));
  return std::string(data, static_cast<const char*>(nul));
}

s2d_msg_Telemetry to_msg(const TelemetryWire& w) {
  const TelemetrySample& s = w.sample;
  s2d_msg_Telemetry m{};
  m.trial_uid = w.trial_uid;
  m.seq = w.seq;
  m.stamp_ns = w.stamp_ns;
  m.t_s = s.t_s;
  m.upper_state = static_cast<std::uint8_t>(s.upper_state);
  m.sub_state = s.sub_state;
  m.imu_pitch_deg = s.imu_pitch_deg;
  m.imu_roll_deg = s.imu_roll_deg;
  m.imu_yaw_deg = s.imu_yaw_deg;
  m.gyro_rps[0] = s.gyro_x_rps;
  m.gyro_rps[1] = s.gyro_y_rps;
  m.gyro_rps[2] = s.gyro_z_rps;
  for (int i = 0; i < 4; ++i) m.foot_force[i] = s.foot_force[i];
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

TelemetryWire from_msg(const s2d_msg_Telemetry& m) {
  require_finite(m.t_s, "telemetry.t_s");
  if (m.upper_state > static_cast<std::uint8_t>(UpperState::EXIT))
    throw WireError(fmt::format("telemetry.upper_state: {} is not an upper state (0..6)", m.upper_state));
  TelemetryWire w;
  w.trial_uid = m.trial_uid;
  w.seq = m.seq;
  w.stamp_ns = m.stamp_ns;
  TelemetrySample& s = w.sample;
  s.t_s = m.t_s;
  s.upper_state = static_cast<UpperState>(m.upper_state);
  s.sub_state = m.sub_state;
  s.imu_pitch_deg = m.imu_pitch_deg;
  s.imu_roll_deg = m.imu_roll_deg;
  s.imu_yaw_deg = m.imu_yaw_deg;
  s.gyro_x_rps = m.gyro_rps[0];
  s.gyro_y_rps = m.gyro_rps[1];
  s.gyro_z_rps = m.gyro_rps[2];
  for (int i = 0; i < 4; ++i) s.foot_force[i] = m.foot_force[i];
  s.range_front_m = m.range_front_m;
  s.range_left_m = m.range_left_m;
  s.range_right_m = m.range_right_m;
  s.odom_x_m = m.odom_x_m;
  s.odom_y_m = m.odom_y_m;
  s.cmd_vx_mps = m.cmd_vx_mps;
  s.cmd_vy_mps = m.cmd_vy_mps;
  s.cmd_vyaw_rps = m.cmd_vyaw_rps;
  s.loop_period_s = m.loop_period_s;
  s.line_offset_m = m.line_offset_m;
  s.line_slope = m.line_slope;
  s.line_valid = m.line_valid;
  s.stair_min_pitch_deg = m.stair_min_pitch_deg;
  s.stair_margin_deg = m.stair_margin_deg;
  s.stair_peak_events = m.stair_peak_events;
  return w;
}

s2d_msg_SimTruth to_msg(const TruthWire& w) {
  const TruthSample& s = w.sample;
  s2d_msg_SimTruth m{};
  m.stamp_ns = w.stamp_ns;
  m.sim_t_s = s.t_s;
  m.x_m = s.x_m;
  m.y_m = s.y_m;
  m.z_m = s.z_m;
  m.yaw_deg = s.yaw_deg;
  m.pitch_deg = s.pitch_deg;
  m.roll_deg = s.roll_deg;
  m.vx_mps = s.vx_mps;
  for (int i = 0; i < 4; ++i) m.foot_level[i] = s.foot_level[i];
  m.on_top = s.on_top;
  m.contact = s.contact;
  m.penetration_m = s.penetration_m;
  m.fall = s.fall;
  m.far_edge_m = s.far_edge_m;
  for (int i = 0; i < 4; ++i) {
    m.foot_x_m[i] = s.foot_x_m[i];
    m.foot_y_m[i] = s.foot_y_m[i];
    m.foot_z_m[i] = s.foot_z_m[i];
  }
  return m;
}

TruthWire from_msg(const s2d_msg_SimTruth& m) {
  require_finite(m.sim_t_s, "sim_truth.sim_t_s");
  TruthWire w;
  w.stamp_ns = m.stamp_ns;
  TruthSample& s = w.sample;
  s.t_s = m.sim_t_s;
  s.x_m = m.x_m;
  s.y_m = m.y_m;
  s.z_m = m.z_m;
  s.yaw_deg = m.yaw_deg;
  s.pitch_deg = m.pitch_deg;
  s.roll_deg = m.roll_deg;
  s.vx_mps = m.vx_mps;
  for (int i = 0; i < 4; ++i) s.foot_level[i] = m.foot_level[i];
  s.on_top = m.on_top;
  s.contact = m.contact;
  s.penetration_m = m.penetration_m;
  s.fall = m.fall;
  s.far_edge_m = m.far_edge_m;
  for (int i = 0; i < 4; ++i) {
    s.foot_x_m[i] = m.foot_x_m[i];
    s.foot_y_m[i] = m.foot_y_m[i];
    s.foot_z_m[i] = m.foot_z_m[i];
  }
  return w;
}

s2d_msg_TrialEvent to_msg(const TrialEventWire& w) {
  s2d_msg_TrialEvent m{};
  m.trial_uid = w.trial_uid;
  put(m.console_id, w.console_id);
  m.command_seq = w.command_seq;
  m.stamp_ns = w.stamp_ns;
  m.t_s = w.event.t_s;
  put(m.kind, std::string(to_string(w.event.kind)));
  m.detail = borrow(w.event.detail);
  m.json = borrow(w.json);
  return m;
}

TrialEventWire from_msg(const s2d_msg_TrialEvent& m) {
  require_finite(m.t_s, "trial_event.t_s");
  TrialEventWire w;
  w.trial_uid = m.trial_uid;
  w.console_id = get(m.console_id, "trial_event.console_id");
  w.command_seq = m.command_seq;
  w.stamp_ns = m.stamp_ns;
  w.event.t_s = m.t_s;
  try {
    w.event = event_from_text(m.t_s, get(m.kind, "trial_event.kind"), m.detail ? m.detail : "");
  } catch (const std::invalid_argument& e) {
    throw WireError(std::string("trial_event.kind: ") + e.what());
  }
  w.json = m.json ? m.json : "";
  return w;
}

s2d_msg_RoiImage to_msg(const RoiImageWire& w) {
  s2d_msg_RoiImage m{};
  m.trial_uid = w.trial_uid;
  m.seq = w.seq;
  m.stamp_ns = w.stamp_ns;
  m.t_s = w.t_s;
  m.width_px = static_cast<std::uint16_t>(std::clamp(w.width_px, 0, 65535));
  m.height_px = static_cast<std::uint16_t>(std::clamp(w.height_px, 0, 65535));
  put(m.encoding, w.encoding);
  m.data._buffer = const_cast<std::uint8_t*>(w.data.data());
  m.data._length = static_cast<std::uint32_t>(w.data.size());
  m.data._maximum = m.data._length;
  m.data._release = false;
  return m;
}

RoiImageWire from_msg(const s2d_msg_RoiImage& m, std::size_t max_bytes) {
  require_finite(m.t_s, "roi.t_s");
  if (m.data._length > max_bytes)
    throw WireError(
        fmt::format("roi.data: {} bytes exceed the limit of {} bytes", m.data._length, max_bytes));
  if (m.data._length == 0 || m.data._buffer == nullptr) throw WireError("roi.data: empty image");
  if (m.width_px == 0 || m.height_px == 0)
    throw WireError(fmt::format("roi: image size {}x{} px is empty", m.width_px, m.height_px));
  RoiImageWire w;
  w.encoding = get(m.encoding, "roi.encoding");
  if (w.encoding != "jpeg" && w.encoding != "png")
    throw WireError(fmt::format("roi.encoding: '{}' is not jpeg or png", w.encoding));
  w.trial_uid = m.trial_uid;
  w.seq = m.seq;
  w.stamp_ns = m.stamp_ns;
  w.t_s = m.t_s;
  w.width_px = m.width_px;
  w.height_px = m.height_px;
  w.data.assign(m.data._buffer, m.data._buffer + m.data._length);
  return w;
}

s2d_msg_TrialCommand to_msg(const TrialCommandWire& w) {
  s2d_msg_TrialCommand m{};
  put(m.console_id, w.console_id);
  m.command_seq = w.command_seq;
  m.stamp_ns = w.stamp_ns;
  put(m.kind, w.kind);
  m.config_json = borrow(w.config_json);
  return m;
}

TrialCommandWire from_msg(const s2d_msg_TrialCommand& m) {
  TrialCommandWire w;
  w.console_id = get(m.console_id, "trial_command.console_id");
  w.command_seq = m.command_seq;
  w.stamp_ns = m.stamp_ns;
  w.kind = get(m.kind, "trial_command.kind");
  w.config_json = m.config_json ? m.config_json : "";
  return w;
}

}  // namespace s2d::msg
