// Conversions between the project's in-memory records (shared/trace/trace.hpp) and the rt/s2d/ wire
// types (shared/msg/idl/s2d.idl). Used by the agent (which publishes) and the recorder (which
// receives). Library s2d_msg_convert; it depends on s2d_msgs and s2d_shared only.
//
// Outgoing messages with strings or sequences BORROW the caller's storage (no copy, no allocation):
// keep the *Wire object alive and unchanged until dds_write returns. Incoming messages are copied
// into owned std::string / std::vector and validated: a sample a well-behaved sender never produces
// (non-finite time, an unknown upper state, a NUL-less bounded string, an oversized image) throws
// WireError naming the field, so a receiver can count it and go on.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "s2d.h"
#include "shared/trace/trace.hpp"

namespace s2d::msg {

// A received sample that cannot be used as given; the message names the field and the value.
struct WireError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- rt/s2d/telemetry ----------------------------------------------------------------------------
// The wire identity of a telemetry sample beside the sample itself.
struct TelemetryWire {
  std::uint64_t trial_uid = 0;  // agent-assigned, never 0 inside a trial
  std::uint32_t seq = 0;        // iteration number within the trial, from 0
  std::int64_t stamp_ns = 0;    // sender's wall clock (CLOCK_REALTIME) at publication
  TelemetrySample sample;
};
s2d_msg_Telemetry to_msg(const TelemetryWire& w);
TelemetryWire from_msg(const s2d_msg_Telemetry& m);  // throws WireError

// ---- rt/s2d/sim/truth ------------------------------------------------------------------------------
// TruthSample::t_s travels as SimTruth::sim_t_s.
struct TruthWire {
  std::int64_t stamp_ns = 0;
  TruthSample sample;
};
s2d_msg_SimTruth to_msg(const TruthWire& w);
TruthWire from_msg(const s2d_msg_SimTruth& m);  // throws WireError

// ---- rt/s2d/trial/event ----------------------------------------------------------------------------
struct TrialEventWire {
  std::uint64_t trial_uid = 0;    // 0 for events about no trial
  std::string console_id;         // the console whose command this answers ("" if none)
  std::uint64_t command_seq = 0;  // that command's seq (0 if none)
  std::int64_t stamp_ns = 0;
  TrialEvent event;  // t_s, kind (<= 23 chars on the wire), detail
  std::string json;  // started: configuration; finished/aborted: summary; else ""
};
s2d_msg_TrialEvent to_msg(const TrialEventWire& w);    // borrows event.detail and json
TrialEventWire from_msg(const s2d_msg_TrialEvent& m);  // null strings read as ""; throws WireError

// ---- rt/s2d/roi ------------------------------------------------------------------------------------
// A compressed camera ROI frame; maps 1:1 onto trial::RoiFrame and db::RoiFrame.
struct RoiImageWire {
  std::uint64_t trial_uid = 0;
  std::uint32_t seq = 0;  // frame number within the trial
  std::int64_t stamp_ns = 0;
  double t_s = 0.0;  // trial time of the exposure
  int width_px = 0;
  int height_px = 0;
  std::string encoding;  // "jpeg" | "png"
  std::vector<std::uint8_t> data;
};
inline constexpr std::size_t kDefaultMaxRoiBytes = 2u << 20;  // 2 MiB: a 640x240 ROI JPEG is ~10-40 kB
s2d_msg_RoiImage to_msg(const RoiImageWire& w);               // borrows data
// Throws WireError if the image exceeds max_bytes, has zero/absurd size or an unknown encoding.
RoiImageWire from_msg(const s2d_msg_RoiImage& m, std::size_t max_bytes = kDefaultMaxRoiBytes);

// ---- rt/s2d/trial/command --------------------------------------------------------------------------
struct TrialCommandWire {
  std::string console_id;
  std::uint64_t command_seq = 0;
  std::int64_t stamp_ns = 0;
  std::string kind;         // start | stop | estop | clear
  std::string config_json;  // start only
};
s2d_msg_TrialCommand to_msg(const TrialCommandWire& w);    // borrows config_json
TrialCommandWire from_msg(const s2d_msg_TrialCommand& m);  // throws WireError

// Reads a bounded IDL string (char[N]); throws WireError naming `field` if it has no terminating NUL.
std::string bounded_string(const char* data, std::size_t capacity, const char* field);

}  // namespace s2d::msg
