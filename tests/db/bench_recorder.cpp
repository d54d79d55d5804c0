// Recorder benchmarks (Google Benchmark; not a ctest test).
//   bench_recorder --benchmark_filter=Sustained   rows/s of TelemetrySample through the recorder
//   bench_recorder --benchmark_filter=Direct      the same rows inserted on the calling thread
//   bench_recorder --benchmark_filter=500Hz       writer-thread CPU for 500 Hz telemetry, in % of a core
// Store settings are the recorder's own (WAL, synchronous=NORMAL, prepared statements, batched
// transactions), i.e. rosbag2's "resilient" preset. S2D_BENCH_DIR picks the directory (default: the
// build tree); S2D_BENCH_500HZ_S the duration of the 500 Hz run (default 20 s).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "db/recording/recorder.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/trial_store.hpp"

namespace {

using namespace s2d;

std::string bench_file(const std::string& name) {
  const char* dir = std::getenv("S2D_BENCH_DIR");
  std::string d = dir ? dir : std::string(S2D_BINARY_DIR) + "/tests/db/bench";
  std::filesystem::create_directories(d);
  const std::string f = d + "/" + name;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(f + suffix);
  return f;
}

TelemetrySample sample(int i) {
  TelemetrySample s;
  const float x = static_cast<float>(i);
  s.t_s = i * 0.002;
  s.upper_state = UpperState::STAIR_TRAVERSAL;
  s.imu_pitch_deg = 20.0f * std::sin(x * 0.01f);
  s.imu_roll_deg = 0.3f * std::cos(x * 0.02f);
  s.imu_yaw_deg = 90.0f + 1e-3f * x;
  s.gyro_x_rps = 0.01f * x;
  s.gyro_y_rps = -0.02f * x;
  for (int f = 0; f < 4; ++f) s.foot_force[f] = 30.0f + std::sin(x + static_cast<float>(f));
  s.range_front_m = 0.5f + 1e-4f * x;
  s.odom_x_m = 6e-4f * x;
  s.cmd_vx_mps = 0.3f;
  s.loop_period_s = 0.002f;
  s.stair_min_pitch_deg = -25.0f;
  s.stair_margin_deg = 3.0f * std::sin(x * 0.003f);
  return s;
}

db::TrialSpec spec() {
  db::TrialSpec s;
  s.kind = "stair";
  s.software_version = "bench";
  s.course_name = "bench";
  return s;
}

void BM_RecorderSustained(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  double cpu_s = 0;
  std::int64_t rows = 0, dropped = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::string f = bench_file("sustained.db");
    db::RecorderOptions opt;
    opt.telemetry_capacity = static_cast<std::size_t>(n);  // measure the writer, not the drop policy
    auto rec = std::make_unique<db::Recorder>(f, spec(), opt);
    std::vector<TelemetrySample> samples(static_cast<std::size_t>(n));  // generated outside the timing
    for (int i = 0; i < n; ++i) samples[static_cast<std::size_t>(i)] = sample(i);
    state.ResumeTiming();
    for (const auto& s : samples) rec->record(s);
    auto p = rec->finish();
    state.PauseTiming();
    cpu_s += p.writer_cpu_s;
    rows += p.committed.telemetry;
    dropped += p.dropped.telemetry;
    rec.reset();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(rows);
  state.counters["dropped"] = static_cast<double>(dropped);
  state.counters["writer_cpu_ns_per_row"] = cpu_s * 1e9 / static_cast<double>(rows);
}
BENCHMARK(BM_RecorderSustained)->Arg(500'000)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DirectInsert(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  const std::string f = bench_file("direct.db");
  auto store = db::TrialStore::open(f, db::TrialStore::Access::create);
  const auto& c = store.impl().conn;
  std::int64_t trial = 0;
  {
    db::sql::Transaction tx(c);
    trial = db::rows::insert_trial(c, spec(), 0, nullptr);
    tx.commit();
  }
  auto ins = db::rows::telemetry_insert(c);
  std::vector<TelemetrySample> rows(static_cast<std::size_t>(batch));
  int i = 0;
  for (auto _ : state) {
    for (auto& r : rows) r = sample(i++);
    db::sql::Transaction tx(c);
    ins.insert_all(trial, rows);  // the recorder's path: 64 rows per statement
    tx.commit();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * batch);
}
BENCHMARK(BM_DirectInsert)->Arg(4096)->Arg(1000)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Telemetry500Hz(benchmark::State& state) {
  const char* env = std::getenv("S2D_BENCH_500HZ_S");
  const double duration_s = env ? std::atof(env) : 20.0;
  const bool with_truth = state.range(0) != 0;
  for (auto _ : state) {
    const std::string f = bench_file("rate500.db");
    db::Recorder rec(f, spec());
    const auto start = std::chrono::steady_clock::now();
    const int n = static_cast<int>(duration_s * 500.0);
    // The first second includes creating the store (schema migrations); the steady-state cost is
    // measured from there to the end.
    db::RecorderProgress warm;
    std::chrono::steady_clock::time_point warm_at;
    for (int i = 0; i < n; ++i) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(2000LL * i));
      if (i == 500) {
        warm = rec.progress();
        warm_at = std::chrono::steady_clock::now();
      }
      rec.record(sample(i));
      if (with_truth)
        rec.record(TruthSample{i * 0.002, 1, 2, 0.3f, 90, 5, 0, 0.3f, {0, 0, 1, 1}, 0, 0, 0, 0, 0.05f});
    }
    auto p = rec.finish();
    const auto end = std::chrono::steady_clock::now();
    const double wall_s = std::chrono::duration<double>(end - start).count();
    const double steady_s = std::chrono::duration<double>(end - warm_at).count();
    state.counters["wall_s"] = wall_s;
    state.counters["rows"] = static_cast<double>(p.committed.telemetry + p.committed.truth);
    state.counters["commits"] = static_cast<double>(p.commits);
    state.counters["writer_cpu_s"] = p.writer_cpu_s;
    state.counters["cpu_percent_of_core"] = 100.0 * p.writer_cpu_s / wall_s;
    state.counters["steady_cpu_percent"] = 100.0 * (p.writer_cpu_s - warm.writer_cpu_s) / steady_s;
    state.counters["dropped"] = static_cast<double>(p.dropped.telemetry + p.dropped.truth);
  }
}
BENCHMARK(BM_Telemetry500Hz)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
