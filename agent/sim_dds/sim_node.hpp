// s2d-sim's run: the simulated Go2 stepping on its own 2 ms clock, paced against the wall clock
// (times --time-scale), publishing Unitree's state topics and serving the sport and videohub
// requests from the sim thread at the sim times, with the fault schedule applied.
#pragma once
#include <atomic>
#include <cstdint>

#include "agent/sim/sim_state.hpp"
#include "agent/sim_dds/sim_options.hpp"
#include "shared/go2/go2_state.hpp"

namespace s2d::sim_dds {

// What was sent, for the exit line and tests.
struct SimRunStats {
  double sim_t_s = 0.0;        // simulated time reached
  double wall_s = 0.0;         // wall time the run took
  std::uint64_t lowstate = 0;  // samples published
  std::uint64_t sportmodestate = 0;
  std::uint64_t range_info = 0;
  std::uint64_t truth = 0;
  std::uint64_t sport_requests = 0;  // taken from rt/api/sport/request
  std::uint64_t sport_rejected = 0;  // unknown api or bad parameter
  std::uint64_t video_requests = 0;
  std::uint64_t late_resyncs = 0;  // times the sim fell > 250 ms behind the wall clock and re-based
};

// The sport service's self-report for SportModeState_ (state machine id, mode, gait, body height).
go2::SportStatus sport_status(const sim::SimState& s);

// Runs until --duration-s of simulated time or until `stop` becomes true.
SimRunStats run_sim_dds(const SimDdsOptions& o, const std::atomic<bool>& stop);

}  // namespace s2d::sim_dds
