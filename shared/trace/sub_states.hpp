// The sub-controllers' phases as they appear in TelemetrySample::sub_state. Defined here, once, so
// the agent that writes them and the analysis that reads them (also from imported real-robot traces)
// agree on the numbers.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "shared/core/name_table.hpp"

namespace s2d {

// STAIR_TRAVERSAL (Section 4.4, Figure 6).
enum class StairPhase : std::uint8_t { UP = 0, SUMMIT_STOP, SUMMIT_BACK, SUMMIT_STOP2, SUMMIT_SHIFT, SUMMIT_TURN, DOWN, EXIT };
inline constexpr NameTable<StairPhase, 8> kStairPhaseNames{
    {"UP", "SUMMIT_STOP", "SUMMIT_BACK", "SUMMIT_STOP2", "SUMMIT_SHIFT", "SUMMIT_TURN", "DOWN", "EXIT"}};
inline const char* to_string(StairPhase p) { return kStairPhaseNames.name(p); }
// NARROW_CORRIDOR (Section 4.3).
enum class CorridorPhase : std::uint8_t { APPROACH = 0, YAW1, PUSH, YAW2, INPLACE_YAW, EXIT_WALK, DONE, FAILED };
inline constexpr NameTable<CorridorPhase, 8> kCorridorPhaseNames{
    {"APPROACH", "YAW1", "PUSH", "YAW2", "INPLACE_YAW", "EXIT_WALK", "DONE", "FAILED"}};
inline const char* to_string(CorridorPhase p) { return kCorridorPhaseNames.name(p); }

}  // namespace s2d
