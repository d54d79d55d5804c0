// The pre-registered out-of-sample check (H3, Sections 4.5 and 6.4). Before the validation cells run,
// the campaign fits the logistic dose-response on the continuous cells already recorded (the
// protocol-clean fit) and on those plus the legacy ~50 Hz batch (the sensitivity fit), and registers
// through the store the predicted overshoot rate at each validation cell with 80% percentile bootstrap
// intervals, the climb-settle bound (<= 10% per cell), and the paper's own printed predictions beside
// them. The report reads the registration back and sets the observed cells against it.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "console/campaign/study.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::campaign {

inline constexpr double kSettleMaxRate = 0.10;  // the registered climb-settle prediction, per cell
inline constexpr double kH3Level = 0.80;        // the pre-specified interval
inline constexpr int kH3Replicates = 2000;

// The registered text. `fit_cells`: continuous cells run so far (matrix and sensitivity), counted by the
// trace criterion; `legacy_cells`: the continuous legacy batch; `validation`: the cells to predict.
nlohmann::json h3_prediction_body(const std::vector<StairCellCount>& fit_cells,
                                  const std::vector<StairCellCount>& legacy_cells,
                                  const std::vector<CampaignCell>& validation, std::uint64_t bootstrap_seed);

// One predicted cell against what it showed.
struct H3CellCheck {
  std::string cell;
  std::string cadence;
  double rate_hz = 0.0;
  double dose_m = 0.0;
  std::int64_t overshoot = 0, n = 0;  // observed by the trace criterion (n = 0: not run yet)
  stats::Interval wilson95;
  // continuous cells: the fits' predictions (absent when the fit did not exist)
  std::optional<double> protocol_clean_p, sensitivity_p;
  std::optional<stats::Interval> protocol_clean_80, sensitivity_80;
  std::optional<double> paper_protocol_clean_p, paper_sensitivity_p;
  // settle cells: the bound
  std::optional<double> max_rate;
};

struct H3Check {
  std::string campaign;
  int seq = 0;
  std::string registered_utc;
  std::string hash;
  bool hash_ok = false;
  bool registered_before = false;
  std::string first_trial_utc;  // empty if none ran
  nlohmann::json body;          // as registered (null if it is not JSON)
  std::vector<H3CellCheck> cells;
};

std::vector<H3Check> h3_checks(const Study& s);

}  // namespace s2d::campaign
