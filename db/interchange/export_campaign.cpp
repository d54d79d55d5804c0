// A campaign's JSON summary: what ran in each cell, how each label source scored it, and what the store
// can prove about the pre-registered predictions ("registered at T, first trial started at T2 > T").
#include <map>
#include <nlohmann/json.hpp>

#include "db/interchange/export.hpp"
#include "db/store/store_error.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

nlohmann::json counts_json(const StreamCounts& c) {
  return {{"telemetry", c.telemetry}, {"truth", c.truth}, {"events", c.events}, {"frames", c.frames}};
}

std::string label_key(const Label& l) {
  return l.coder.empty() ? l.source : l.source + ":" + l.coder;
}

nlohmann::json utc_or_null(const std::optional<std::int64_t>& t) {
  return t ? nlohmann::json(format_utc(*t)) : nlohmann::json(nullptr);
}

}  // namespace

std::string campaign_summary_json(const TrialStore& store, const std::string& name) {
  auto campaign = store.campaign(name);
  if (!campaign) throw ConfigError(store.path() + ": no campaign named '" + name + "'");
  nlohmann::json j;
  j["campaign"] = campaign->name;
  j["preset"] = campaign->preset;
  j["created_utc"] = format_utc(campaign->created_utc_ns);
  j["config"] = nlohmann::json::parse(campaign->config_json, nullptr, false);

  nlohmann::json trials = nlohmann::json::array();
  // cell -> per-cell tallies; std::map keeps the output order stable.
  std::map<std::string, nlohmann::json> cells;
  for (const auto& m : store.campaign_members(name)) {
    const TrialInfo t = store.trial(m.trial_id);
    nlohmann::json labels = nlohmann::json::object();
    auto& cell = cells[m.cell_key];
    if (cell.is_null()) {
      cell = {{"cell", m.cell_key},
              {"trials", 0},
              {"status", nlohmann::json::object()},
              {"outcomes", nlohmann::json::object()},
              {"rows", counts_json({})},
              {"dropped", counts_json({})}};
    }
    cell["trials"] = cell["trials"].get<int>() + 1;
    const std::string status = to_string(t.status);
    cell["status"][status] = cell["status"].value(status, 0) + 1;
    for (const auto& l : store.current_labels(t.id)) {
      labels[label_key(l)] = {{"outcome", l.outcome}, {"revision", l.revision}};
      auto& by_source = cell["outcomes"][label_key(l)];
      if (by_source.is_null()) by_source = nlohmann::json::object();
      by_source[l.outcome] = by_source.value(l.outcome, 0) + 1;
    }
    for (const char* s : {"telemetry", "truth", "events", "frames"}) {
      cell["rows"][s] = cell["rows"][s].get<std::int64_t>() + counts_json(t.rows)[s].get<std::int64_t>();
      cell["dropped"][s] =
          cell["dropped"][s].get<std::int64_t>() + counts_json(t.dropped)[s].get<std::int64_t>();
    }
    trials.push_back({{"trial_id", t.id},
                      {"cell", m.cell_key},
                      {"kind", t.kind},
                      {"origin", to_string(t.origin)},
                      {"status", status},
                      {"seed", t.seed},
                      {"start_utc", format_utc(t.start_utc_ns)},
                      {"end_utc", utc_or_null(t.end_utc_ns)},
                      {"rows", counts_json(t.rows)},
                      {"dropped", counts_json(t.dropped)},
                      {"rejected", counts_json(t.rejected)},
                      {"labels", labels}});
  }
  j["trials"] = trials;
  j["cells"] = nlohmann::json::array();
  for (auto& [key, cell] : cells) j["cells"].push_back(cell);

  nlohmann::json preds = nlohmann::json::array();
  std::string head;
  for (const auto& chk : store.verify_predictions(name)) {
    const auto& p = chk.prediction;
    preds.push_back(
        {{"seq", p.seq},
         {"registered_utc", format_utc(p.registered_utc_ns)},
         {"cells", p.cells},
         {"body", p.body},
         {"prev_hash", p.prev_hash},
         {"hash", p.hash},
         {"hash_ok", chk.hash_ok},
         {"first_trial_id", chk.first_trial_id ? nlohmann::json(*chk.first_trial_id) : nlohmann::json()},
         {"first_trial_start_utc", utc_or_null(chk.first_trial_start_utc_ns)},
         {"registered_before_first_trial", chk.registered_before}});
    head = p.hash;
  }
  j["predictions"] = preds;
  j["prediction_chain_head"] = head.empty() ? nlohmann::json(nullptr) : nlohmann::json(head);
  return j.dump(2) + "\n";
}

}  // namespace s2d::db
