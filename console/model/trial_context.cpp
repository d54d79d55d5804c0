#include "console/model/trial_context.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "agent/trial/trial_options.hpp"
#include "agent/nav/corridor_maneuver.hpp"
#include "agent/nav/stair_traversal.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

// The recorded configuration (s2d run / campaign options_json, or the agent's accepted config) as
// trial options; keys it does not have keep the options' defaults.
trial::TrialOptions options_from_config(const db::TrialInfo& info, std::vector<std::string>& notes) {
  trial::TrialOptions o;
  o.kind = trial::trial_kind(info.kind);  // the store row: ConfigError naming the kinds if unknown
  const auto j = nlohmann::json::parse(info.config_json, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.empty()) {
    notes.push_back("config has no parameters: shipped defaults");
    return o;
  }
  const auto str = [&](const char* k) -> std::optional<std::string> {
    if (j.contains(k) && j[k].is_string()) return j[k].get<std::string>();
    return std::nullopt;
  };
  const auto num = [&](const char* k) -> std::optional<double> {
    if (j.contains(k) && j[k].is_number()) return j[k].get<double>();
    return std::nullopt;
  };
  o.cadence = str("cadence");
  o.rate_hz = num("rate_hz");
  if (!o.rate_hz) o.rate_hz = num("loop_rate_hz");
  o.speed_mps = num("speed_mps");
  o.margin_deg = num("margin_deg");
  o.maneuver = str("maneuver");
  for (const char* key : {"settings", "set"})
    if (j.contains(key) && j[key].is_array())
      for (const auto& s : j[key])
        if (s.is_string()) o.settings.push_back(s.get<std::string>());
  if (j.contains("param_files") && j["param_files"].is_array())
    for (const auto& s : j["param_files"])
      if (s.is_string()) o.param_files.push_back(s.get<std::string>());
  if (auto b = str("base_params_file"); b && !b->empty()) o.base_params_file = *b;
  if (auto c = str("course_file"); c && !c->empty()) o.course_file = *c;
  return o;
}

std::optional<double> half_width(const Course& c) {
  // the narrowest gap between two parallel, overlapping walls
  std::optional<double> best;
  for (std::size_t i = 0; i < c.walls.size(); ++i)
    for (std::size_t k = i + 1; k < c.walls.size(); ++k) {
      const Wall& a = c.walls[i];
      const Wall& b = c.walls[k];
      const Vec2 da = a.to_m - a.from_m, db = b.to_m - b.from_m;
      if (norm(da) < 1e-9 || norm(db) < 1e-9 || std::fabs(cross(da, db)) > 1e-6 * norm(da) * norm(db)) continue;
      const Vec2 u = (1.0 / norm(da)) * da;
      const double gap = std::fabs(cross(u, b.from_m - a.from_m)) - (a.thickness_m + b.thickness_m) / 2;
      const double a0 = 0, a1 = norm(da), b0 = dot(b.from_m - a.from_m, u), b1 = dot(b.to_m - a.from_m, u);
      if (std::max(b0, b1) <= a0 || std::min(b0, b1) >= a1 || gap <= 0) continue;
      if (!best || gap < *best) best = gap;
    }
  if (best) return *best / 2;
  return std::nullopt;
}

}  // namespace

TrialContext trial_context(const db::TrialInfo& info) {
  TrialContext c;
  trial::TrialOptions o = options_from_config(info, c.notes);
  nav::NavParams p;
  try {
    p = trial::resolve_params(o);
  } catch (const std::exception& e) {
    c.notes.push_back(fmt::format("trial parameters unreadable ({}): shipped defaults", e.what()));
    trial::TrialOptions d;
    d.kind = o.kind;
    p = trial::resolve_params(d);
  }
  c.cadence = p.stair.cadence == nav::Cadence::settle ? "settle" : "continuous";
  c.rate_hz = p.loop.rate_hz;
  c.pitch_deep_deg = p.stair.pitch_deep_deg;
  c.recovery_margin_deg = p.stair.recovery_margin_deg;
  c.contact_threshold = p.stair.contact_threshold;
  const StairCriterion crit;  // Section 5.4's criterion, declared once in shared/analysis/labels
  c.nose_down_deg = crit.nose_down_deg;
  c.dwell_s = crit.dwell_s;
  c.corridor_threshold_m = p.obstacle.corridor_threshold_m;
  c.footprint_length_m = p.avoidance.footprint_length_m;
  c.footprint_width_m = p.avoidance.footprint_width_m;
  c.line_pipeline = std::make_shared<const LinePipelineParams>(p.line_pipeline);
  const std::string course_file = o.course_file.empty() ? default_course_file() : o.course_file;
  try {
    const std::string name = info.course_name.empty() ? info.kind : info.course_name;
    c.course = load_course(course_file, name);
    c.corridor_half_width_m = half_width(*c.course);
  } catch (const std::exception& e) {
    c.notes.push_back(fmt::format("no course map: {}", e.what()));
  }
  return c;
}

const std::vector<std::string>& upper_state_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int i = 0; i <= static_cast<int>(UpperState::EXIT); ++i) v.push_back(to_string(static_cast<UpperState>(i)));
    return v;
  }();
  return names;
}

const std::vector<std::string>& stair_phase_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int i = 0; i <= static_cast<int>(StairPhase::EXIT); ++i) v.push_back(nav::to_string(static_cast<StairPhase>(i)));
    return v;
  }();
  return names;
}

const std::vector<std::string>& corridor_phase_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (int i = 0; i <= static_cast<int>(CorridorPhase::FAILED); ++i)
      v.push_back(nav::to_string(static_cast<CorridorPhase>(i)));
    return v;
  }();
  return names;
}

}  // namespace s2d::console
