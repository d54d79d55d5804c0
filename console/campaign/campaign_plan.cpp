#include "console/campaign/campaign_plan.hpp"

#include <random>
#include <utility>

namespace s2d::campaign {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// Uniform in [0, n) by rejection (std::uniform_int_distribution differs between standard libraries).
std::uint64_t bounded(std::mt19937_64& g, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t v = 0;
  do v = g();
  while (v >= limit);
  return v % n;
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t campaign_seed, const std::string& cell_key, int replicate) {
  const std::uint64_t h =
      splitmix64(splitmix64(campaign_seed ^ fnv1a(cell_key)) + static_cast<std::uint64_t>(replicate));
  return (h & ((std::uint64_t{1} << 48) - 1)) + 1;
}

std::vector<PlannedTrial> plan_phase(const std::vector<CampaignCell>& cells, int phase,
                                     std::uint64_t campaign_seed) {
  std::vector<PlannedTrial> trials;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].phase != phase) continue;
    const std::string key = cells[i].key();
    for (int r = 0; r < cells[i].n; ++r) trials.push_back({i, r, trial_seed(campaign_seed, key, r)});
  }
  std::mt19937_64 g(splitmix64(campaign_seed) ^ static_cast<std::uint64_t>(phase));
  for (std::size_t i = trials.size(); i > 1; --i) std::swap(trials[i - 1], trials[bounded(g, i)]);
  return trials;
}

}  // namespace s2d::campaign
