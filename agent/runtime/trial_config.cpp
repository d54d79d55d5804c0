#include "agent/runtime/trial_config.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "agent/sim/robot_model.hpp"
#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"

namespace s2d::runtime {

TrialRequest parse_trial_request(const std::string& text, const AgentTrialDefaults& d) {
  const nlohmann::json j = parse_json_text(text, "config_json");
  if (!j.is_object()) throw ConfigError("config_json: expected a JSON object");
  const JsonObject o(j, "config_json", "");
  o.only_keys(
      {"kind", "seed", "cadence", "rate_hz", "speed_mps", "margin_deg", "maneuver", "set", "max_duration_s"});
  TrialRequest r;
  trial::TrialOptions& t = r.options;
  t.kind = trial::trial_kind(o.one_of("kind", trial::trial_kinds()));
  const auto& seed = o.raw("seed");
  if (!seed.is_number_integer() ||
      (seed.is_number_integer() && !seed.is_number_unsigned() && seed.get<std::int64_t>() < 0))
    o.fail("seed", fmt::format("expected an integer >= 0, found {}", seed.dump()));
  t.seed = seed.get<std::uint64_t>();
  if (o.has("cadence")) t.cadence = o.one_of("cadence", {"settle", "continuous"});
  if (o.has("rate_hz"))
    t.rate_hz = o.number("rate_hz", 0.5, 1000.0);
  else if (d.loop_rate_hz)
    t.rate_hz = d.loop_rate_hz;
  if (o.has("speed_mps")) t.speed_mps = o.number("speed_mps", 0.01, 3.8);
  if (o.has("margin_deg")) t.margin_deg = o.number("margin_deg", 0.1, 89.0);
  if (o.has("maneuver")) t.maneuver = o.one_of("maneuver", {"split", "inplace"});
  if (o.has("set")) t.settings = o.strings("set");
  r.max_duration_s =
      o.has("max_duration_s") ? o.number("max_duration_s", 0.1, 600.0) : trial::default_max_duration_s(t.kind);
  t.param_files = d.param_files;
  t.course_file = d.course_file.empty() ? default_course_file() : d.course_file;
  t.robot_file = d.robot_file.empty() ? sim::default_robot_file() : d.robot_file;
  r.params = trial::resolve_params(t);
  r.course = load_course(t.course_file, to_string(t.kind));
  return r;
}

std::string accepted_config_json(const TrialRequest& r, std::uint64_t trial_uid, const std::string& backend) {
  nlohmann::json j = nlohmann::json::parse(trial::options_json(r.options));
  j["trial_uid"] = trial_uid;
  j["backend"] = backend;
  j["loop_rate_hz"] = r.params.loop.rate_hz;
  j["max_duration_s"] = r.max_duration_s;
  return j.dump();
}

}  // namespace s2d::runtime
