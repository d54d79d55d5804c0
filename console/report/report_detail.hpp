// Internal to the report: its parts, one function each.
#pragma once
#include "console/report/report.hpp"

namespace s2d::campaign::detail {

AblationReport ablation_report(const Study& s);
std::vector<Agreement> agreement_report(const db::TrialStore& store, const Study& s);
CorridorReport corridor_report(const db::TrialStore& store, const Study& s);
E2eReport e2e_report(const db::TrialStore& store, const Study& s);
LineReport line_report(const db::TrialStore& store, const Study& s);

}  // namespace s2d::campaign::detail
