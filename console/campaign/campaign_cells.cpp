#include "console/campaign/campaign_cells.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"

namespace s2d::campaign {

const char* to_string(CellRole r) {
  switch (r) {
    case CellRole::matrix:
      return "matrix";
    case CellRole::sensitivity:
      return "sensitivity";
    case CellRole::legacy:
      return "legacy";
    case CellRole::corridor:
      return "corridor";
    case CellRole::e2e:
      return "e2e";
    case CellRole::line:
      return "line";
  }
  return "?";
}

std::optional<CellRole> parse_cell_role(const std::string& s) {
  for (CellRole r : {CellRole::matrix, CellRole::sensitivity, CellRole::legacy, CellRole::corridor,
                     CellRole::e2e, CellRole::line})
    if (s == to_string(r)) return r;
  return std::nullopt;
}

std::string CampaignCell::key() const {
  if (kind == TrialKind::stair)
    return fmt::format("stair/{}/{:g}Hz/{:.2f}mps/m{:g}", cadence.value_or("default"), rate_hz.value_or(0.0),
                       speed_mps.value_or(0.0), margin_deg.value_or(0.0));
  std::string k = to_string(kind);
  if (maneuver) k += "/" + *maneuver;
  if (rate_hz) k += fmt::format("/{:g}Hz", *rate_hz);
  return k;
}

double CampaignCell::dose_m() const {
  return (rate_hz && speed_mps) ? *speed_mps / *rate_hz : std::nan("");
}

trial::TrialOptions trial_options(const CampaignCell& c, std::uint64_t seed) {
  trial::TrialOptions o;
  o.kind = c.kind;
  o.seed = seed;
  o.cadence = c.cadence;
  o.rate_hz = c.rate_hz;
  o.speed_mps = c.speed_mps;
  o.margin_deg = c.margin_deg;
  o.maneuver = c.maneuver;
  return o;
}

namespace {

CampaignCell stair(CellRole role, const char* cadence, double rate_hz, double speed_mps, double margin_deg,
                   int n, int phase) {
  CampaignCell c;
  c.kind = TrialKind::stair;
  c.role = role;
  c.cadence = cadence;
  c.rate_hz = rate_hz;
  c.speed_mps = speed_mps;
  c.margin_deg = margin_deg;
  c.n = n;
  c.phase = phase;
  return c;
}

CampaignCell other(TrialKind kind, CellRole role, std::optional<std::string> maneuver, int n) {
  CampaignCell c;
  c.kind = kind;
  c.role = role;
  c.maneuver = std::move(maneuver);
  c.n = n;
  return c;
}

// Table 4 plus the sensitivity conditions of Section 6.4. Phase 2 holds the cells collected after the
// H3 prediction (Section 4.5: "before collecting the 40 Hz and 15 Hz validation cells").
std::vector<CampaignCell> ablation_cells() {
  const double m = kProtocolMarginDeg;
  return {
      stair(CellRole::matrix, "continuous", 40, 0.30, m, 15, 2),
      stair(CellRole::matrix, "continuous", 30, 0.30, m, 15, 1),
      stair(CellRole::matrix, "settle", 30, 0.30, m, 15, 1),
      stair(CellRole::matrix, "continuous", 20, 0.30, m, 15, 1),
      stair(CellRole::matrix, "settle", 20, 0.30, m, 15, 1),
      stair(CellRole::matrix, "continuous", 15, 0.30, m, 15, 2),
      stair(CellRole::matrix, "settle", 15, 0.30, m, 15, 2),
      stair(CellRole::sensitivity, "continuous", 10, 0.35, m, 5, 1),
      stair(CellRole::sensitivity, "settle", 10, 0.35, m, 5, 1),
      stair(CellRole::legacy, "continuous", 50, 0.30, kLegacyMarginDeg, 10, 1),
      stair(CellRole::legacy, "settle", 50, 0.30, kLegacyMarginDeg, 11, 1),
  };
}

std::vector<CampaignCell> corridor_cells() {
  return {other(TrialKind::corridor, CellRole::corridor, "split", 20),
          other(TrialKind::corridor, CellRole::corridor, "inplace", 20)};
}

}  // namespace

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names{"ablation", "corridor", "e2e", "line", "paper"};
  return names;
}

std::vector<CampaignCell> preset_cells(const std::string& preset, std::optional<int> n_per_cell) {
  std::vector<CampaignCell> cells;
  if (preset == "ablation" || preset == "paper") cells = ablation_cells();
  if (preset == "corridor" || preset == "paper") {
    auto c = corridor_cells();
    cells.insert(cells.end(), c.begin(), c.end());
  }
  if (preset == "e2e" || preset == "paper") cells.push_back(other(TrialKind::e2e, CellRole::e2e, std::nullopt, 20));
  if (preset == "line" || preset == "paper") cells.push_back(other(TrialKind::line, CellRole::line, std::nullopt, 10));
  if (cells.empty())
    throw ConfigError(fmt::format("preset '{}' is not one of: ablation, corridor, e2e, line, paper", preset));
  if (n_per_cell) {
    if (*n_per_cell < 1) throw ConfigError(fmt::format("--n-per-cell {} must be at least 1", *n_per_cell));
    for (auto& c : cells) c.n = *n_per_cell;
  }
  return cells;
}

nlohmann::json cell_to_json(const CampaignCell& c) {
  nlohmann::json j;
  j["key"] = c.key();
  j["kind"] = to_string(c.kind);
  j["role"] = to_string(c.role);
  if (c.cadence) j["cadence"] = *c.cadence;
  if (c.rate_hz) j["rate_hz"] = *c.rate_hz;
  if (c.speed_mps) j["speed_mps"] = *c.speed_mps;
  if (c.margin_deg) j["margin_deg"] = *c.margin_deg;
  if (c.maneuver) j["maneuver"] = *c.maneuver;
  j["n"] = c.n;
  j["phase"] = c.phase;
  return j;
}

namespace {

template <class T>
std::optional<T> optional_field(const nlohmann::json& j, const char* name) {
  if (!j.contains(name)) return std::nullopt;
  try {
    return j.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(fmt::format("campaign cell: field '{}' has the wrong type", name));
  }
}

}  // namespace

CampaignCell cell_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw ConfigError("campaign cell: not a JSON object");
  CampaignCell c;
  const std::string kind = optional_field<std::string>(j, "kind").value_or("");
  const auto k = parse_trial_kind(kind);
  if (!k)
    throw ConfigError(fmt::format("campaign cell: kind '{}' is not one of: {}", kind, fmt::join(trial::trial_kinds(), ", ")));
  c.kind = *k;
  const std::string role = optional_field<std::string>(j, "role").value_or("");
  const auto r = parse_cell_role(role);
  if (!r) throw ConfigError(fmt::format("campaign cell: role '{}' is not known", role));
  c.role = *r;
  c.cadence = optional_field<std::string>(j, "cadence");
  c.rate_hz = optional_field<double>(j, "rate_hz");
  c.speed_mps = optional_field<double>(j, "speed_mps");
  c.margin_deg = optional_field<double>(j, "margin_deg");
  c.maneuver = optional_field<std::string>(j, "maneuver");
  c.n = optional_field<int>(j, "n").value_or(0);
  c.phase = optional_field<int>(j, "phase").value_or(1);
  const auto key = optional_field<std::string>(j, "key");
  if (key && *key != c.key())
    throw ConfigError(fmt::format("campaign cell '{}': its fields describe cell '{}'", *key, c.key()));
  return c;
}

}  // namespace s2d::campaign
