#include "agent/sim_dds/sim_options.hpp"

#include "shared/trace/trial_kind.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "agent/sim/robot_model.hpp"
#include "shared/course/course.hpp"

namespace s2d::sim_dds {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t at = s.find(sep, from);
    parts.push_back(s.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return parts;
    from = at + 1;
  }
}

double parse_ms(const std::string& flag, const std::string& value, const std::string& field,
                const char* what) {
  double ms = 0.0;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), ms);
  if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(ms) ||
      ms < 0)
    throw UsageError(
        fmt::format("{} {}: {} '{}' is not a non-negative number of milliseconds", flag, value, what, field));
  return ms / 1000.0;
}

void require_range(const char* option, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw UsageError(fmt::format("{} {} is outside the allowed range [{}, {}]", option, v, lo, hi));
}

void require_file(const char* option, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw UsageError(fmt::format("{} {}: no such file", option, path));
}

}  // namespace

const char* to_string(SimTopic t) {
  switch (t) {
    case SimTopic::lowstate:
      return "lowstate";
    case SimTopic::sportmodestate:
      return "sportmodestate";
    case SimTopic::range_info:
      return "range_info";
    case SimTopic::truth:
      return "truth";
  }
  return "?";
}

SimTopic parse_topic(const std::string& flag, const std::string& name) {
  for (SimTopic t : {SimTopic::lowstate, SimTopic::sportmodestate, SimTopic::range_info, SimTopic::truth}) {
    if (name == to_string(t)) return t;
  }
  if (name == "rt/lowstate") return SimTopic::lowstate;
  if (name == "rt/sportmodestate") return SimTopic::sportmodestate;
  if (name == "rt/utlidar/range_info") return SimTopic::range_info;
  if (name == "rt/s2d/sim/truth") return SimTopic::truth;
  throw UsageError(
      fmt::format("{}: unknown topic '{}' (use lowstate | sportmodestate | range_info | truth)", flag, name));
}

DropFault parse_drop(const std::string& value) {
  const auto p = split(value, ':');
  if (p.size() != 3) throw UsageError(fmt::format("--drop {}: expected TOPIC:START_MS:DURATION_MS", value));
  return {parse_topic("--drop", p[0]), parse_ms("--drop", value, p[1], "START_MS"),
          parse_ms("--drop", value, p[2], "DURATION_MS")};
}

FreezeFault parse_freeze(const std::string& value) {
  const auto p = split(value, ':');
  if (p.size() != 2) throw UsageError(fmt::format("--freeze {}: expected TOPIC:START_MS", value));
  return {parse_topic("--freeze", p[0]), parse_ms("--freeze", value, p[1], "START_MS")};
}

SimDdsOptions parse_sim_dds_options(int argc, char** argv) {
  SimDdsOptions o;
  o.course_file = default_course_file();
  o.robot_file = sim::default_robot_file();
  std::vector<std::string> drops, freezes;
  std::string nan_ranges_text;
  std::string domain_text = "1", seed_text = "1", course_text = "stair";

  CLI::App app{
      "s2d-sim: the simulated Go2 on DDS (Unitree's topics and sport/videohub services), in real time"};
  app.add_option("--course", course_text, "Course: e2e | line | corridor | stair (default stair)");
  app.add_option("--course-file", o.course_file,
                 "Course description (default: the shipped assets/course.json)");
  app.add_option("--robot", o.robot_file, "Robot description (default: the shipped assets/robot.json)");
  app.add_option("--seed", seed_text, "Trial seed (approach offset, gait phase, slip, noise; default 1)");
  app.add_option("--domain", domain_text, "DDS domain id 0..232 (default 1; a real Go2 uses 0)");
  app.add_option("--time-scale", o.time_scale, "Simulated seconds per wall second, (0, 100] (default 1)");
  app.add_option("--duration-s", o.duration_s,
                 "Exit after this many simulated seconds (default: run until killed)");
  app.add_option("--sportstate-hz", o.sportstate_hz,
                 "rt/sportmodestate rate, 1..500 Hz (default: robot file, 50)");
  app.add_option("--drop", drops,
                 "TOPIC:START_MS:DURATION_MS: stop publishing TOPIC for a while (repeatable)");
  app.add_option("--freeze", freezes, "TOPIC:START_MS: from START_MS re-publish the last sample unchanged");
  app.add_option("--nan-ranges", nan_ranges_text, "START_MS: from then on publish NaN ranges");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    throw HelpRequested{};
  } catch (const CLI::ParseError& e) {
    throw UsageError(fmt::format("{} (see --help)", e.what()));
  }

  if (const auto k = parse_trial_kind(course_text))
    o.course = *k;
  else
    throw UsageError(fmt::format("--course {}: use {}", course_text, fmt::join(kTrialKindNames.names(), " | ")));
  require_file("--course-file", o.course_file);
  require_file("--robot", o.robot_file);
  {
    int d = -1;
    const auto r = std::from_chars(domain_text.data(), domain_text.data() + domain_text.size(), d);
    if (r.ec != std::errc() || r.ptr != domain_text.data() + domain_text.size() || d < 0 || d > 232)
      throw UsageError(fmt::format("--domain {}: use an integer 0..232", domain_text));
    o.domain = d;
  }
  {
    const auto r = std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), o.seed);
    if (seed_text.empty() || r.ec != std::errc() || r.ptr != seed_text.data() + seed_text.size())
      throw UsageError(fmt::format("--seed {}: use a non-negative integer", seed_text));
  }
  if (!(o.time_scale > 0.0) || !std::isfinite(o.time_scale) || o.time_scale > 100.0)
    throw UsageError(fmt::format("--time-scale {} must be > 0 and <= 100", o.time_scale));
  if (!std::isfinite(o.duration_s) || (o.duration_s >= 0 && o.duration_s < 0.002) || o.duration_s > 86400)
    throw UsageError(fmt::format("--duration-s {} must be in [0.002, 86400] (or omitted)", o.duration_s));
  if (o.sportstate_hz != 0.0) require_range("--sportstate-hz", o.sportstate_hz, 1.0, 500.0);
  for (const auto& d : drops) o.drops.push_back(parse_drop(d));
  for (const auto& f : freezes) o.freezes.push_back(parse_freeze(f));
  if (app.count("--nan-ranges") > 0)
    o.nan_ranges_start_s = parse_ms("--nan-ranges", nan_ranges_text, nan_ranges_text, "START_MS");
  return o;
}

}  // namespace s2d::sim_dds
