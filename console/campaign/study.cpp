#include "console/campaign/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"

namespace s2d::campaign {
namespace {

// The cells a campaign's configuration describes (empty for a campaign made by hand).
std::vector<CampaignCell> described_cells(const db::Campaign& c) {
  const auto j = nlohmann::json::parse(c.config_json, nullptr, false);
  std::vector<CampaignCell> out;
  if (j.is_discarded() || !j.is_object() || !j.contains("cells") || !j["cells"].is_array()) return out;
  for (const auto& cell : j["cells"]) {
    try {
      out.push_back(cell_from_json(cell));
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("campaign '{}': {}", c.name, e.what()));
    }
  }
  return out;
}

}  // namespace

Study load_study(const db::TrialStore& store, const std::optional<std::string>& campaign) {
  Study s;
  s.db_path = store.path();
  for (const auto& c : store.campaigns())
    if (!campaign || c.name == *campaign) s.campaigns.push_back(c);
  if (campaign && s.campaigns.empty())
    throw ConfigError(fmt::format("{}: no campaign named '{}'", store.path(), *campaign));
  std::map<std::string, bool> read_campaign;
  for (const auto& c : s.campaigns) {
    read_campaign[c.name] = true;
    for (const auto& cell : described_cells(c)) {
      const std::string key = cell.key();
      if (!s.cells.count(key)) s.cell_order.push_back(key);
      s.cells[key] = cell;
    }
    for (const auto& chk : store.verify_predictions(c.name)) s.predictions.push_back({c.name, chk});
  }
  for (const auto& t : store.trials()) {
    ++s.trials_in_store;
    if (t.campaign.empty() || !read_campaign.count(t.campaign)) {
      ++s.outside_campaigns;
      continue;
    }
    if (t.status != db::TrialStatus::finished) {
      ++s.not_finished;
      continue;
    }
    const auto cell = s.cells.find(t.cell_key);
    if (cell == s.cells.end() || parse_trial_kind(t.kind) != cell->second.kind) {
      ++s.undescribed_cells;
      continue;
    }
    StudyTrial st{t, cell->second, {}};
    for (const auto& l : store.current_labels(t.id)) {
      const std::string rater = l.source == "blind_coder" ? "blind_coder:" + l.coder : l.source;
      st.outcome[rater] = l.outcome;  // current labels come oldest first: the last one per rater wins
    }
    s.trials.push_back(std::move(st));
  }
  return s;
}

std::vector<const StudyTrial*> trials_with_role(const Study& s, CellRole role) {
  std::vector<const StudyTrial*> out;
  for (const auto& t : s.trials)
    if (t.cell.role == role) out.push_back(&t);
  return out;
}

std::vector<StairCellCount> count_stair_cells(const Study& s, const std::string& rater,
                                              const std::vector<CellRole>& roles) {
  std::vector<StairCellCount> out;
  for (const auto& key : s.cell_order) {
    const CampaignCell& cell = s.cells.at(key);
    if (cell.kind != TrialKind::stair || std::find(roles.begin(), roles.end(), cell.role) == roles.end()) continue;
    StairCellCount c{cell, 0, 0, 0, {}};
    bool any = false;
    for (const auto& t : s.trials) {
      if (t.info.cell_key != key) continue;
      any = true;
      const auto o = t.outcome.find(rater);
      if (o != t.outcome.end() && (o->second == "overshoot" || o->second == "safe")) {
        ++c.n;
        if (o->second == "overshoot") ++c.overshoot;
      } else {
        ++c.excluded;
      }
      const auto g = t.outcome.find("ground_truth");
      if (g != t.outcome.end()) ++c.truth[g->second];
    }
    if (any) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace s2d::campaign
