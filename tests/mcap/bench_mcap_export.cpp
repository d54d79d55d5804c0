// MCAP export speed and size: a synthetic 10-minute trial at 500 Hz (300k telemetry and 300k truth
// rows with varying values, an event a second, a 5 Hz ROI frame of 8 kB incompressible bytes),
// recorded once through the Recorder into a store under the build tree (or S2D_BENCH_DIR), then
// exported to MCAP per iteration. Counters: file size, messages, chunks and write rate.
// usage: build/tests/mcap/bench_mcap_export [--benchmark_filter=...]; S2D_BENCH_TRIAL_S sets the length.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "db/interchange/export.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::db {
namespace {

std::string bench_dir() {
  const char* d = std::getenv("S2D_BENCH_DIR");
  const std::string dir = d ? d : std::string(S2D_BINARY_DIR) + "/tests/mcap/bench";
  std::filesystem::create_directories(dir);
  return dir;
}

double trial_s() {
  const char* e = std::getenv("S2D_BENCH_TRIAL_S");
  return e ? std::atof(e) : 600.0;
}

// Records the synthetic trial once per process; returns the store's path.
const std::string& synthetic_store() {
  static const std::string path = [] {
    const std::string f = bench_dir() + "/synthetic-500hz.sqlite";
    std::filesystem::remove(f);
    std::filesystem::remove(f + "-wal");
    std::filesystem::remove(f + "-shm");
    TrialSpec spec;
    spec.kind = "stair";
    spec.seed = 1;
    spec.software_version = "bench";
    spec.course_name = "synthetic";
    const int n = static_cast<int>(trial_s() * 500.0);
    RecorderOptions ro;
    ro.telemetry_capacity = ro.truth_capacity = static_cast<std::size_t>(n) + 1;
    ro.event_capacity = static_cast<std::size_t>(n / 500) + 1;
    ro.frame_capacity = static_cast<std::size_t>(n / 100) + 1;
    Recorder rec(f, spec, ro);
    std::uint32_t noise = 12345;
    for (int i = 0; i < n; ++i) {
      const double t = i * 0.002;
      TelemetrySample s;
      s.t_s = t;
      s.upper_state = static_cast<UpperState>((i / 50000) % 7);
      s.sub_state = static_cast<std::uint8_t>(i % 5);
      s.imu_pitch_deg = static_cast<float>(-20.0 * std::sin(t));
      s.imu_roll_deg = static_cast<float>(0.5 * std::cos(3 * t));
      s.imu_yaw_deg = static_cast<float>(t * 0.1);
      s.gyro_x_rps = static_cast<float>(0.01 * std::sin(7 * t));
      s.gyro_y_rps = static_cast<float>(0.02 * std::cos(5 * t));
      s.gyro_z_rps = static_cast<float>(0.03 * std::sin(2 * t));
      for (int k = 0; k < 4; ++k) s.foot_force[k] = static_cast<float>(30 + 5 * std::sin(t * (k + 1)));
      s.range_front_m = static_cast<float>(1.5 + std::sin(t / 10));
      s.range_left_m = 0.4f;
      s.range_right_m = 0.45f;
      s.odom_x_m = static_cast<float>(t * 0.3);
      s.odom_y_m = static_cast<float>(std::sin(t / 30));
      s.cmd_vx_mps = 0.3f;
      s.cmd_vyaw_rps = static_cast<float>(0.1 * std::sin(t));
      s.loop_period_s = 0.002f;
      s.line_offset_m = static_cast<float>(0.01 * std::cos(t));
      s.line_slope = static_cast<float>(0.02 * std::sin(t));
      s.line_valid = 1;
      s.stair_min_pitch_deg = -20.f;
      s.stair_margin_deg = static_cast<float>(std::fabs(std::sin(t)) * 20);
      s.stair_peak_events = static_cast<std::uint8_t>(i / 100000);
      rec.record(s);
      rec.record(TruthSample{t,
                             static_cast<float>(t * 0.3),
                             1.5f,
                             0.32f,
                             90.f,
                             s.imu_pitch_deg,
                             0.f,
                             0.3f,
                             {0, 0, 1, 1},
                             0,
                             0,
                             0.f,
                             0,
                             0.67f});
      if (i % 500 == 0) rec.record(TrialEvent{t, EventKind::info, "synthetic event " + std::to_string(i / 500)});
      if (i % 100 == 0) {
        RoiFrame fr{t, 160, 48, "jpeg", std::vector<std::uint8_t>(8192)};
        for (auto& b : fr.data) b = static_cast<std::uint8_t>((noise = noise * 1664525u + 1013904223u) >> 24);
        rec.record(std::move(fr));
      }
    }
    rec.finish();
    return f;
  }();
  return path;
}

void BM_ExportSynthetic500Hz(benchmark::State& state) {
  const auto store = TrialStore::open(synthetic_store(), TrialStore::Access::read_only);
  const std::int64_t id = store.trials().front().id;
  const std::string out = bench_dir() + "/synthetic-500hz.mcap";
  McapExport e;
  for (auto _ : state) e = export_trial_mcap(store, id, out);
  state.counters["file_MB"] = static_cast<double>(e.bytes) / 1e6;
  state.counters["messages"] = static_cast<double>(e.messages);
  state.counters["chunks"] = static_cast<double>(e.chunks);
  state.counters["store_MB"] = static_cast<double>(std::filesystem::file_size(synthetic_store())) / 1e6;
  state.SetBytesProcessed(static_cast<std::int64_t>(e.bytes) * state.iterations());
}
BENCHMARK(BM_ExportSynthetic500Hz)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace s2d::db

BENCHMARK_MAIN();
