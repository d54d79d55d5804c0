// The report as JSON (`s2d report --json`) and as text. JSON keys: store, ablation (the keys of
// `s2d stats ablation --json` plus `truth`), pitch_only, sensitivity, stair, h3, kappa, agreement,
// corridor, e2e, line; README.md documents each. Numbers that do not exist are null.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "console/report/report.hpp"

namespace s2d::campaign {

nlohmann::ordered_json report_to_json(const Report& r);
std::string format_report_text(const Report& r);

}  // namespace s2d::campaign
