// How long one rendered video frame takes (side + top view from a truth sample, 960 x 360 RGBA), so
// the video plays at real time: a frame must take well under its 1/50-1/30 s period. Each iteration
// asks for the next truth sample's frame, so every one is drawn (no cache hit).
#include <benchmark/benchmark.h>

#include "console/model/rendered_video.hpp"
#include "console_fixture.hpp"

namespace {

void BM_RenderedVideoFrame(benchmark::State& state) {
  static s2d::console::test::ScratchDir dir;
  static const std::string db = dir.file("bench.db");
  static const auto trial = s2d::console::test::record_lockstep_trial(db, "stair", 3, "continuous");
  auto video = s2d::console::open_rendered_video(db, trial.id);
  const double t0 = video->t_begin_s(), dt = video->frame_period_s();
  const auto n = static_cast<std::int64_t>((video->t_end_s() - t0) / dt);
  std::int64_t k = 0;
  for (auto _ : state) {
    const auto f = video->frame_at(t0 + static_cast<double>(k % n) * dt + 1e-9);
    benchmark::DoNotOptimize(f.rgba.data());
    ++k;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderedVideoFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
