#include "console/app/options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "console/app/label_actions.hpp"
#include "console/app/layout.hpp"

namespace s2d::console {

void parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  const auto bad = [&] { return std::invalid_argument(fmt::format("--size: '{}' is not WxH (e.g. 1600x900)", s)); };
  if (x == std::string::npos) throw bad();
  const auto num = [&](std::string_view v, int& out) {
    const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || p != v.data() + v.size()) throw bad();
  };
  num(std::string_view(s).substr(0, x), w);
  num(std::string_view(s).substr(x + 1), h);
  if (w < 200 || h < 200 || w > 8192 || h > 8192)
    throw std::invalid_argument(fmt::format("--size: {}x{} is outside 200x200 .. 8192x8192", w, h));
}

std::optional<ConsoleOptions> parse_options(int argc, char** argv) {
  ConsoleOptions o;
  CLI::App app{"s2d-console: the operator console (recorded trials; headless screenshots; scripted actions)"};
  std::string size, at;
  std::int64_t trial = -1;
  app.add_option("--db", o.db, "Trial store (SQLite file, created if missing)");
  app.add_flag("--headless", o.headless, "Render without a display (EGL surfaceless) and exit");
  app.add_option("--screenshot", o.screenshot, "Headless: write the frame to this PNG");
  app.add_option("--size", size, "Frame size WxH (default 1600x900)");
  app.add_option("--trial", trial, "Open this trial");
  app.add_option("--at", at, "Cursor A at this trial time, s");
  app.add_option("--layout", o.layout, "Layout name (default: the trial kind's)");
  app.add_option("--layout-dir", o.layout_dir, "Layout folder (default: assets/layouts)");
  app.add_option("--actions", o.actions, "Run this timed script of UI actions");
  app.add_flag("--blind", o.blind, "Blind coding: the video only, no condition or trace (needs --coder)");
  app.add_option("--coder", o.coder, "Blind coding: your name (labels are saved under it; seeds your order)");
  app.add_option("--campaign", o.campaign, "Blind coding: only this campaign's trials");
  app.add_option("--operator", o.operator_name, "Operator name for labels and annotations (default: $USER)");
  int domain = -1;
  app.add_option("--domain", domain, "Join the agents' DDS domain N (0..232): record, watch, launch, e-stop");
  app.add_option("--iface", o.iface, "Network interface for DDS (with --domain; default: Cyclone's choice)");
  app.add_option("--console-id", o.console_id, "This console's id to the agent (default s2d-console-HOST-PID)");
  app.add_flag("--bench-live", o.bench_live,
               "Benchmark the live link: 500 Hz telemetry + 30 Hz ROI over DDS into the plot buffer");
  app.add_option("--bench-live-s", o.bench_live_s, "Live benchmark duration, s (default 600)");
  app.add_flag("--bench", o.bench, "Benchmark: synthetic trial, open time, panning frame rate, memory");
  app.add_option("--bench-minutes", o.bench_minutes, "Benchmark trial length, minutes (default 10)");
  app.add_option("--bench-rate", o.bench_rate_hz, "Benchmark telemetry rate, Hz (default 500)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what());
  }
  if (!size.empty()) parse_size(size, o.width, o.height);
  if (!at.empty()) {
    double t = 0;
    const auto [p, ec] = std::from_chars(at.data(), at.data() + at.size(), t);
    if (ec != std::errc() || p != at.data() + at.size() || !std::isfinite(t))
      throw std::invalid_argument(fmt::format("--at: '{}' is not a time in seconds", at));
    o.at_s = t;
  }
  if (app.count("--trial")) {
    if (trial < 1) throw std::invalid_argument(fmt::format("--trial: {} is not a trial id (ids start at 1)", trial));
    o.trial = trial;
  }
  if (o.layout_dir.empty()) o.layout_dir = default_layout_dir();
  if (app.count("--domain")) {
    if (domain < 0 || domain > 232)
      throw std::invalid_argument(fmt::format("--domain: {} is outside 0..232 (0 on a real Go2)", domain));
    o.domain = domain;
  }
  if (!o.iface.empty() && !o.domain) throw std::invalid_argument("--iface: needs --domain (the domain to join on it)");
  if (!o.iface.empty()) {
    if (o.iface.size() > 15 || o.iface.find_first_not_of(
                                   "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.:-") != std::string::npos)
      throw std::invalid_argument(fmt::format("--iface: '{}' is not a network interface name", o.iface));
    if (!std::filesystem::exists("/sys/class/net/" + o.iface))
      throw std::invalid_argument(
          fmt::format("--iface: no network interface '{}' on this machine (see `ip link`)", o.iface));
  }
  if (o.console_id.size() > 63)
    throw std::invalid_argument(fmt::format("--console-id: '{}' is longer than 63 characters", o.console_id));
  if (o.bench_live) {
    if (!(o.bench_live_s >= 1 && o.bench_live_s <= 7200))
      throw std::invalid_argument(fmt::format("--bench-live-s: {} is outside [1, 7200]", o.bench_live_s));
    return o;
  }
  if (o.bench) {
    if (!(o.bench_minutes > 0 && o.bench_minutes <= 120))
      throw std::invalid_argument(fmt::format("--bench-minutes: {} is outside (0, 120]", o.bench_minutes));
    if (!(o.bench_rate_hz >= 1 && o.bench_rate_hz <= 2000))
      throw std::invalid_argument(fmt::format("--bench-rate: {} is outside [1, 2000]", o.bench_rate_hz));
    return o;
  }
  if (!o.blind && app.count("--coder")) throw std::invalid_argument("--coder: needs --blind");
  if (!o.blind && app.count("--campaign")) throw std::invalid_argument("--campaign: needs --blind");
  if (o.blind) {
    if (!app.count("--coder")) throw std::invalid_argument("--blind: needs --coder NAME (your labels are saved under it)");
    // These would open a chosen trial or its traces: a blind coder sees trials only in their own order.
    // The live console shows conditions and traces; a blind coder codes recorded trials only.
    for (const char* opt : {"--trial", "--at", "--layout", "--domain", "--operator"})
      if (app.count(opt)) throw std::invalid_argument(fmt::format("{}: not available with --blind", opt));
    if (app.count("--campaign") && o.campaign.empty()) throw std::invalid_argument("--campaign: empty name");
  }
  if (!app.count("--operator")) {
    o.operator_name = login_user_name();
    if (o.operator_name.empty())
      throw std::invalid_argument("--operator: not given and the login user has no name (name the operator)");
  }
  if (o.operator_name.empty() || o.operator_name.find_first_not_of(" \t") == std::string::npos)
    throw std::invalid_argument("--operator: the operator's name must not be empty");
  if (o.db.empty()) throw std::invalid_argument("--db: required (the trial store to open; created if missing)");
  if (!o.screenshot.empty() && !o.headless)
    throw std::invalid_argument("--screenshot: needs --headless (in a window, use an actions file's 'screenshot')");
  if (o.headless && o.screenshot.empty() && o.actions.empty())
    throw std::invalid_argument("--headless: give --screenshot OUT.png or --actions FILE (nothing to do otherwise)");
  if (!o.screenshot.empty() && !o.screenshot.ends_with(".png"))
    throw std::invalid_argument(fmt::format("--screenshot: '{}' must end in .png", o.screenshot));
  if (o.at_s && !o.trial) throw std::invalid_argument("--at: needs --trial (the trial whose time it is)");
  if (!o.actions.empty() && !std::filesystem::is_regular_file(o.actions))
    throw std::invalid_argument(fmt::format("--actions: '{}' is not a readable file", o.actions));
  return o;
}

}  // namespace s2d::console
