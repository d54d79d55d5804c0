// The order and seeds of a campaign's trials. Seeds derive from the campaign seed, the cell key and
// the replicate number only, so a trial's seed (and, the simulation being deterministic, its outcome)
// does not depend on the other cells, on the order or on the number of worker threads. The order is a
// seeded shuffle across all cells of a phase, as a randomized protocol runs them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "console/campaign/campaign_cells.hpp"

namespace s2d::campaign {

struct PlannedTrial {
  std::size_t cell = 0;    // index into the campaign's cells
  int replicate = 0;       // 0 .. n-1 within the cell
  std::uint64_t seed = 0;  // the trial's simulator seed, 1 .. 2^48
};

// splitmix64 of (campaign seed, FNV-1a of the cell key, replicate), folded into 1 .. 2^48 (so it fits
// the store's signed 64-bit seed and reads well).
std::uint64_t trial_seed(std::uint64_t campaign_seed, const std::string& cell_key, int replicate);

// The trials of one phase (1 or 2), shuffled with a generator seeded from the campaign seed and the
// phase (a portable Fisher-Yates: the same order on every platform).
std::vector<PlannedTrial> plan_phase(const std::vector<CampaignCell>& cells, int phase,
                                     std::uint64_t campaign_seed);

}  // namespace s2d::campaign
