// The per-iteration trace of a trial as CSV (`s2d run --trace`): every loop iteration's state,
// sub-state, attitude, foot forces, ranges, odometry, command and loop period, and the ground truth.
#pragma once
#include <ostream>

#include "agent/trial/trial_record.hpp"

namespace s2d::trial {

void write_trial_trace_csv(std::ostream& out, const TrialRecord& r);

}  // namespace s2d::trial
