// What the report reads from a trial store: the campaigns, their finished trials with the cell each
// belongs to (as the campaign's configuration describes it) and every label source's current outcome,
// and the campaigns' pre-registered predictions with the store's verdict on them.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "console/campaign/campaign_cells.hpp"
#include "db/store/records.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::campaign {

struct StudyTrial {
  db::TrialInfo info;
  CampaignCell cell;
  // Current outcome per rater: the label source, or "blind_coder:NAME" for each blind coder.
  std::map<std::string, std::string> outcome;
};

struct StudyPrediction {
  std::string campaign;
  db::PredictionCheck check;
};

struct Study {
  std::string db_path;
  std::vector<db::Campaign> campaigns;        // those read (all, or the one asked for)
  std::vector<std::string> cell_order;        // cell keys in the order the campaigns list them
  std::map<std::string, CampaignCell> cells;  // by key
  std::vector<StudyTrial> trials;             // finished trials in described cells, by trial id
  std::int64_t trials_in_store = 0;           // every trial in the file
  std::int64_t not_finished = 0;              // in the campaigns read, but aborted / interrupted / running
  std::int64_t outside_campaigns = 0;         // in no campaign read (other campaigns, imports)
  std::int64_t undescribed_cells = 0;         // in a campaign whose configuration does not describe the cell
  std::vector<StudyPrediction> predictions;
};

// Reads the store (read-only). `campaign`: only that campaign (ConfigError if there is none).
Study load_study(const db::TrialStore& store, const std::optional<std::string>& campaign = std::nullopt);

// The trials of one cell role, in trial-id order.
std::vector<const StudyTrial*> trials_with_role(const Study& s, CellRole role);

// Stair trials of a cell counted by one rater: overshoot of the scorable (overshoot | safe) trials.
struct StairCellCount {
  CampaignCell cell;
  std::int64_t overshoot = 0;                 // rater says overshoot
  std::int64_t n = 0;                         // rater says overshoot or safe (the criterion is defined)
  std::int64_t excluded = 0;                  // unscorable or unlabelled by this rater
  std::map<std::string, std::int64_t> truth;  // ground-truth outcome counts over every trial of the cell
};

// One count per cell with any of `roles`, in cell order (cells with no finished trial are left out).
std::vector<StairCellCount> count_stair_cells(const Study& s, const std::string& rater,
                                              const std::vector<CellRole>& roles);

}  // namespace s2d::campaign
