// `s2d figures`: the paper's Figures 1, 5, 7, 8, 9 and 10 from a trial store, as PNG files drawn
// headless by the console's renderer, each with its data as CSV beside it (console/figures/README.md).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "console/cli/cli_util.hpp"
#include "console/cli/command_registry.hpp"
#include "console/figures/figure_files.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::cli {
namespace {

constexpr int kMinSide_px = 400, kMaxSide_px = 4096;
constexpr int kMaxGrid = 201;

struct FiguresOptions {
  std::string db, out, size = "1200x800", grid = "41", inplace = "exact";
  std::optional<std::string> campaign;
  bool force = false;
};

int whole(const std::string& option, const std::string& text, int lo, int hi) {
  int v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError(fmt::format("{} must be a whole number, got '{}'", option, text));
  if (v < lo || v > hi) throw UsageError(fmt::format("{} must be between {} and {}, got {}", option, lo, hi, v));
  return v;
}

void run(const FiguresOptions& o, CommandResult& result) {
  require_readable_file("--db", o.db);
  if (o.out.empty()) throw UsageError("--out must name a folder");
  const auto x = o.size.find('x');
  if (x == std::string::npos) throw UsageError(fmt::format("--size must be WIDTHxHEIGHT (e.g. 1200x800), got '{}'", o.size));
  figures::WriteOptions w;
  w.out_dir = o.out;
  w.force = o.force;
  w.width_px = whole("--size width", o.size.substr(0, x), kMinSide_px, kMaxSide_px);
  w.height_px = whole("--size height", o.size.substr(x + 1), kMinSide_px, kMaxSide_px);
  figures::FigureOptions fo;
  fo.campaign = o.campaign;
  fo.grid_length_steps = fo.grid_corridor_steps = whole("--grid", o.grid, 2, kMaxGrid);
  if (o.inplace != "exact" && o.inplace != "disc")
    throw UsageError(fmt::format("--inplace must be 'exact' or 'disc', got '{}'", o.inplace));
  fo.disc_inplace = o.inplace == "disc";

  const auto t0 = std::chrono::steady_clock::now();
  const db::TrialStore store = db::TrialStore::open(o.db, db::TrialStore::Access::read_only);
  const figures::FigureSet set = figures::compute_figures(store, fo);
  const auto t1 = std::chrono::steady_clock::now();
  const auto written = figures::write_figures(set, w);
  const auto t2 = std::chrono::steady_clock::now();
  for (const auto& f : written) {
    std::printf("wrote %s", f.png.c_str());
    for (const auto& c : f.csvs) std::printf(" %s", c.c_str());
    std::printf("\n");
  }
  for (const auto& name : figures::figure_names())
    if (const auto why = set.skipped.find(name); why != set.skipped.end())
      std::printf("skipped %s: %s\n", name.c_str(), why->second.c_str());
  std::printf("%zu figures from %lld trials: data %.2f s, drawing %.2f s\n", written.size(),
              static_cast<long long>(set.trials_read), std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  if (written.empty()) {
    std::fprintf(stderr, "s2d figures: no figure has data in %s\n", o.db.c_str());
    result.exit_code = kExitFailure;
  }
}

const CommandRegistration reg(56, [](CLI::App& app, CommandResult& result) {
  auto o = std::make_shared<FiguresOptions>();
  auto* c = app.add_subcommand("figures",
                               "The paper's Figures 1, 5, 7, 8, 9, 10 from a trial store: PNGs with their data as CSV");
  c->add_option("--db", o->db, "Trial store")->required();
  c->add_option("--out", o->out, "Folder for the PNG and CSV files (created if missing)")->required();
  c->add_option("--campaign", o->campaign, "Only this campaign (default: every campaign in the store)");
  c->add_option("--size", o->size, "Image size WIDTHxHEIGHT in pixels, 400..4096 each (default 1200x800)");
  c->add_option("--grid", o->grid, "Figure 5: grid points per axis, 2..201 (default 41)");
  c->add_option("--inplace", o->inplace,
                "Figure 5: in-place feasibility by the exact sweep (default) or the paper's disc bound (disc)");
  c->add_flag("--force", o->force, "Overwrite existing figure files in --out");
  c->callback([o, &result] { run(*o, result); });
});

}  // namespace
}  // namespace s2d::cli
