// `s2d campaign run`: a protocol's trials in the simulator, in parallel, each recorded whole into the
// trial store with its cell and its labels. Worker threads run lockstep trials (pure functions of the
// shared read-only world, the cell's parameters and the seed) and record each through its own
// db::Recorder; the labels go in through one TrialStore connection per worker. With validation cells
// (the ablation), the phase-1 cells run first, the H3 prediction is registered through the store, and
// only then do the validation cells run, so the store can prove the prediction came first.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "console/campaign/campaign_cells.hpp"
#include "db/store/records.hpp"

namespace s2d::campaign {

struct CampaignRunOptions {
  std::string db_path;
  std::string name;         // campaign name; empty: "<preset>-seed<seed>"
  std::string preset;       // recorded with the campaign
  std::uint64_t seed = 1;   // campaign seed: trial seeds and the order derive from it
  int jobs = 1;             // worker threads, 1 .. 64
  int roi_every = 3;        // keep every n-th camera ROI frame in the store (the pipeline sees all)
  std::string course_file;  // empty: the shipped assets
  std::string robot_file;
  std::string base_params_file;
  std::function<void(const std::string&)> progress;  // one line at a time (no newline); may be empty
};

struct CampaignRunResult {
  std::string campaign;
  std::int64_t trials = 0;
  double simulated_s = 0.0;  // trial time simulated, all trials
  // Per cell key: outcome counts of the cell's headline label (trace criterion for stair, else ground truth).
  std::map<std::string, std::map<std::string, std::int64_t>> outcomes;
  std::optional<db::Prediction>
      prediction;  // the registered H3 prediction, if the cells have validation cells
};

inline constexpr int kMaxJobs = 64;

// Throws ConfigError for unusable options or files (bad cell, existing campaign, not a store), and
// std::runtime_error if a trial cannot be run or recorded (the message names the trial).
CampaignRunResult run_campaign(const std::vector<CampaignCell>& cells, const CampaignRunOptions& options);

// The software version recorded with every trial.
const char* software_version();

}  // namespace s2d::campaign
