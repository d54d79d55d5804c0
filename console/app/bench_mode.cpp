// --bench: a synthetic long trial (default 10 min at 500 Hz, every telemetry channel) recorded into
// a temporary store with the project's Recorder, then opened and drawn headless at 1600x900 in the
// stair layout: time from opening to every panel showing the whole trial, frames/s while panning,
// and the memory the opened trial holds against its raw sample bytes. Prints what it measured.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/run_modes.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::console {
namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// Resident set size of this process, bytes (from /proc/self/status).
std::size_t rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

// A deterministic, plausible-looking stair-like trace with spikes (so decimation has work to do).
TelemetrySample synth(std::size_t i, double rate_hz) {
  TelemetrySample s;
  const double t = static_cast<double>(i) / rate_hz;
  s.t_s = t;
  const int phase = static_cast<int>(t / 30.0) % 7;
  s.upper_state = static_cast<UpperState>(phase);
  s.sub_state = static_cast<std::uint8_t>(static_cast<int>(t / 4.0) % 7);
  const double h = std::sin(i * 12.9898) * 43758.5453;  // cheap hash noise in [-1, 1]
  const double noise = h - std::floor(h) - 0.5;
  s.imu_pitch_deg = static_cast<float>(-20 * std::sin(t * 0.2) + 2 * noise + (i % 9973 == 0 ? 25 : 0));
  s.imu_roll_deg = static_cast<float>(3 * std::sin(t * 1.3));
  s.imu_yaw_deg = static_cast<float>(t * 2.0);
  s.gyro_x_rps = static_cast<float>(0.2 * noise);
  s.gyro_y_rps = static_cast<float>(0.1 * std::cos(t));
  s.gyro_z_rps = static_cast<float>(0.3 * std::sin(t * 0.5));
  for (int f = 0; f < 4; ++f)
    s.foot_force[static_cast<std::size_t>(f)] = static_cast<float>(30 + 25 * std::sin(t * 9.0 + f * 1.57) + 3 * noise);
  s.range_front_m = static_cast<float>(1.0 + 0.5 * std::sin(t * 0.05));
  s.range_left_m = static_cast<float>(0.3 + 0.05 * std::sin(t * 0.7));
  s.range_right_m = static_cast<float>(0.3 - 0.05 * std::sin(t * 0.7));
  s.odom_x_m = static_cast<float>(0.5 * std::sin(t * 0.01));
  s.odom_y_m = static_cast<float>(-0.5 * std::cos(t * 0.01));
  s.cmd_vx_mps = static_cast<float>(phase == 5 ? 0.3 : 0.5);
  s.cmd_vy_mps = 0;
  s.cmd_vyaw_rps = static_cast<float>(0.2 * std::sin(t));
  s.loop_period_s = static_cast<float>(1.0 / rate_hz * (1 + 0.05 * noise) + (i % 50021 == 0 ? 0.02 : 0));
  s.line_offset_m = static_cast<float>(0.02 * noise);
  s.line_slope = static_cast<float>(0.1 * std::sin(t));
  s.line_valid = static_cast<std::uint8_t>(i % 17 != 0);
  s.stair_min_pitch_deg = static_cast<float>(-20.0);
  s.stair_margin_deg = static_cast<float>(s.imu_pitch_deg + 20.0);
  s.stair_peak_events = static_cast<std::uint8_t>(static_cast<int>(t / 60.0));
  return s;
}

}  // namespace

int run_bench(const ConsoleOptions& o) {
  char tmpl[] = "/tmp/s2d-console-bench-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("--bench: cannot create a temporary folder in /tmp");
  const std::string dir = tmpl;
  const std::string db_path = dir + "/bench.sqlite";
  const auto n = static_cast<std::size_t>(std::llround(o.bench_minutes * 60 * o.bench_rate_hz));
  std::cout << fmt::format("bench: synthetic trial {:g} min at {:g} Hz = {} telemetry rows into {}\n",
                           o.bench_minutes, o.bench_rate_hz, n, db_path);
  {
    const auto t0 = Clock::now();
    db::TrialSpec spec;
    spec.kind = "stair";
    spec.origin = db::TrialOrigin::hardware;
    spec.config_json = R"({"kind":"stair","cadence":"settle","rate_hz":500})";
    spec.course_name = "stair";
    spec.software_version = "bench";
    db::RecorderOptions ro;
    ro.telemetry_capacity = n + 1;
    db::Recorder rec(db_path, spec, ro);
    for (std::size_t i = 0; i < n; ++i) rec.record(synth(i, o.bench_rate_hz));
    for (int k = 0; k < 40; ++k) rec.record(TrialEvent{k * o.bench_minutes * 60 / 40.0, EventKind::info, fmt::format("synthetic {}", k)});
    const auto p = rec.finish(db::TrialStatus::finished, "bench");
    std::cout << fmt::format("bench: recorded {} rows ({} dropped, {} rejected) in {:.0f} ms\n", p.committed.telemetry,
                             p.dropped.telemetry, p.rejected.telemetry, ms(t0, Clock::now()));
  }
  AppState s = open_app(db_path, o.layout_dir);
  set_layout(s, "stair");
  const std::int64_t id = s.trials.front().info.id;
  // memory the opened trial costs the process: RSS before and after opening it, before any
  // renderer exists (llvmpipe's own buffers are not the trial's)
  {
    const std::size_t rss0 = rss_bytes();
    select_trial(s, id);
    wait_loaded(s);
    const std::size_t rss1 = rss_bytes();
    const TrialData& d = s.source->data();
    const std::size_t raw = d.telemetry.raw_bytes(d.telemetry.ready());
    std::cout << fmt::format(
        "bench: memory: raw sample bytes {:.1f} MB ({} rows x {} B); the columns hold {:.1f} MB ({:.2f}x raw); "
        "opening the trial grew the process RSS by {:.1f} MB ({:.2f}x raw)\n",
        raw / 1e6, d.telemetry.ready(), raw / std::max<std::size_t>(1, d.telemetry.ready()),
        d.telemetry.bytes_allocated() / 1e6, static_cast<double>(d.telemetry.bytes_allocated()) / raw,
        (static_cast<double>(rss1) - rss0) / 1e6, (static_cast<double>(rss1) - rss0) / raw);
    s.source.reset();
  }
  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);  // the empty console, so fonts and buffers exist
  r.finish();
  {  // baseline: the console with no trial open
    const auto t0 = Clock::now();
    for (int i = 0; i < 120; ++i) r.frame(s);
    r.finish();
    const double total = ms(t0, Clock::now());
    std::cout << fmt::format("bench: baseline, no trial open: {:.1f} frames/s ({:.2f} ms/frame, {} vertices)\n",
                             120 / total * 1000, total / 120, r.last_vertices());
  }

  // open -> every panel shows the whole trial (the console keeps drawing while it loads)
  const auto t_open = Clock::now();
  select_trial(s, id);
  const double select_ms = ms(t_open, Clock::now());  // the UI thread's part: trial row, labels, parameters, course
  int load_frames = 0;
  double first_rows_ms = -1;
  auto next_frame = Clock::now();
  while (!s.source->complete()) {  // paced like the window (frame_period_s), so the loader gets its share
    r.frame(s);
    r.finish();
    ++load_frames;
    if (first_rows_ms < 0 && s.source->data().telemetry.ready() > 0) first_rows_ms = ms(t_open, Clock::now());
    next_frame += std::chrono::microseconds(static_cast<long>(frame_period_s(s) * 1e6));
    while (!s.source->complete() && Clock::now() < next_frame) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  r.frame(s);  // the first frame that draws all of it (on_frame fitted the view)
  r.finish();
  const auto t_shown = Clock::now();
  const TrialData& d = s.source->data();
  std::cout << fmt::format(
      "bench: open -> whole trial in every panel: {:.0f} ms (telemetry read {:.0f} ms, all streams {:.0f} ms; "
      "{} frames drawn while loading, the first rows on screen after {:.0f} ms; select_trial returned after {:.0f} ms)\n",
      ms(t_open, t_shown), d.telemetry_ms, d.complete_ms, load_frames, first_rows_ms, select_ms);
  std::cout << fmt::format("bench: {} of {} rows shown, view {:.1f}..{:.1f} s\n", d.telemetry.ready(), n, s.view.min,
                           s.view.max);
  {  // the store's own read of every row, for comparison (what the row-per-sample schema costs)
    const auto t_o = Clock::now();
    const auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_only);
    std::cout << fmt::format("bench: TrialStore::open(read_only): {:.1f} ms\n", ms(t_o, Clock::now()));
    const auto t0 = Clock::now();
    const auto rows = store.telemetry(id);
    std::cout << fmt::format("bench: TrialStore::telemetry() alone: {} rows in {:.0f} ms ({:.0f}k rows/s)\n", rows.size(),
                             ms(t0, Clock::now()), rows.size() / ms(t0, Clock::now()));
  }

  // panning: the whole trial in view (every sample decimated each frame), then a 60 s window
  for (const double span_s : {s.view.span(), 60.0}) {
    zoom(s, d.t_first(), d.t_first() + span_s);
    constexpr int kFrames = 240;
    const double step = span_s / 120;
    for (int i = 0; i < 5; ++i) r.frame(s);
    r.finish();
    const auto t0 = Clock::now();
    double build = 0, submit = 0;
    std::size_t vertices = 0;
    for (int i = 0; i < kFrames; ++i) {
      pan(s, i < kFrames / 2 ? step : -step);
      set_cursor(s, s.view.min + 0.5 * s.view.span());
      r.frame(s);
      build += r.last_build_ms(), submit += r.last_submit_ms(), vertices += r.last_vertices();
    }
    r.finish();
    const double total = ms(t0, Clock::now());
    std::cout << fmt::format("bench:   per frame: build {:.2f} ms, GL submit {:.2f} ms, {} vertices; the rest is the "
                             "rasterizer finishing\n",
                             build / kFrames, submit / kFrames, vertices / kFrames);
    std::cout << fmt::format("bench: panning with {:.0f} s in view: {} frames in {:.0f} ms = {:.1f} frames/s ({:.2f} ms/frame)\n",
                             span_s, kFrames, total, kFrames / total * 1000, total / kFrames);
  }
  write_png(r.pixels(), dir + "/bench-last-frame.png");
  std::cout << "bench: last frame " << dir << "/bench-last-frame.png\n";
  s.source.reset();
  std::filesystem::remove(db_path);
  return 0;
}

}  // namespace s2d::console
