// `s2d stats ablation --cells FILE.csv [--json]`: the Table 8 analysis (Section 6.4) from cell
// counts. A malformed file exits 2 with one line naming the file, line and column.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "console/cli/command_registry.hpp"
#include "shared/analysis/stats/ablation.hpp"
#include "shared/analysis/stats/ablation_json.hpp"

namespace s2d::cli {
namespace {

struct StatsAblationOptions {
  std::string cells;
  bool json = false;
};

void run_ablation(const StatsAblationOptions& o) {
  const auto cells = stats::read_ablation_csv(o.cells);  // throws s2d::ConfigError -> exit 2
  const stats::AblationResult r = stats::analyze_ablation(cells);
  if (o.json) {
    std::printf("%s\n", stats::ablation_to_json(r).dump(2).c_str());
  } else {
    std::fputs(stats::format_ablation_text(r).c_str(), stdout);
  }
  if (!r.logistic.fit) std::fprintf(stderr, "s2d: warning: no logistic fit: %s\n", r.logistic.error.c_str());
}

const CommandRegistration kStats(58, [](CLI::App& app, CommandResult&) {
  CLI::App* stats = app.add_subcommand("stats", "The paper's statistics on counts given by hand");
  stats->require_subcommand(1);
  auto opts = std::make_shared<StatsAblationOptions>();
  CLI::App* abl = stats->add_subcommand(
      "ablation",
      "Wilson intervals, Fisher, pooled Fisher, CMH + MH odds ratio and the logistic dose-response "
      "from a cells CSV (rate_hz,speed_mps,cadence,overshoot,n)");
  abl->add_option("--cells", opts->cells, "CSV of cells: rate_hz,speed_mps,cadence,overshoot,n")->required();
  abl->add_flag("--json", opts->json, "Print JSON (keys cells, fisher_per_rate, pooled, cmh, logistic)");
  abl->callback([opts] { run_ablation(*opts); });
});

}  // namespace
}  // namespace s2d::cli
