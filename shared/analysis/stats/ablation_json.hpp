// The ablation result as JSON: the object `s2d stats ablation --json` prints and `s2d report`
// embeds. Keys: cells, fisher_per_rate, pooled, cmh, logistic (README.md documents each).
// Non-finite numbers are written as null. Keys keep the documented order (ordered_json).
#pragma once
#include <nlohmann/json.hpp>

#include "shared/analysis/stats/ablation.hpp"

namespace s2d::stats {

nlohmann::ordered_json ablation_to_json(const AblationResult& r);

}  // namespace s2d::stats
