// The top-platform arrival detector (Section 4.4): after a minimum climb time, arrival when a deep
// climb has been seen (min pitch < PITCH_DEEP) and the pitch has since recovered by the margin
// (pitch - min pitch > PITCH_RECOVERY), evaluated on settled samples. Options beyond the paper:
// a single absolute threshold, and a four-foot confirmation gate.
#pragma once
#include "agent/nav/stair_traversal.hpp"

namespace s2d::nav {

// Feeds one sample. `settled` says whether it may update the deepest pitch and fire the rule
// (climb-settle: only late in a stop; continuous: every sample). Returns the rule that fired now.
ArrivalReason arrival_update(const StairParams& p, StairState& s, double pitch_deg,
                             const std::array<float, 4>& foot_force, double t_s, bool settled);

}  // namespace s2d::nav
