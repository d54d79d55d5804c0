#include "console/app/agreement_actions.hpp"

#include <fmt/format.h>

#include "console/app/actions.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::console {

void refresh_agreement(AppState& s) {
  auto v = std::make_shared<AgreementView>();
  try {
    const auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
    v->entries = campaign::store_agreement(store, std::nullopt);
    if (v->entries.empty())
      v->error = "no two label sources labelled the same finished campaign trials yet";
  } catch (const std::exception& e) {
    v->error = e.what();
  }
  s.labelling.agreement = std::move(v);
}

void open_disagreement(AppState& s, std::int64_t trial_id) { select_trial(s, trial_id); }

}  // namespace s2d::console
