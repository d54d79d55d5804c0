// What a finished trial's coordinator state contributes to its record: transitions, the corridor
// figures and the stair machine's arrival (rule, peak count, watchdog), taken from the state itself
// rather than read back out of event text. Shared by the lockstep driver and any real-time loop.
#pragma once
#include "agent/trial/trial_record.hpp"
#include "agent/nav/coordinator.hpp"
#include "agent/nav/nav_params.hpp"

namespace s2d::trial {

void record_coordinator_results(const nav::CoordinatorState& cs, const nav::NavParams& p, TrialRecord& r);

// One loop iteration's telemetry: what the coordinator saw (sensors), decided (its state and output)
// and sent (`command`, after any safety override), with the measured loop period.
TelemetrySample telemetry_sample(double t_s, const nav::CoordinatorState& cs, const nav::CoordinatorOutput& out,
                                 const RobotSensors& sensors, const SportCommand& command, double period_s);

// Judges a route that ends at the end of the tape (the line isolation trial) against the course:
// the coordinator ends such a route on any final loss of the line, so the ground-truth position at
// EXIT must have reached the track's end (`track.end_m`, within `line_end_reach_m`). Sets
// r.line_end_progress_m and, if short, marks the trial failed ("line lost before the track's end").
// `at` is the robot's true position at EXIT.
void judge_line_end(const Course& course, Vec2 at, TrialRecord& r);
constexpr double line_end_reach_m = 0.5;  // the camera sees the floor from ~0.48 m ahead of the body:
                                          // the tape's end leaves the view that far before the body

}  // namespace s2d::trial
