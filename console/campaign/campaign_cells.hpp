// The cells of a campaign: one trial condition each (kind, cadence, loop rate, climb speed, margin,
// corridor maneuver), how many trials it gets, what it is for in the paper's analysis, and whether it
// runs before or after the pre-registered H3 prediction. The presets mirror the paper's trial matrix
// (Section 5.3, Table 4) and its sensitivity conditions (Section 6.4).
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/trial/trial_options.hpp"

namespace s2d::campaign {

// What a cell is for in the report.
enum class CellRole {
  matrix,       // Table 8's matched-speed matrix (0.30 m/s, margin 16 deg): pooled and stratified tests
  sensitivity,  // the 0.35 m/s ~10 Hz pair: in Table 8 and the dose-response fit, not in the pooled tests
  legacy,       // the legacy ~50 Hz batch: beside the matrix, only in the sensitivity fit
  corridor,     // Table 7
  e2e,          // Table 5
  line,         // Table 6
};
const char* to_string(CellRole r);
std::optional<CellRole> parse_cell_role(const std::string& s);

struct CampaignCell {
  TrialKind kind = TrialKind::stair;
  CellRole role = CellRole::matrix;
  std::optional<std::string> cadence;   // stair: continuous | settle
  std::optional<double> rate_hz;        // imposed loop rate, Hz (none: the parameter file's rate)
  std::optional<double> speed_mps;      // stair climb speed v, m/s
  std::optional<double> margin_deg;     // stair recovery margin, deg
  std::optional<std::string> maneuver;  // corridor: split | inplace
  int n = 0;                            // trials in the cell
  int phase = 1;                        // 1: before the H3 prediction is registered; 2: the validation cells

  // e.g. "stair/continuous/30Hz/0.30mps/m16", "corridor/split", "e2e".
  std::string key() const;
  // x = v / f, m per control period (stair cells with a rate and a speed).
  double dose_m() const;
};

// The trial options of one trial of the cell (the shipped parameter, course and robot files).
trial::TrialOptions trial_options(const CampaignCell& c, std::uint64_t seed);

// The presets: ablation | corridor | e2e | line | paper. An n override (>= 1) replaces every cell's n.
// Throws ConfigError for an unknown preset name or n < 1.
std::vector<CampaignCell> preset_cells(const std::string& preset,
                                       std::optional<int> n_per_cell = std::nullopt);
const std::vector<std::string>& preset_names();

// The recovery margin of the ablation protocol and of the legacy batch, deg (see README).
inline constexpr double kProtocolMarginDeg = 16.0;
inline constexpr double kLegacyMarginDeg = 12.0;

// As recorded in the campaign's configuration, and read back by the report.
nlohmann::json cell_to_json(const CampaignCell& c);
// Throws ConfigError naming the field.
CampaignCell cell_from_json(const nlohmann::json& j);

}  // namespace s2d::campaign
