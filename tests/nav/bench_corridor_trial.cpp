// The corridor arms' figures over N seeds (Section 6.3), measured rather than tested: per maneuver,
// successes, completed segments, wall-contact trials, corridor time, exit heading error, peak heading
// deviation (mean +- sd over the successes), the smallest lateral range and the deepest penetration;
// also the wall time per trial. The checks on fixed seeds are test_corridor_trial's.
// Run: build/tests/nav/bench_corridor_trial [--seeds N (1..1000, default 20)] [--robot FILE]
//                                           [Google Benchmark flags]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/nav/corridor_run.hpp"

namespace {

struct Config {
  int seeds = 20;
  std::string robot_file;  // empty: the shipped robot.json
};
Config g_cfg;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}
double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0.0;
}

void BM_CorridorArm(benchmark::State& state, const std::string& maneuver) {
  const int n = g_cfg.seeds;
  int ok = 0, contact = 0, completed = 0;
  std::vector<double> time, exit_err, peak;
  double min_lat = 1e9, max_pen = 0;
  std::string fails;
  for (auto _ : state) {
    for (int seed = 1; seed <= n; ++seed) {
      const s2d::test::CorridorRun r = s2d::test::run_corridor(maneuver, seed, g_cfg.robot_file);
      const auto& c = r.summary.corridor;
      contact += c.wall_contact;
      completed += c.completed;
      min_lat = std::min(min_lat, c.min_lateral_range_m);
      max_pen = std::max(max_pen, c.max_penetration_m);
      if (r.summary.success) {
        ++ok;
        time.push_back(c.corridor_time_s);
        exit_err.push_back(c.exit_heading_error_deg);
        peak.push_back(c.peak_heading_deviation_deg);
      } else {
        fails += fmt::format(" {}:{}", seed, r.summary.failure_mode);
      }
    }
  }
  state.counters["trials"] = n;
  state.counters["successes"] = ok;
  state.counters["wall_contact_trials"] = contact;
  state.counters["corridor_time_mean_s"] = mean(time);
  state.counters["exit_heading_error_mean_deg"] = mean(exit_err);
  state.counters["s_per_trial"] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  std::printf("%s\n",
              fmt::format("{}: {}/{} success, {} completed, {} wall contact, fails [{} ]; corridor time "
                          "{:.2f}+-{:.2f} s, exit heading error {:.2f}+-{:.2f} deg, peak deviation "
                          "{:.2f}+-{:.2f} deg, min lateral {:.3f} m, max penetration {:.4f} m",
                          maneuver, ok, n, completed, contact, fails, mean(time), sd(time), mean(exit_err),
                          sd(exit_err), mean(peak), sd(peak), min_lat, max_pen)
                  .c_str());
}

int usage(const std::string& why) {
  std::fprintf(stderr, "bench_corridor_trial: %s (usage: [--seeds N] [--robot FILE] [benchmark flags])\n",
               why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest{argv[0]};
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    if (k != "--seeds" && k != "--robot") {
      rest.push_back(argv[a]);
      continue;
    }
    if (a + 1 >= argc) return usage(k + " needs a value");
    const std::string v = argv[++a];
    if (k == "--seeds") {
      const auto r = std::from_chars(v.data(), v.data() + v.size(), g_cfg.seeds);
      if (r.ec != std::errc() || r.ptr != v.data() + v.size() || g_cfg.seeds < 1 || g_cfg.seeds > 1000)
        return usage(fmt::format("--seeds must be a whole number 1..1000, got '{}'", v));
    } else {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(v, ec)) return usage(fmt::format("--robot {}: no such file", v));
      g_cfg.robot_file = v;
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  for (const std::string maneuver : {"split", "inplace"}) {
    benchmark::RegisterBenchmark(("BM_CorridorArm/" + maneuver).c_str(), BM_CorridorArm, maneuver)
        ->Iterations(1)
        ->UseRealTime()
        ->Unit(benchmark::kSecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
