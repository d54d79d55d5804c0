// The presets against the paper's trial matrix (Table 4, Sections 5.3 and 6.4), cell keys, trial seeds
// and the randomized order, and the labels a trial summary gets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "console/campaign/campaign_cells.hpp"
#include "console/campaign/campaign_plan.hpp"
#include "console/campaign/trial_labels.hpp"
#include "shared/core/error.hpp"

namespace s2d::campaign {
namespace {

using ::testing::HasSubstr;

std::map<CellRole, int> trials_by_role(const std::vector<CampaignCell>& cells) {
  std::map<CellRole, int> n;
  for (const auto& c : cells) n[c.role] += c.n;
  return n;
}

TEST(CampaignPresets, PaperHoldsTheAnalysedTrialsPlusTheLegacyBatch) {
  auto n = trials_by_role(preset_cells("paper"));
  // Section 6: 115 stair-ablation trials (Table 8), 40 corridor, 20 end-to-end, 10 line = 185 analysed.
  EXPECT_EQ(n[CellRole::matrix] + n[CellRole::sensitivity], 115);
  EXPECT_EQ(n[CellRole::corridor], 40);
  EXPECT_EQ(n[CellRole::e2e], 20);
  EXPECT_EQ(n[CellRole::line], 10);
  // Section 6.4: the legacy ~50 Hz batch, 0/10 continuous and 0/11 climb-settle.
  EXPECT_EQ(n[CellRole::legacy], 21);
}

TEST(CampaignPresets, AblationIsTable4) {
  std::set<std::pair<std::string, double>> matrix;
  for (const auto& c : preset_cells("ablation")) {
    ASSERT_EQ(c.kind, s2d::TrialKind::stair);
    if (c.role == CellRole::matrix) {
      EXPECT_EQ(c.n, 15);
      EXPECT_DOUBLE_EQ(*c.speed_mps, 0.30);
      EXPECT_DOUBLE_EQ(*c.margin_deg, 16.0);
      matrix.insert({*c.cadence, *c.rate_hz});
    } else if (c.role == CellRole::sensitivity) {
      EXPECT_EQ(c.n, 5);
      EXPECT_DOUBLE_EQ(*c.rate_hz, 10.0);
      EXPECT_DOUBLE_EQ(*c.speed_mps, 0.35);
      EXPECT_DOUBLE_EQ(*c.margin_deg, 16.0);
    } else {
      EXPECT_EQ(c.role, CellRole::legacy);
      EXPECT_DOUBLE_EQ(*c.rate_hz, 50.0);
      EXPECT_EQ(c.n, *c.cadence == "continuous" ? 10 : 11);
    }
  }
  const std::set<std::pair<std::string, double>> table4{
      {"continuous", 40}, {"continuous", 30}, {"settle", 30}, {"continuous", 20},
      {"settle", 20},     {"continuous", 15}, {"settle", 15}};
  EXPECT_EQ(matrix, table4);
}

TEST(CampaignPresets, TheValidationCellsRunAfterThePrediction) {
  // Section 4.5: the fit came "before collecting the 40 Hz and 15 Hz validation cells".
  for (const auto& c : preset_cells("paper")) {
    const bool validation =
        c.kind == TrialKind::stair && c.role == CellRole::matrix && (*c.rate_hz == 40 || *c.rate_hz == 15);
    EXPECT_EQ(c.phase, validation ? 2 : 1) << c.key();
  }
}

TEST(CampaignPresets, OtherPresetsAndTheOverride) {
  EXPECT_EQ(trials_by_role(preset_cells("corridor"))[CellRole::corridor], 40);
  EXPECT_EQ(preset_cells("e2e").size(), 1u);
  EXPECT_EQ(preset_cells("line").at(0).n, 10);
  for (const auto& c : preset_cells("paper", 3)) EXPECT_EQ(c.n, 3);
  EXPECT_THROW(preset_cells("paper", 0), ConfigError);
  try {
    preset_cells("tabel8");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tabel8"));
  }
}

TEST(CampaignCells, KeysNameTheCondition) {
  std::set<std::string> keys;
  for (const auto& c : preset_cells("paper")) EXPECT_TRUE(keys.insert(c.key()).second) << c.key();
  EXPECT_TRUE(keys.count("stair/continuous/30Hz/0.30mps/m16"));
  EXPECT_TRUE(keys.count("stair/settle/10Hz/0.35mps/m16"));
  EXPECT_TRUE(keys.count("stair/continuous/50Hz/0.30mps/m12"));
  EXPECT_TRUE(keys.count("corridor/inplace"));
  EXPECT_TRUE(keys.count("e2e"));
}

TEST(CampaignCells, JsonRoundTripAndATamperedKeyIsRefused) {
  for (const auto& c : preset_cells("paper")) {
    const CampaignCell back = cell_from_json(cell_to_json(c));
    EXPECT_EQ(back.key(), c.key());
    EXPECT_EQ(back.role, c.role);
    EXPECT_EQ(back.n, c.n);
    EXPECT_EQ(back.phase, c.phase);
  }
  auto j = cell_to_json(preset_cells("ablation").at(0));
  j["rate_hz"] = 41.0;
  EXPECT_THROW(cell_from_json(j), ConfigError);
  j = cell_to_json(preset_cells("ablation").at(0));
  j["role"] = "pilot";
  EXPECT_THROW(cell_from_json(j), ConfigError);
}

TEST(CampaignPlan, SeedsDependOnlyOnCampaignSeedCellAndReplicate) {
  const auto all = preset_cells("paper");
  const std::vector<CampaignCell> some{all.at(3), all.at(12)};
  std::map<std::pair<std::string, int>, std::uint64_t> seeds;
  std::set<std::uint64_t> distinct;
  for (int phase : {1, 2})
    for (const auto& t : plan_phase(all, phase, 7)) {
      seeds[{all[t.cell].key(), t.replicate}] = t.seed;
      distinct.insert(t.seed);
      EXPECT_GE(t.seed, 1u);
      EXPECT_LE(t.seed, std::uint64_t{1} << 48);
    }
  EXPECT_EQ(distinct.size(), seeds.size());
  for (const auto& t : plan_phase(some, 1, 7)) EXPECT_EQ((seeds[{some[t.cell].key(), t.replicate}]), t.seed);
  for (const auto& t : plan_phase(some, 1, 8)) EXPECT_NE((seeds[{some[t.cell].key(), t.replicate}]), t.seed);
}

TEST(CampaignPlan, OrderIsASeededShuffleAcrossCells) {
  const auto cells = preset_cells("paper");
  const auto a = plan_phase(cells, 1, 1), b = plan_phase(cells, 1, 1), c = plan_phase(cells, 1, 2);
  std::size_t expected = 0;
  for (const auto& cell : cells)
    if (cell.phase == 1) expected += static_cast<std::size_t>(cell.n);
  ASSERT_EQ(a.size(), expected);
  std::set<std::pair<std::size_t, int>> once;
  bool same_as_b = true, same_as_c = true, grouped = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(once.insert({a[i].cell, a[i].replicate}).second);
    EXPECT_EQ(cells[a[i].cell].phase, 1);
    same_as_b = same_as_b && a[i].cell == b[i].cell && a[i].replicate == b[i].replicate;
    same_as_c = same_as_c && a[i].cell == c[i].cell && a[i].replicate == c[i].replicate;
    if (i > 0) grouped = grouped && a[i].cell >= a[i - 1].cell;
  }
  EXPECT_TRUE(same_as_b);
  EXPECT_FALSE(same_as_c);
  EXPECT_FALSE(grouped);
}

TEST(CampaignLabels, OneLabelPerSourceInTheKindsVocabulary) {
  trial::TrialSummary s;
  s.trial = TrialKind::stair;
  s.success = false;
  s.failure_mode = "timeout";
  auto l = trial_labels(s, "0.1.0");  // the trace never entered STAIR_TRAVERSAL, no ground truth
  ASSERT_EQ(l.size(), 3u);
  for (const auto& x : l) EXPECT_EQ(x.outcome, "unscorable") << x.source;
  s.stair.stair_seen = true;
  s.stair.overshoot_pitch_only = true;
  s.truth_outcome = "non_arrival";
  l = trial_labels(s, "0.1.0");
  EXPECT_EQ(l[0].source, "trace_criterion");
  EXPECT_EQ(l[0].outcome, "safe");
  EXPECT_EQ(l[1].source, "trace_pitch_only");
  EXPECT_EQ(l[1].outcome, "overshoot");
  EXPECT_EQ(l[2].source, "ground_truth");
  EXPECT_EQ(l[2].outcome, "non_arrival");

  trial::TrialSummary c;
  c.trial = TrialKind::corridor;
  c.success = true;
  c.corridor.wall_contact = true;
  EXPECT_EQ(trial_labels(c, "0.1.0").at(0).outcome, "contact");
  c.success = false;
  c.failure_mode = "fall";
  EXPECT_EQ(trial_labels(c, "0.1.0").at(0).outcome, "fall");

  trial::TrialSummary e;
  e.trial = TrialKind::e2e;
  e.failure_mode = "timeout";
  EXPECT_EQ(trial_labels(e, "0.1.0").at(0).outcome, "failure");
  EXPECT_EQ(trial_end_note(e), "timeout");
  e.truth_outcome = "overshoot";
  EXPECT_EQ(trial_labels(e, "0.1.0").at(0).outcome, "overshoot");
}

}  // namespace
}  // namespace s2d::campaign
