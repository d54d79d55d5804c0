// s2d-console's command line, validated (every value named in its error).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace s2d::console {

struct ConsoleOptions {
  std::string db;                   // --db FILE (created if missing)
  bool headless = false;            // --headless: EGL surfaceless, no display
  std::string screenshot;           // --screenshot OUT.png (headless)
  int width = 1600, height = 900;   // --size WxH
  std::optional<std::int64_t> trial;  // --trial ID
  std::optional<double> at_s;       // --at T_S: cursor A
  std::string layout;               // --layout NAME
  std::string actions;              // --actions FILE
  std::string layout_dir;           // --layout-dir DIR (default assets/layouts)
  bool blind = false;               // --blind: blind coding (needs --coder)
  std::string coder;                // --coder NAME: the blind coder, seeds the order
  std::string campaign;             // --campaign C: blind-code only this campaign's trials
  std::string operator_name;        // --operator NAME: coder of operator labels (default: the login user)
  std::optional<int> domain;        // --domain N: join the agents' DDS domain (0..232)
  std::string iface;                // --iface IF: the network interface for DDS ("" = default)
  std::string console_id;           // --console-id ID ("" = s2d-console-HOST-PID)
  bool bench_live = false;          // --bench-live: live link figures (DDS, 500 Hz + 30 Hz ROI)
  double bench_live_s = 600.0;      // --bench-live-s: how long, s
  bool bench = false;               // --bench
  double bench_minutes = 10.0;      // --bench-minutes
  double bench_rate_hz = 500.0;     // --bench-rate
};

// Throws UsageError-like std::invalid_argument with "--option: reason"; exits 0 on --help (returns nullopt).
std::optional<ConsoleOptions> parse_options(int argc, char** argv);

// "WxH" -> width, height in [200, 8192]; throws std::invalid_argument naming --size.
void parse_size(const std::string& s, int& w, int& h);

}  // namespace s2d::console
