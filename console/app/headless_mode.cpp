// --headless: the same frame as the window, into an offscreen framebuffer (EGL surfaceless), then
// PNG files. A script runs on simulated time: frame k is at k/60 s, so a run is repeatable; on a DDS
// domain it runs on the wall clock (the agent's trials do).
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/run_modes.hpp"
#include "console/app/study_actions.hpp"

namespace s2d::console {

namespace {
constexpr double kFrameDt_s = 1.0 / 60.0;
constexpr int kSettleFrames = 3;  // ImGui sizes windows and tables over its first frames
constexpr int kMaxFrames = 60 * 60 * 10;  // a script longer than 10 simulated minutes is refused
}  // namespace

int run_headless(AppState& s, const ConsoleOptions& o, std::optional<ScriptRunner> script) {
  HeadlessRenderer r(o.width, o.height);
  const auto shot = [&](const std::string& path) {
    wait_loaded(s);
    for (int i = 0; i < kSettleFrames; ++i) r.frame(s, kFrameDt_s);
    if (s.study) {  // a study panel opened its view in those frames: wait for its figures
      wait_study(s);
      for (int i = 0; i < kSettleFrames; ++i) r.frame(s, kFrameDt_s);
    }
    write_png(r.pixels(), path);
    std::cout << "s2d-console: wrote " << path << "\n";
  };
  if (!script) {
    shot(o.screenshot);
    return 0;
  }
  if (on_domain(s)) {
    // On a domain the trials run on the agent's clock: the script runs on the wall clock, as in a
    // window, drawing ~30 frames/s so the live plots are drawn as they would be.
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    while (!s.quit && !script->done()) {
      const auto frame_start = Clock::now();
      script->run_due(s, std::chrono::duration<double>(frame_start - t0).count(), shot);
      if (s.quit) break;
      r.frame(s, kFrameDt_s);
      std::this_thread::sleep_until(frame_start + std::chrono::milliseconds(33));
    }
  } else {
    for (int frame = 0; !s.quit && !script->done(); ++frame) {
      if (frame > kMaxFrames) throw std::runtime_error("--actions: the script runs past 10 minutes");
      script->run_due(s, frame * kFrameDt_s, shot);
      if (s.quit) break;
      r.frame(s, kFrameDt_s);
    }
  }
  if (!o.screenshot.empty()) shot(o.screenshot);
  return 0;
}

}  // namespace s2d::console
