// The sub-controllers' phases as they appear in TelemetrySample::sub_state. Defined here, once, so
// the agent that writes them and the analysis that reads them (also from imported real-robot traces)
// agree on the numbers.
#pragma once
#include <cstdint>

namespace s2d {

// STAIR_TRAVERSAL (Section 4.4, Figure 6).
enum class StairPhase : std::uint8_t { UP = 0, SUMMIT_STOP, SUMMIT_BACK, SUMMIT_STOP2, SUMMIT_SHIFT, SUMMIT_TURN, DOWN, EXIT };
// NARROW_CORRIDOR (Section 4.3).
enum class CorridorPhase : std::uint8_t { APPROACH = 0, YAW1, PUSH, YAW2, INPLACE_YAW, EXIT_WALK, DONE, FAILED };

}  // namespace s2d
