// A small campaign of every kind recorded into a scratch store: every trial whole with its cell and
// one label per source, the H3 prediction proven "before", the report's counts equal to what the store
// holds, and the same seed giving the same outcomes whatever the number of worker threads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "campaign_test_support.hpp"
#include "console/campaign/campaign_runner.hpp"
#include "console/report/report.hpp"
#include "console/report/report_output.hpp"
#include "db/store/trial_store.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/core/error.hpp"

namespace s2d::campaign {
namespace {

using db::TrialStore;

CampaignRunOptions options(const std::string& db, int jobs, std::uint64_t seed) {
  CampaignRunOptions o;
  o.db_path = db;
  o.preset = "paper";
  o.jobs = jobs;
  o.seed = seed;
  return o;
}

std::map<std::string, std::string> outcomes_by_source(const TrialStore& store, std::int64_t id) {
  std::map<std::string, std::string> m;
  for (const auto& l : store.current_labels(id)) m[l.source] = l.outcome;
  return m;
}

std::set<std::string> sources(const std::string& kind) {
  if (kind == "stair") return {"trace_criterion", "trace_pitch_only", "ground_truth"};
  return {"ground_truth"};
}

TEST(Campaign, RecordsEveryTrialWholeAndTheReportCountsWhatTheStoreHolds) {
  test::ScratchDir dir;
  const std::string db = dir.file("small.sqlite");
  const auto cells = preset_cells("paper", 1);  // one trial per cell, every kind
  const CampaignRunResult run = run_campaign(cells, options(db, 2, 5));
  ASSERT_EQ(run.trials, static_cast<std::int64_t>(cells.size()));

  const TrialStore store = TrialStore::open(db, TrialStore::Access::read_only);
  const auto trials = store.trials();
  ASSERT_EQ(trials.size(), cells.size());
  std::map<std::string, int> per_cell;
  std::map<std::string, std::map<std::string, int>> trace_counts;  // cell -> trace outcome -> trials
  std::map<std::string, std::map<std::string, int>> truth_counts;
  for (const auto& t : trials) {
    SCOPED_TRACE(t.cell_key);
    ++per_cell[t.cell_key];
    EXPECT_EQ(t.campaign, run.campaign);
    EXPECT_EQ(t.status, db::TrialStatus::finished);
    EXPECT_EQ(t.origin, db::TrialOrigin::simulation);
    // Whole: telemetry and ground truth at every iteration, events, nothing dropped, frames where the camera
    // ran.
    EXPECT_GT(t.rows.telemetry, 0);
    EXPECT_EQ(t.rows.truth, t.rows.telemetry);
    EXPECT_GT(t.rows.events, 0);
    EXPECT_EQ(t.dropped.telemetry + t.dropped.truth + t.dropped.events + t.dropped.frames, 0);
    if (t.kind == "stair") {
      EXPECT_EQ(t.rows.frames, 0);
    } else {
      EXPECT_GT(t.rows.frames, 0);
    }
    const auto frames = store.frames(t.id, {}, true);
    ASSERT_EQ(static_cast<std::int64_t>(frames.size()), t.rows.frames);
    if (!frames.empty()) {
      EXPECT_EQ(frames[0].encoding, "jpeg");
      ASSERT_GE(frames[0].data.size(), 2u);
      EXPECT_EQ(frames[0].data[0], 0xFF);  // JPEG SOI marker
      EXPECT_EQ(frames[0].data[1], 0xD8);
    }
    // Its full configuration: the trial can be rerun from it.
    const auto config = nlohmann::json::parse(t.config_json);
    EXPECT_EQ(config.at("kind"), t.kind);
    EXPECT_EQ(config.at("seed").get<std::int64_t>(), t.seed);
    // One label per source, each valid for the kind.
    const auto labels = outcomes_by_source(store, t.id);
    std::set<std::string> got;
    const auto allowed = store.outcomes(t.kind);
    for (const auto& [source, outcome] : labels) {
      got.insert(source);
      EXPECT_NE(std::find(allowed.begin(), allowed.end(), outcome), allowed.end()) << outcome;
    }
    EXPECT_EQ(got, sources(t.kind));
    if (t.kind == "stair") {
      // The stored trace criterion is what the stored trace says.
      const StairTraceLabel l = stair_trace_label(store.telemetry(t.id));
      EXPECT_EQ(labels.at("trace_criterion"), !l.stair_seen ? "unscorable"
                                              : l.overshoot ? "overshoot"
                                                            : "safe");
      EXPECT_EQ(labels.at("trace_pitch_only"), !l.stair_seen            ? "unscorable"
                                               : l.overshoot_pitch_only ? "overshoot"
                                                                        : "safe");
      ++trace_counts[t.cell_key][labels.at("trace_criterion")];
      ++truth_counts[t.cell_key][labels.at("ground_truth")];
    }
  }
  for (const auto& c : cells) EXPECT_EQ(per_cell[c.key()], c.n) << c.key();

  // The H3 prediction names the validation cells and was registered before any of them ran.
  const auto checks = store.verify_predictions(run.campaign);
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_TRUE(checks[0].hash_ok);
  EXPECT_TRUE(checks[0].registered_before);
  std::set<std::string> validation;
  for (const auto& c : cells)
    if (c.phase == 2) validation.insert(c.key());
  EXPECT_EQ(std::set<std::string>(checks[0].prediction.cells.begin(), checks[0].prediction.cells.end()),
            validation);
  // The fit's stair trials ran before the registration, the validation trials after it (corridor, line
  // and end-to-end trials do not enter the prediction and may run on either side).
  for (const auto& t : trials) {
    if (t.kind != "stair") continue;
    EXPECT_EQ(t.start_utc_ns > checks[0].prediction.registered_utc_ns, validation.count(t.cell_key) == 1)
        << t.cell_key;
  }
  const auto body = nlohmann::json::parse(checks[0].prediction.body);
  EXPECT_EQ(body.at("hypothesis"), "H3");
  EXPECT_EQ(body.at("predictions").size(), validation.size());

  // The report: every documented key, and counts equal to the labels above.
  const auto report = report_to_json(build_report(store, load_study(store)));
  for (const char* k :
       {"store", "ablation", "pitch_only", "sensitivity", "stair", "h3", "kappa", "corridor", "e2e", "line"})
    EXPECT_TRUE(report.contains(k)) << k;
  EXPECT_EQ(report["store"]["analysed"], cells.size());
  const auto& ablation = report["ablation"];
  for (const char* k : {"cells", "fisher_per_rate", "pooled", "cmh", "logistic", "truth"})
    EXPECT_TRUE(ablation.contains(k)) << k;
  std::size_t table8_cells = 0;
  for (const auto& c : cells)
    if (c.role == CellRole::matrix || c.role == CellRole::sensitivity) {
      const std::string key = c.key();
      const int scorable = trace_counts[key]["overshoot"] + trace_counts[key]["safe"];
      if (scorable == 0) continue;
      bool found = false;
      for (const auto& rc : ablation["cells"])
        if (rc["rate_hz"] == *c.rate_hz && rc["speed_mps"] == *c.speed_mps && rc["cadence"] == *c.cadence) {
          found = true;
          EXPECT_EQ(rc["overshoot"], trace_counts[key]["overshoot"]) << key;
          EXPECT_EQ(rc["n"], scorable) << key;
        }
      EXPECT_TRUE(found) << key;
      ++table8_cells;
      for (const auto& tc : ablation["truth"]) {
        if (tc["rate_hz"] != *c.rate_hz || tc["speed_mps"] != *c.speed_mps || tc["cadence"] != *c.cadence)
          continue;
        for (const auto& [outcome, n] : truth_counts[key]) EXPECT_EQ(tc[outcome], n) << key << " " << outcome;
      }
    }
  EXPECT_EQ(ablation["cells"].size(), table8_cells);
  EXPECT_EQ(report["corridor"]["arms"].size(), 2u);
  for (const auto& arm : report["corridor"]["arms"]) EXPECT_EQ(arm["trials"], 1);
  EXPECT_EQ(report["e2e"]["trials"], 1);
  EXPECT_EQ(report["line"]["trials"], 1);
  EXPECT_EQ(report["sensitivity"]["legacy"].size(), 2u);
  ASSERT_EQ(report["h3"].size(), 1u);
  EXPECT_EQ(report["h3"][0]["registered_before"], true);
  int stair_trials = 0;
  for (const auto& [cell, m] : trace_counts)
    for (const auto& [o, n] : m) stair_trials += n;
  EXPECT_EQ(report["stair"]["trials"], stair_trials);
  bool trace_vs_truth = false;
  for (const auto& k : report["kappa"])
    if (k["a"] == "trace_criterion" && k["b"] == "ground_truth") trace_vs_truth = true;
  EXPECT_TRUE(trace_vs_truth);
}

// Per (cell, seed): every label and the size and end of the trace.
std::map<std::pair<std::string, std::int64_t>, std::string> fingerprint(const std::string& db) {
  const TrialStore store = TrialStore::open(db, TrialStore::Access::read_only);
  std::map<std::pair<std::string, std::int64_t>, std::string> out;
  for (const auto& t : store.trials()) {
    std::string f;
    for (const auto& [source, outcome] : outcomes_by_source(store, t.id)) f += source + "=" + outcome + ";";
    const auto tel = store.telemetry(t.id);
    f += std::to_string(tel.size()) + ";" + std::to_string(tel.back().imu_pitch_deg) + ";" + t.status_note;
    out[{t.cell_key, t.seed}] = f;
  }
  return out;
}

TEST(Campaign, SameSeedSameOutcomesWhateverTheNumberOfJobs) {
  test::ScratchDir dir;
  std::vector<CampaignCell> cells;
  for (const auto& c : preset_cells("paper", 1))
    if (c.kind != TrialKind::e2e) cells.push_back(c);  // the end-to-end course is the slowest; its trials run above
  run_campaign(cells, options(dir.file("a.sqlite"), 1, 11));
  run_campaign(cells, options(dir.file("b.sqlite"), 2, 11));
  const auto a = fingerprint(dir.file("a.sqlite"));
  EXPECT_EQ(a.size(), cells.size());
  EXPECT_EQ(a, fingerprint(dir.file("b.sqlite")));
  // Another campaign seed: other trial seeds.
  std::vector<CampaignCell> one{cells.front()};
  run_campaign(one, options(dir.file("c.sqlite"), 1, 12));
  for (const auto& [key, f] : fingerprint(dir.file("c.sqlite"))) EXPECT_EQ(a.count(key), 0u);
}

TEST(Campaign, RefusesBadOptionsBeforeRecording) {
  test::ScratchDir dir;
  const std::string db = dir.file("bad.sqlite");
  auto cells = preset_cells("line", 1);
  EXPECT_THROW(run_campaign(cells, options(db, 0, 1)), ConfigError);
  EXPECT_THROW(run_campaign(cells, options(db, kMaxJobs + 1, 1)), ConfigError);
  EXPECT_THROW(run_campaign({}, options(db, 1, 1)), ConfigError);
  auto twice = cells;
  twice.push_back(cells.front());
  EXPECT_THROW(run_campaign(twice, options(db, 1, 1)), ConfigError);
  auto zero = cells;
  zero.front().n = 0;
  EXPECT_THROW(run_campaign(zero, options(db, 1, 1)), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(db));
  // A second campaign of the same name in the same store is refused.
  auto o = options(db, 1, 1);
  o.name = "once";
  run_campaign(cells, o);
  EXPECT_THROW(run_campaign(cells, o), ConfigError);
}

}  // namespace
}  // namespace s2d::campaign
