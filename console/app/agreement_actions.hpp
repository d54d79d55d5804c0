// The agreement view's actions: the same agreement entries `s2d report --json` writes under
// `agreement` (console/report: every pair of label sources that labelled the same trials, per
// campaign, trial kind and question, with Cohen's kappa, its 95% CI and the confusion matrix),
// computed from the store, and opening a trial they disagree on.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "console/app/app_state.hpp"
#include "console/report/report.hpp"

namespace s2d::console {

struct AgreementView {
  std::vector<campaign::Agreement> entries;  // in the report's order
  std::string error;                         // why there are none (no campaign, unreadable store)
};

// Recomputes the view from the store (the agreement panel asks for it when it has none; labelling
// actions drop it so it is recomputed).
void refresh_agreement(AppState& s);
// Opens a trial the sources disagree on (select_trial) and closes nothing else.
void open_disagreement(AppState& s, std::int64_t trial_id);

}  // namespace s2d::console
