// The stair-ablation analysis of Section 6.4 / Table 8 from per-cell counts: Wilson intervals per
// cell, per-rate Fisher tests, the pooled Fisher test and the rate-stratified CMH test with the
// Mantel–Haenszel odds ratio, and the logistic dose–response on the continuous cells.
// Used by `s2d stats ablation` and, with counts from the trial store, by `s2d report`.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

enum class Cadence { kContinuous, kSettle };
const char* to_string(Cadence c);  // "continuous" / "settle"

// One cell of the ablation matrix: `overshoot` of `n` trials at a loop rate and climb speed.
struct AblationCell {
  double rate_hz = 0.0;
  double speed_mps = 0.0;
  Cadence cadence = Cadence::kContinuous;
  std::int64_t overshoot = 0;
  std::int64_t n = 0;
  int line = 0;  // line in the CSV it came from (0 when not from a file)

  double dose_m() const { return speed_mps / rate_hz; }  // x = v / f, m per control period
};

// Reads cells from CSV with the header `rate_hz,speed_mps,cadence,overshoot,n` (columns in any
// order, each exactly once; blank lines and lines starting with '#' are skipped). Every value is
// validated: rates and speeds positive and finite, cadence `continuous` or `settle`, counts
// non-negative integers, n > 0, overshoot <= n, no (rate, speed, cadence) twice. Errors throw
// s2d::ConfigError naming the file, line and column.
std::vector<AblationCell> read_ablation_csv(const std::string& path);
// The same on text already read; `name` stands for the file in messages.
std::vector<AblationCell> parse_ablation_csv(const std::string& text, const std::string& name);

struct AblationCellResult {
  AblationCell cell;
  double rate = 0.0;  // overshoot / n
  Interval wilson95;
};

// A rate (at one speed) present in both arms.
struct RateComparison {
  double rate_hz = 0.0;
  double speed_mps = 0.0;
  AblationCell continuous, settle;
  double fisher_p = 0.0;
};

// Pooled and stratified tests over the rates present in both arms at the most common speed.
struct AblationPooled {
  double speed_mps = 0.0;
  std::vector<double> rates_hz;  // the strata
  std::int64_t continuous_k = 0, continuous_n = 0;
  std::int64_t settle_k = 0, settle_n = 0;
  double fisher_p = 0.0;
  CmhResult cmh;  // strata as Table2x2 {continuous k, n - k; settle k, n - k}
};

// The logistic fit on every continuous cell; `error` says why there is none (e.g. separation).
struct AblationLogistic {
  std::optional<LogisticFit> fit;
  std::string error;
  double speed_mps = 0.30;  // where critical_rate_hz is evaluated
  std::int64_t n = 0;       // continuous trials
  int cells = 0;
};

struct AblationResult {
  std::vector<AblationCellResult> cells;        // in input order
  std::vector<RateComparison> fisher_per_rate;  // in order of first appearance
  std::optional<AblationPooled> pooled;         // absent when no rate at that speed has both arms
  double most_common_speed_mps = 0.0;
  AblationLogistic logistic;
};

// The most common speed is the speed of the most cells (ties: more trials, then the lower speed).
// Throws std::invalid_argument on invalid cells (the checks of the CSV reader).
AblationResult analyze_ablation(const std::vector<AblationCell>& cells, double critical_speed_mps = 0.30);

// A readable multi-line table of the whole result.
std::string format_ablation_text(const AblationResult& r);

}  // namespace s2d::stats
