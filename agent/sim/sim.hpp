// The simulated Go2 on the course: immutable model (course + robot) apart from mutable state;
// step(dt) on a virtual clock. Same seed, same commands -> bit-identical output.
#pragma once
#include <cstdint>
#include <string>

#include "agent/sim/robot_model.hpp"
#include "agent/sim/sim_state.hpp"
#include "shared/course/course.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::sim {

// Everything that does not change during a trial.
struct SimModel {
  Course course;
  RobotModel robot;
};

SimModel load_sim_model(const std::string& course_file, const std::string& course_name,
                        const std::string& robot_file);

// A new trial: the robot standing in balance at the course's start pose, with the seed's approach
// offset, heading skew, gait phase and sensor/odometry errors.
SimState init_state(const SimModel& m, std::uint64_t seed);

// Hands a request to the sport service; it acts on it after the command latency.
void send_command(const SimModel& m, SimState& s, const SportCommand& c);

// Advances the simulation by dt seconds (use small steps: 2 ms matches the 500 Hz lowstate).
void step(const SimModel& m, SimState& s, double dt_s);

// Ground truth now (never shown to the agent).
TruthSample truth(const SimModel& m, const SimState& s);

// The recommended integration step.
inline constexpr double kStep_s = 0.002;

// --- pieces of step(), one file each ---
void sport_update(const SimModel& m, SimState& s, double dt_s);      // sport_mode.cpp
void base_update(const SimModel& m, SimState& s, double dt_s);       // base_motion.cpp
void gait_update(const SimModel& m, SimState& s, double dt_s);       // gait.cpp
void contact_update(const SimModel& m, SimState& s, double dt_s);    // contact.cpp
void attitude_update(const SimModel& m, SimState& s, double dt_s);   // attitude.cpp
void imu_update(const SimModel& m, SimState& s, double dt_s);        // attitude.cpp
void sensors_update(const SimModel& m, SimState& s, double dt_s);    // sensors.cpp

// Terrain and geometry queries (terrain.cpp).
struct TerrainPoint {
  double height_m;
  int level;                // -1 floor
  double edge_distance_m;   // to the nearest drop edge of this level (large on the floor)
};
TerrainPoint terrain_at(const SimModel& m, Vec2 p);
// Front, left and right ranges from the beams' origin (robot.json ranges.origin_x_m), before noise (ranges.cpp).
std::array<double, 3> cast_ranges(const SimModel& m, const SimState& s);

}  // namespace s2d::sim
