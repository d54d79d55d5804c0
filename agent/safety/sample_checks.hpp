// Hostile-sample checks: one function per robot stream, applied by every backend before a sample is
// merged into the agent's snapshot. A rejected sample is counted and dropped; it never refreshes the
// stream's age, so a flood of garbage looks like a stale stream to the supervisor. Pure.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "agent/safety/safety_params.hpp"
#include "shared/robot/robot_io.hpp"

namespace s2d::safety {

enum class Stream : std::uint8_t { lowstate = 0, sportstate = 1, range = 2, camera = 3 };
inline constexpr int kStreamCount = 4;
const char* to_string(Stream s);

// Each returns the reason the candidate is hostile, or nothing if it may be used. `candidate` holds the
// new sample in the fields of its stream; `previous_stamp_s` is the last accepted stamp of that stream
// (< 0 if none). A stamp older than the previous one is out of order.
std::optional<std::string> check_lowstate(const SampleLimits& l, const RobotSensors& candidate,
                                          double previous_stamp_s);
std::optional<std::string> check_sportstate(const SampleLimits& l, const RobotSensors& candidate,
                                            double previous_stamp_s);
std::optional<std::string> check_range(const SampleLimits& l, const RobotSensors& candidate,
                                       double previous_stamp_s);
// An encoded camera image before decoding, and its decoded size after.
std::optional<std::string> check_image_bytes(const SampleLimits& l, long encoded_bytes);
std::optional<std::string> check_image_size(const SampleLimits& l, int width_px, int height_px);

// Counts of rejected samples, per stream.
struct HostileCounts {
  std::uint64_t per_stream[kStreamCount] = {0, 0, 0, 0};
  std::string last_reason;  // the most recent rejection, for the status and logs
  std::uint64_t total() const { return per_stream[0] + per_stream[1] + per_stream[2] + per_stream[3]; }
};

}  // namespace s2d::safety
