// Topic names and QoS of every topic the project reads or writes, in one place.
#pragma once
#include "shared/dds/dds.hpp"

namespace s2d::dds::topics {

// Unitree's own topics, named as the Go2 and unitree_sdk2 name them.
inline constexpr const char* kLowState = "rt/lowstate";
inline constexpr const char* kSportModeState = "rt/sportmodestate";
inline constexpr const char* kRangeInfo = "rt/utlidar/range_info";
inline constexpr const char* kSportRequest = "rt/api/sport/request";
inline constexpr const char* kSportResponse = "rt/api/sport/response";
inline constexpr const char* kVideoRequest = "rt/api/videohub/request";
inline constexpr const char* kVideoResponse = "rt/api/videohub/response";

// The project's topics (shared/msg/idl/s2d.idl).
inline constexpr const char* kTelemetry = "rt/s2d/telemetry";
inline constexpr const char* kRoi = "rt/s2d/roi";
inline constexpr const char* kTrialCommand = "rt/s2d/trial/command";
inline constexpr const char* kTrialEvent = "rt/s2d/trial/event";
inline constexpr const char* kHeartbeat = "rt/s2d/heartbeat";
inline constexpr const char* kAgentStatus = "rt/s2d/agent/status";
inline constexpr const char* kSimTruth = "rt/s2d/sim/truth";

// Streams: best-effort, bounded history deep enough for a reader that polls at ~100 Hz.
inline QosProfile telemetry_qos() { return best_effort(256); }
inline QosProfile roi_qos() { return best_effort(8); }
inline QosProfile robot_state_qos() { return best_effort(8); }  // Unitree readers: best-effort volatile
inline QosProfile sport_request_qos() { return reliable_volatile(16); }  // as the SDK writes requests
// Commands, events and status must not lose the first sample to discovery: reliable + transient-local.
inline QosProfile trial_command_qos() { return reliable_transient(32); }
inline QosProfile trial_event_qos() { return reliable_transient(256); }
inline QosProfile heartbeat_qos() { return best_effort(4); }
inline QosProfile agent_status_qos() { return reliable_transient(1); }
inline QosProfile sim_truth_qos() { return best_effort(64); }

}  // namespace s2d::dds::topics
