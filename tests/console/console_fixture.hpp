// Test support: real trials recorded into a real store the way `s2d campaign` records them
// (lockstep runner + Recorder), and a scratch folder per test.
#pragma once
#include <cstdint>
#include <string>

namespace s2d::console::test {

struct RecordedTrial {
  std::int64_t id = 0;
  double duration_s = 0;
  std::size_t telemetry_rows = 0;
};

// Runs one lockstep trial of `kind` (stair: cadence settle|continuous) and records it into `db_path`.
RecordedTrial record_lockstep_trial(const std::string& db_path, const std::string& kind, std::uint64_t seed,
                                    const std::string& cadence = "settle", bool keep_roi = false);

// A fresh folder under the system temp dir, removed by the destructor.
struct ScratchDir {
  ScratchDir();
  ~ScratchDir();
  std::string path;
  std::string file(const std::string& name) const { return path + "/" + name; }
};

}  // namespace s2d::console::test
