// Helpers for driving the simulated Go2 in tests: the shipped model at a chosen pose, stepping
// with a held command, and reading the truth.
#pragma once
#include <functional>
#include <string>

#include "agent/sim/sim.hpp"

namespace s2d::test {

std::string assets(const std::string& file);
sim::SimModel model(const std::string& course);
// The model with the start pose moved (no jitter) so a test can stand the robot anywhere.
sim::SimModel model_at(const std::string& course, Vec2 position_m, double yaw_deg);
// Steps `seconds`, re-sending `c` every 0.1 s when it is a move (as the agent would); `each` runs
// after every step.
void run_for(const sim::SimModel& m, sim::SimState& s, double seconds, const SportCommand& c,
             const std::function<void(const sim::SimState&)>& each = {});
SportCommand move(double vx, double vyaw = 0.0);
SportCommand stop();

}  // namespace s2d::test
