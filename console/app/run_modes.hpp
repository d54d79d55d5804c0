// The ways s2d-console runs: a window (GLFW), one headless frame or script (EGL), the benchmark.
#pragma once
#include <optional>

#include "console/app/app_state.hpp"
#include "console/app/options.hpp"
#include "console/app/script.hpp"

namespace s2d::console {

// Each returns the process exit code.
int run_window(AppState& s, const ConsoleOptions& o, std::optional<ScriptRunner> script);
int run_headless(AppState& s, const ConsoleOptions& o, std::optional<ScriptRunner> script);
int run_bench(const ConsoleOptions& o);
// --blind: the blind coder's console (blind_state.hpp), window or headless.
int run_blind(const ConsoleOptions& o);
int run_bench_live(const ConsoleOptions& o);  // bench_live.cpp

}  // namespace s2d::console
