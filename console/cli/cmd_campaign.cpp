// `s2d campaign run`: a protocol preset of simulated trials, in parallel, recorded whole into the trial
// store (console/campaign/README.md).
#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "console/campaign/campaign_cells.hpp"
#include "console/campaign/campaign_runner.hpp"
#include "console/cli/cli_util.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::cli {
namespace {

struct CampaignOptions {
  std::string preset;
  std::optional<int> n_per_cell;
  std::optional<int> jobs;  // none: every core
  int roi_every = 3;
  std::string seed = "1";
  std::string db;
  std::string name;
  bool quiet = false;
};

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min<unsigned>(n, campaign::kMaxJobs));
}

void run(const CampaignOptions& o) {
  if (o.n_per_cell && *o.n_per_cell < 1)
    throw UsageError(fmt::format("--n-per-cell {} must be at least 1", *o.n_per_cell));
  if (o.jobs && (*o.jobs < 1 || *o.jobs > campaign::kMaxJobs))
    throw UsageError(
        fmt::format("--jobs {} is outside the allowed range [1, {}]", *o.jobs, campaign::kMaxJobs));
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), seed);
  if (ec != std::errc() || end != o.seed.data() + o.seed.size() || o.seed.empty())
    throw UsageError(fmt::format("--seed {}: not an integer in [0, 2^64 - 1]", o.seed));
  if (o.roi_every < 1 || o.roi_every > 1000)
    throw UsageError(fmt::format("--roi-every {} is outside [1, 1000]", o.roi_every));
  require_writable_target("--db", o.db);
  const auto cells = campaign::preset_cells(o.preset, o.n_per_cell);
  campaign::CampaignRunOptions ro;
  ro.db_path = o.db;
  ro.name = o.name;
  ro.preset = o.preset;
  ro.seed = seed;
  ro.jobs = o.jobs ? *o.jobs : default_jobs();
  ro.roi_every = o.roi_every;
  if (!o.quiet) ro.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = campaign::run_campaign(cells, ro);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("campaign %s: %lld trials recorded into %s in %.1f s with %d jobs (%.0f s simulated)\n",
              r.campaign.c_str(), static_cast<long long>(r.trials), o.db.c_str(), wall_s, ro.jobs,
              r.simulated_s);
  for (const auto& c : cells) {
    std::string counts;
    for (const auto& [outcome, n] : r.outcomes.at(c.key()))
      counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", outcome, n);
    std::printf("  %-36s %s\n", c.key().c_str(), counts.c_str());
  }
  if (r.prediction)
    std::printf("H3 prediction %d registered %s before its %zu cells ran; hash %s\n", r.prediction->seq,
                db::format_utc(r.prediction->registered_utc_ns).c_str(), r.prediction->cells.size(),
                r.prediction->hash.c_str());
}

const CommandRegistration reg(50, [](CLI::App& app, CommandResult&) {
  auto* c = app.add_subcommand("campaign", "Campaigns of simulated trials recorded into the trial store");
  c->require_subcommand(1);
  auto o = std::make_shared<CampaignOptions>();
  auto* r = c->add_subcommand("run", "Run a protocol preset in the simulator and record every trial whole");
  r->add_option("--preset", o->preset, "ablation | corridor | e2e | line | paper")
      ->required()
      ->check(CLI::IsMember(campaign::preset_names()));
  r->add_option("--n-per-cell", o->n_per_cell, "Trials in every cell (overrides the preset's n; >= 1)");
  r->add_option("--jobs", o->jobs, "Worker threads, 1..64 (default: every core)");
  r->add_option("--seed", o->seed,
                "Campaign seed: every trial's seed and the order derive from it (default 1)")
      ->type_name("UINT");
  r->add_option("--db", o->db, "Trial store (created if missing)")->required();
  r->add_option("--roi-every", o->roi_every,
                "Keep every n-th camera ROI frame in the store, 1..1000 (default 3: 5 Hz of the 15 Hz camera; 1 = all)");
  r->add_option("--name", o->name, "Campaign name (default: <preset>-seed<seed>)");
  r->add_flag("--quiet", o->quiet, "No per-trial progress on stderr");
  r->callback([o] { run(*o); });
});

}  // namespace
}  // namespace s2d::cli
