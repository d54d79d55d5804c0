#include "console/dds/trial_request.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"

namespace s2d::console {

std::string start_config_json(const TrialRequest& r) {
  nlohmann::json j;
  j["kind"] = to_string(r.kind);
  j["seed"] = r.seed;
  if (r.cadence) j["cadence"] = *r.cadence;
  if (r.rate_hz) j["rate_hz"] = *r.rate_hz;
  if (r.speed_mps) j["speed_mps"] = *r.speed_mps;
  if (r.margin_deg) j["margin_deg"] = *r.margin_deg;
  if (r.maneuver) j["maneuver"] = *r.maneuver;
  if (!r.settings.empty()) j["set"] = r.settings;
  if (r.max_duration_s) j["max_duration_s"] = *r.max_duration_s;
  return j.dump();
}

std::vector<std::string> settings_from_params_file(const std::string& path) {
  const nlohmann::json j = load_json_file(path);
  if (!j.is_object())
    throw ConfigError(fmt::format("{}: a parameter file is one JSON object of sections", path));
  std::vector<std::string> out;
  for (const auto& [section, body] : j.items()) {
    if (!section.empty() && section[0] == '_') continue;
    if (!body.is_object())
      throw ConfigError(fmt::format("{}: {}: a section is an object of key: value", path, section));
    for (const auto& [key, value] : body.items()) {
      if (!key.empty() && key[0] == '_') continue;
      if (value.is_object() || value.is_array())
        throw ConfigError(
            fmt::format("{}: {}.{}: a parameter is a number, a boolean or a string", path, section, key));
      out.push_back(fmt::format("{}.{}={}", section, key, value.dump()));
    }
  }
  return out;
}

}  // namespace s2d::console
