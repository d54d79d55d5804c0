#include "console/app/study_actions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "console/figures/figure_data.hpp"
#include "console/figures/study_poller.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

void require_campaign(const AppState& s, const std::optional<std::string>& campaign) {
  if (!campaign) return;
  const db::TrialStore store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
  std::string names;
  for (const auto& c : store.campaigns()) {
    if (c.name == *campaign) return;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw ConfigError(fmt::format("study: campaign '{}' is not in {} (campaigns: {})", *campaign, s.db_path,
                                names.empty() ? "none" : names));
}

}  // namespace

void open_study(AppState& s, const std::optional<std::string>& campaign) {
  if (s.study) {
    set_study_campaign(s, campaign);
    return;
  }
  require_campaign(s, campaign);
  StudyView v;
  v.campaign = campaign;
  v.poller = std::make_shared<figures::StudyPoller>(s.db_path, campaign);
  s.study = std::move(v);
  s.status = fmt::format("study: reading {}{}", s.db_path, campaign ? ", campaign " + *campaign : std::string());
  s.status_error = false;
}

void set_study_campaign(AppState& s, const std::optional<std::string>& campaign) {
  if (!s.study) {
    open_study(s, campaign);
    return;
  }
  if (campaign == s.study->campaign) return;
  require_campaign(s, campaign);
  s.study->campaign = campaign;
  s.study->figures.reset();  // the old campaign's figures must not show under the new name
  s.study->poller->set_campaign(campaign);
}

void set_study_figure(AppState& s, const std::string& name) {
  const auto& names = figures::figure_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : " | ") + n;
    throw ConfigError(fmt::format("study: figure '{}' is not one of {}", name, all));
  }
  if (!s.study) open_study(s);
  s.study->figure = name;
}

void adopt_study(AppState& s) {
  if (!s.study || !s.study->poller) return;
  const figures::StudySnapshot snap = s.study->poller->latest();
  s.study->campaigns = snap.campaigns;
  s.study->trials_in_store = snap.trials_in_store;
  s.study->finished = snap.finished;
  if (snap.generation == s.study->generation) return;
  s.study->generation = snap.generation;
  s.study->error = snap.error;
  if (snap.figures && snap.figures->campaign == s.study->campaign) s.study->figures = snap.figures;
}

void wait_study(AppState& s, double timeout_s) {
  if (!s.study) return;
  if (!s.study->poller->wait_published(timeout_s))
    throw ConfigError(fmt::format("study: no figures from {} after {:g} s", s.db_path, timeout_s));
  adopt_study(s);
}

}  // namespace s2d::console
