// Running the simulator from a command script and writing every sensor channel and the ground
// truth as CSV (`s2d sim`), so its behaviour can be checked and plotted without the agent.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "agent/sim/command_script.hpp"
#include "agent/sim/sim.hpp"

namespace s2d::sim {

struct ScriptRun {
  double rate_hz = 100.0;     // trace rows per second
  double duration_s = 0.0;    // total simulated time
  double resend_hz = 10.0;    // a held move row is re-sent at this rate (0: once, at its time)
  std::uint64_t seed = 0;
};

// One trace row: time, the sensors as the robot reports them, the ground truth.
struct TraceRow {
  RobotSensors sensors;
  TruthSample truth;
  SportMode mode;
  bool stepping;
};

std::vector<TraceRow> run_script(const SimModel& m, const std::vector<ScriptRow>& script, const ScriptRun& run,
                                 std::vector<TrialEvent>* events = nullptr);
void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& rows);
const char* to_string(SportMode mode);

}  // namespace s2d::sim
