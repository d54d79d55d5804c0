// `s2d db ...`: the trial store from the command line: check, list, migrate, export (CSV or MCAP),
// export-campaign, backup, import, label, annotate, campaign, predict. Each validates its values and reports
// bad input as one line (UsageError / ConfigError -> exit 2); `check` exits 1 when it finds damage.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "console/cli/cli_util.hpp"
#include "console/cli/command_registry.hpp"
#include "db/interchange/export.hpp"
#include "db/interchange/import.hpp"
#include "db/schema/check.hpp"
#include "db/store/store_error.hpp"
#include "db/store/trial_store.hpp"
#include "db/store/wall_clock.hpp"
#include "shared/core/json_reader.hpp"

namespace s2d::cli {
namespace {

using db::TrialStore;

// Values of every subcommand; one instance lives as long as the CLI::App.
struct DbArgs {
  std::string db;
  std::int64_t trial = 0;
  std::string out, campaign, kind, origin = "hardware", config, software_version, course, start_utc, cell;
  std::string csv, truth, events, labels, annotations, frames;
  std::int64_t seed = 0;
  std::string source, outcome, coder, note;
  double from_s = 0, to_s = 0;
  std::string text, author, json_file, preset, name;
  std::vector<std::string> cells;
  bool json = false;
  std::string format = "csv";
  std::size_t chunk_size = std::size_t{1} << 20;
};

std::string read_json_file(const std::string& path) {
  return load_json_file(path).dump();
}

void add_db_option(CLI::App* c, DbArgs& a) {
  c->add_option("--db", a.db, "trial store file (SQLite)")->required();
}

void add_trial_option(CLI::App* c, DbArgs& a) {
  c->add_option("--trial", a.trial, "trial id (see `s2d db list`)")->required()->check(CLI::PositiveNumber);
}

void print_check(const db::CheckReport& r) {
  for (const auto& p : r.problems) std::printf("%s: problem: %s\n", r.file.c_str(), p.c_str());
  for (const auto& n : r.notes) std::printf("%s: note: %s\n", r.file.c_str(), n.c_str());
  if (r.ok()) std::printf("%s: ok (schema version %d)\n", r.file.c_str(), r.schema_version);
}

std::string counts(const db::StreamCounts& c) {
  return fmt::format("{}/{}/{}/{}", c.telemetry, c.truth, c.events, c.frames);
}

void list_store(const DbArgs& a) {
  auto store = TrialStore::open(a.db, TrialStore::Access::read_write);
  for (auto id : store.marked_interrupted())
    std::printf("trial %lld marked interrupted\n", static_cast<long long>(id));
  for (const auto& c : store.campaigns()) {
    std::printf("campaign %s  preset %s  created %s  trials %zu  predictions %zu\n", c.name.c_str(),
                c.preset.c_str(), db::format_utc(c.created_utc_ns).c_str(),
                store.campaign_members(c.name).size(), store.predictions(c.name).size());
  }
  std::printf("%-5s %-9s %-10s %-11s %-30s %-22s %-14s %s\n", "id", "kind", "origin", "status", "start (UTC)",
              "rows tel/tru/ev/fr", "dropped", "labels  campaign cell");
  for (const auto& t : store.trials()) {
    if (!a.campaign.empty() && t.campaign != a.campaign) continue;
    std::printf("%-5lld %-9s %-10s %-11s %-30s %-22s %-14s %zu  %s %s\n", static_cast<long long>(t.id),
                t.kind.c_str(), db::to_string(t.origin), db::to_string(t.status),
                db::format_utc(t.start_utc_ns).c_str(), counts(t.rows).c_str(), counts(t.dropped).c_str(),
                store.current_labels(t.id).size(), t.campaign.c_str(), t.cell_key.c_str());
  }
}

void import_trial(const DbArgs& a) {
  db::ImportRequest req;
  req.telemetry_csv = a.csv;
  req.truth_csv = a.truth;
  req.events_csv = a.events;
  req.labels_csv = a.labels;
  req.annotations_csv = a.annotations;
  req.frames_csv = a.frames;
  req.spec.kind = a.kind;
  req.spec.origin = *db::parse_trial_origin(a.origin);
  req.spec.config_json = a.config.empty() ? "{}" : read_json_file(a.config);
  req.spec.seed = a.seed;
  req.spec.software_version = a.software_version;
  req.spec.course_name = a.course;
  req.spec.campaign = a.campaign;
  req.spec.cell_key = a.cell;
  if (!a.campaign.empty() && a.cell.empty())
    throw UsageError("--campaign needs --cell (the trial's cell key)");
  if (!a.start_utc.empty()) {
    req.start_utc_ns = db::parse_utc(a.start_utc);
    if (!req.start_utc_ns)
      throw UsageError(fmt::format("--start-utc '{}' is not YYYY-MM-DDTHH:MM:SS[.f]Z", a.start_utc));
  }
  auto store = TrialStore::open(a.db, TrialStore::Access::create);
  const auto id = db::import_trial_csv(store, req);
  std::printf("imported trial %lld (%lld telemetry rows) into %s\n", static_cast<long long>(id),
              static_cast<long long>(store.trial(id).rows.telemetry), a.db.c_str());
}

void add_check(CLI::App* group, const std::shared_ptr<DbArgs>& args, CommandResult& result) {
  DbArgs& a = *args;
  auto* check = group->add_subcommand("check", "integrity and consistency check; exits 1 on damage");
  add_db_option(check, a);
  check->callback([args, &result] {
    auto r = db::check_store(args->db);
    print_check(r);
    if (!r.ok()) result.exit_code = kExitFailure;
  });
}

void add_list(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* list =
      group->add_subcommand("list", "campaigns and trials (marks trials whose recorder died as interrupted)");
  add_db_option(list, a);
  list->add_option("--campaign", a.campaign, "only this campaign's trials");
  list->callback([args] { list_store(*args); });
}

void add_migrate(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* migrate = group->add_subcommand("migrate", "upgrade an older store to this s2d's schema");
  add_db_option(migrate, a);
  migrate->callback([args] {
    auto store = TrialStore::open(args->db, TrialStore::Access::read_write);
    std::printf("%s: schema version %d\n", args->db.c_str(), store.schema_version());
  });
}

// `export --format csv|mcap`: CSV is one trial into a folder; MCAP is one trial into a .mcap file, or a
// campaign into a folder with one .mcap file per trial.
void export_trial(const DbArgs& a, bool has_trial, bool has_campaign, bool has_chunk_size) {
  if (a.format == "csv") {
    if (has_campaign)
      throw UsageError(
          "--campaign: the CSV export writes one trial (--trial ID); for a campaign use --format mcap "
          "or `s2d db export-campaign`");
    if (!has_trial) throw UsageError("--trial ID is required for --format csv");
    if (has_chunk_size) throw UsageError("--chunk-size applies to --format mcap only");
    auto store = TrialStore::open(a.db, TrialStore::Access::read_only);
    auto files = db::export_trial_csv(store, a.trial, a.out);
    std::printf("trial %lld: wrote %zu files into %s\n", static_cast<long long>(a.trial), files.size(),
                a.out.c_str());
    return;
  }
  if (has_trial == has_campaign)
    throw UsageError("--format mcap needs exactly one of --trial ID and --campaign C");
  std::error_code ec;
  const bool out_is_dir = std::filesystem::is_directory(a.out, ec);
  const bool mcap_name = std::filesystem::path(a.out).extension() == ".mcap";
  db::McapExportOptions opt;
  opt.chunk_bytes = a.chunk_size;
  std::vector<db::McapExport> written;
  if (has_trial) {
    if (!mcap_name || out_is_dir)
      throw UsageError(
          fmt::format("--out {}: with --trial, --out is the file to write and must end in .mcap", a.out));
    require_writable_target("--out", a.out);
    auto store = TrialStore::open(a.db, TrialStore::Access::read_only);
    written.push_back(db::export_trial_mcap(store, a.trial, a.out, opt));
  } else {
    if (mcap_name || (std::filesystem::exists(a.out, ec) && !out_is_dir))
      throw UsageError(
          fmt::format("--out {}: with --campaign, --out is a folder (one .mcap file per trial)", a.out));
    auto store = TrialStore::open(a.db, TrialStore::Access::read_only);
    written = db::export_campaign_mcap(store, a.campaign, a.out, opt);
  }
  for (const auto& w : written)
    std::printf("%s: %llu messages, %llu chunks, %llu metadata records, %llu bytes\n", w.path.c_str(),
                static_cast<unsigned long long>(w.messages), static_cast<unsigned long long>(w.chunks),
                static_cast<unsigned long long>(w.metadata), static_cast<unsigned long long>(w.bytes));
}

void add_export(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* exp = group->add_subcommand(
      "export", "write one trial as CSV files, or a trial or a campaign as MCAP (Foxglove, PlotJuggler)");
  add_db_option(exp, a);
  exp->add_option("--format", a.format, "csv (default: one trial into a folder) | mcap")
      ->check(CLI::IsMember({"csv", "mcap"}));
  auto* trial =
      exp->add_option("--trial", a.trial, "trial id (see `s2d db list`)")->check(CLI::PositiveNumber);
  auto* campaign =
      exp->add_option("--campaign", a.campaign, "mcap: every trial of this campaign, one file each");
  exp->add_option("--out", a.out,
                  "csv: folder (created if missing); mcap --trial: F.mcap; mcap --campaign: folder (created "
                  "if missing)")
      ->required();
  auto* chunk = exp->add_option("--chunk-size", a.chunk_size,
                                "mcap: bytes per chunk, 4096 .. 1073741824 (default 1 MiB)")
                    ->check(CLI::Range(std::size_t{4096}, std::size_t{1} << 30));
  exp->callback([args, trial, campaign, chunk] {
    export_trial(*args, trial->count() > 0, campaign->count() > 0, chunk->count() > 0);
  });
}

void add_export_campaign(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* expc = group->add_subcommand("export-campaign", "a campaign's summary as JSON");
  add_db_option(expc, a);
  expc->add_option("--campaign", a.campaign, "campaign name")->required();
  expc->add_flag("--json", a.json, "JSON output (the only format)");
  expc->add_option("--out", a.out, "write to this file instead of stdout");
  expc->callback([args] {
    auto store = TrialStore::open(args->db, TrialStore::Access::read_only);
    const std::string j = db::campaign_summary_json(store, args->campaign);
    if (args->out.empty()) {
      std::fputs(j.c_str(), stdout);
    } else {
      std::FILE* f = std::fopen(args->out.c_str(), "wb");
      if (!f || std::fwrite(j.data(), 1, j.size(), f) != j.size()) {
        if (f) std::fclose(f);
        throw db::StoreError(fmt::format("{}: cannot write", args->out));
      }
      std::fclose(f);
    }
  });
}

void add_backup(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* backup = group->add_subcommand("backup", "consistent copy of the whole store (SQLite online backup)");
  add_db_option(backup, a);
  backup->add_option("--out", a.out, "the copy's file name (must not exist)")->required();
  backup->callback([args] {
    db::backup_store(args->db, args->out);
    std::printf("%s -> %s\n", args->db.c_str(), args->out.c_str());
  });
}

void add_import(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* imp =
      group->add_subcommand("import", "a robot's per-iteration CSV log (or an export) as a new trial");
  add_db_option(imp, a);
  imp->add_option("--csv", a.csv, "telemetry CSV, columns named like TelemetrySample's fields")->required();
  imp->add_option("--kind", a.kind, "trial kind: stair | corridor | line | e2e")->required();
  imp->add_option("--truth", a.truth, "ground-truth CSV (simulated trials)");
  imp->add_option("--events", a.events, "events CSV: t_s,kind,detail");
  imp->add_option("--labels", a.labels, "labels CSV as exported");
  imp->add_option("--annotations", a.annotations, "annotations CSV as exported");
  imp->add_option("--frames", a.frames, "ROI frames CSV as exported (image files beside it)");
  imp->add_option("--origin", a.origin, "hardware (default) or simulation")
      ->check(CLI::IsMember({"hardware", "simulation"}));
  imp->add_option("--config", a.config, "the trial's configuration, a JSON file");
  imp->add_option("--seed", a.seed, "simulator seed (0 for hardware)");
  imp->add_option("--software-version", a.software_version, "software that ran the trial");
  imp->add_option("--course", a.course, "course name");
  imp->add_option("--start-utc", a.start_utc, "when the trial ran, YYYY-MM-DDTHH:MM:SSZ (default: now)");
  imp->add_option("--campaign", a.campaign, "campaign the trial belongs to");
  imp->add_option("--cell", a.cell, "its cell key in that campaign");
  imp->callback([args] { import_trial(*args); });
}

void add_label(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* label =
      group->add_subcommand("label", "add an outcome label (a new revision if the coder labelled before)");
  add_db_option(label, a);
  add_trial_option(label, a);
  label
      ->add_option("--source", a.source,
                   "trace_criterion | trace_pitch_only | operator | blind_coder | ground_truth")
      ->required();
  label->add_option("--outcome", a.outcome, "an outcome of the trial's kind (no default)")->required();
  label->add_option("--coder", a.coder, "who labels (required for blind_coder)");
  label->add_option("--note", a.note, "free text");
  label->callback([args] {
    auto store = TrialStore::open(args->db, TrialStore::Access::read_write);
    auto l = store.add_label(args->trial, args->source, args->coder, args->outcome, args->note);
    std::printf("trial %lld: %s%s%s = %s (revision %d)\n", static_cast<long long>(l.trial_id),
                l.source.c_str(), l.coder.empty() ? "" : "/", l.coder.c_str(), l.outcome.c_str(), l.revision);
  });
}

void add_annotate(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* ann = group->add_subcommand("annotate", "mark a time interval of a trial");
  add_db_option(ann, a);
  add_trial_option(ann, a);
  ann->add_option("--from", a.from_s, "interval start, trial time s")->required();
  ann->add_option("--to", a.to_s, "interval end, trial time s")->required();
  ann->add_option("--kind", a.kind, "e.g. wall_contact, intervention")->required();
  ann->add_option("--text", a.text, "free text");
  ann->add_option("--author", a.author, "who annotates");
  ann->callback([args] {
    auto store = TrialStore::open(args->db, TrialStore::Access::read_write);
    auto x =
        store.add_annotation(args->trial, args->from_s, args->to_s, args->kind, args->text, args->author);
    std::printf("trial %lld: annotation %lld [%g, %g] s %s\n", static_cast<long long>(x.trial_id),
                static_cast<long long>(x.id), x.t_begin_s, x.t_end_s, x.kind.c_str());
  });
}

void add_campaign(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* camp = group->add_subcommand("campaign", "create a campaign");
  add_db_option(camp, a);
  camp->add_option("--name", a.name, "campaign name")->required();
  camp->add_option("--preset", a.preset, "protocol preset it runs")->required();
  camp->add_option("--config", a.config, "campaign configuration, a JSON file");
  camp->callback([args] {
    auto store = TrialStore::open(args->db, TrialStore::Access::create);
    auto c = store.create_campaign(args->name, args->preset,
                                   args->config.empty() ? "{}" : read_json_file(args->config));
    std::printf("campaign %s created %s\n", c.name.c_str(), db::format_utc(c.created_utc_ns).c_str());
  });
}

void add_predict(CLI::App* group, const std::shared_ptr<DbArgs>& args) {
  DbArgs& a = *args;
  auto* pred = group->add_subcommand("predict", "pre-register a prediction for cells that have not run yet");
  add_db_option(pred, a);
  pred->add_option("--campaign", a.campaign, "campaign name")->required();
  pred->add_option("--cell", a.cells, "a predicted cell key (repeat for several)")->required();
  auto* text = pred->add_option("--text", a.text, "the prediction as text");
  auto* json = pred->add_option("--json", a.json_file, "the prediction as a JSON file");
  text->excludes(json);
  pred->callback([args] {
    if (args->text.empty() && args->json_file.empty()) throw UsageError("predict needs --text or --json");
    const std::string body = args->text.empty() ? read_json_file(args->json_file) : args->text;
    auto store = TrialStore::open(args->db, TrialStore::Access::read_write);
    auto p = store.register_prediction(args->campaign, args->cells, body);
    std::printf("campaign %s prediction %d registered %s\nhash %s\n", p.campaign.c_str(), p.seq,
                db::format_utc(p.registered_utc_ns).c_str(), p.hash.c_str());
  });
}

void setup(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<DbArgs>();
  CLI::App* dbc = app.add_subcommand("db", "the SQLite trial store: check, list, export, import, label, ...");
  dbc->require_subcommand(1);
  add_check(dbc, args, result);
  add_list(dbc, args);
  add_migrate(dbc, args);
  add_export(dbc, args);
  add_export_campaign(dbc, args);
  add_backup(dbc, args);
  add_import(dbc, args);
  add_label(dbc, args);
  add_annotate(dbc, args);
  add_campaign(dbc, args);
  add_predict(dbc, args);
}

CommandRegistration reg(40, setup);

}  // namespace
}  // namespace s2d::cli
