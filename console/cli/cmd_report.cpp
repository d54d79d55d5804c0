// `s2d report`: the paper's Tables 5-8 and their tests from a trial store (console/report/README.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>

#include "console/cli/cli_util.hpp"
#include "console/report/report.hpp"
#include "console/report/report_output.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::cli {
namespace {

struct ReportOptions {
  std::string db;
  std::optional<std::string> campaign;
  bool json = false;
};

void run(const ReportOptions& o) {
  require_readable_file("--db", o.db);
  const db::TrialStore store = db::TrialStore::open(o.db, db::TrialStore::Access::read_only);
  const campaign::Report r = campaign::build_report(store, campaign::load_study(store, o.campaign));
  if (o.json)
    std::printf("%s\n", campaign::report_to_json(r).dump(2).c_str());
  else
    std::fputs(campaign::format_report_text(r).c_str(), stdout);
}

const CommandRegistration reg(55, [](CLI::App& app, CommandResult&) {
  auto o = std::make_shared<ReportOptions>();
  auto* c = app.add_subcommand(
      "report", "The paper's Tables 5-8, the H1-H3 tests and label agreement (kappa) from a trial store");
  c->add_option("--db", o->db, "Trial store")->required();
  c->add_option("--campaign", o->campaign, "Only this campaign (default: every campaign in the store)");
  c->add_flag("--json", o->json,
              "Print JSON (store, ablation, pitch_only, sensitivity, stair, h3, kappa, corridor, e2e, line)");
  c->callback([o] { run(*o); });
});

}  // namespace
}  // namespace s2d::cli
