// Agreement between label sources from a real store: trials of two campaigns labelled by several sources
// and revisions give the expected pairs, n, confusion tables and trial lists, per campaign, kind and
// question; the latest revision is the one compared; a source alone on its trials is in no pair.
// Expected kappa, se and interval by hand in R, with the function of tests/stats/test_kappa.cpp:
//   kap <- function(t){n<-sum(t);p<-t/n;r<-rowSums(p);c<-colSums(p);po<-sum(diag(p));pe<-sum(r*c);
//     k<-(po-pe)/(1-pe);A<-sum(diag(p)*(1-(r+c)*(1-k))^2);
//     B<-(1-k)^2*sum((p*outer(c,r,"+")^2)[row(p)!=col(p)]);C<-(k-pe*(1-k))^2;
//     se<-sqrt((A+B-C)/(n*(1-pe)^2));c(k=k,se=se,lo=k-qnorm(.975)*se,hi=k+qnorm(.975)*se)}
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "campaign_test_support.hpp"
#include "console/campaign/campaign_cells.hpp"
#include "console/campaign/study.hpp"
#include "console/report/report.hpp"
#include "console/report/report_output.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::campaign {
namespace {

using db::TrialStore;
using Table = std::vector<std::vector<std::int64_t>>;

CampaignCell stair_cell() {
  CampaignCell c;
  c.kind = TrialKind::stair;
  c.role = CellRole::matrix;
  c.cadence = "settle";
  c.rate_hz = 20.0;
  c.speed_mps = 0.30;
  c.margin_deg = 16.0;
  c.n = 8;
  return c;
}

CampaignCell corridor_cell() {
  CampaignCell c;
  c.kind = TrialKind::corridor;
  c.role = CellRole::corridor;
  c.maneuver = "split";
  c.n = 2;
  return c;
}

std::int64_t record_trial(const std::string& db, const std::string& campaign, const CampaignCell& cell,
                          std::int64_t seed) {
  db::TrialSpec spec;
  spec.kind = to_string(cell.kind);
  spec.config_json = "{}";
  spec.seed = seed;
  spec.software_version = "test";
  spec.course_name = "paper-course";
  spec.campaign = campaign;
  spec.cell_key = cell.key();
  db::Recorder rec(db, spec);
  TelemetrySample s;
  s.t_s = 0.0;
  rec.record(s);
  rec.finish();
  return rec.trial_id();
}

const Agreement* find(const std::vector<Agreement>& v, const std::optional<std::string>& campaign,
                      const std::string& kind, const std::string& question, const std::string& a,
                      const std::string& b) {
  for (const auto& g : v)
    if (g.campaign == campaign && g.kind == kind && g.question == question && g.source_a == a &&
        g.source_b == b)
      return &g;
  return nullptr;
}

std::vector<std::int64_t> ids(const std::vector<AgreementTrial>& v) {
  std::vector<std::int64_t> out;
  for (const auto& t : v) out.push_back(t.trial_id);
  return out;
}

void expect_kappa(const Agreement& g, double kappa, double se, double lo, double hi) {
  ASSERT_TRUE(g.result) << g.error;
  EXPECT_NEAR(g.result->kappa, kappa, 1e-14);
  EXPECT_NEAR(g.result->se, se, 1e-14);
  EXPECT_NEAR(g.result->ci.lo, lo, 1e-14);
  EXPECT_NEAR(g.result->ci.hi, hi, 1e-14);
}

class AgreementStore : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = dir_.file("agreement.sqlite");
    {
      auto store = TrialStore::open(db_, TrialStore::Access::create);
      const nlohmann::json config = {{"cells", {cell_to_json(stair_cell()), cell_to_json(corridor_cell())}}};
      store.create_campaign("A", "custom", config.dump());
      store.create_campaign("B", "custom", nlohmann::json{{"cells", {cell_to_json(stair_cell())}}}.dump());
    }
    // Seeds fall as the ids rise, so the lists' seed order is not the id order.
    for (int i = 0; i < 8; ++i) a_[i] = record_trial(db_, "A", stair_cell(), 100 - i);
    for (int i = 0; i < 2; ++i) corridor_[i] = record_trial(db_, "A", corridor_cell(), 50 - i);
    for (int i = 0; i < 3; ++i) b_[i] = record_trial(db_, "B", stair_cell(), 200 - i);
    auto store = TrialStore::open(db_, TrialStore::Access::read_write);
    const auto label = [&](std::int64_t id, const std::string& source, const std::string& coder,
                           const std::string& outcome) { store.add_label(id, source, coder, outcome, ""); };
    // Campaign A, stair: trace criterion, ground truth, operator and blind coders alice, bob, carol.
    const std::vector<std::tuple<const char*, const char*>> trace_truth{
        {"safe", "safe"},       {"overshoot", "overshoot"}, {"safe", "non_arrival"},
        {"unscorable", "safe"}, {"overshoot", "overshoot"}, {"safe", "safe"}};
    for (int i = 0; i < 6; ++i) {
      label(a_[i], "trace_criterion", "overshoot_v1", std::get<0>(trace_truth[i]));
      label(a_[i], "ground_truth", "sim", std::get<1>(trace_truth[i]));
    }
    label(a_[0], "operator", "", "safe");
    label(a_[0], "blind_coder", "alice", "safe");
    label(a_[1], "blind_coder", "alice", "overshoot");
    label(a_[1], "blind_coder", "alice", "safe");  // revision 2 replaces revision 1
    label(a_[2], "blind_coder", "alice", "non_arrival");
    label(a_[3], "blind_coder", "alice", "safe");
    label(a_[4], "blind_coder", "alice", "overshoot");
    label(a_[4], "blind_coder", "bob", "overshoot");
    label(a_[5], "blind_coder", "bob", "safe");
    label(a_[6], "operator", "", "fall");               // the operator alone on this trial
    label(a_[7], "blind_coder", "carol", "overshoot");  // carol labelled no trial anyone else did
    // Campaign A, corridor: ground truth and operator.
    label(corridor_[0], "ground_truth", "sim", "success");
    label(corridor_[0], "operator", "", "contact");
    label(corridor_[1], "ground_truth", "sim", "failure");
    label(corridor_[1], "operator", "", "failure");
    // Campaign B, stair: trace criterion and ground truth.
    const std::vector<std::tuple<const char*, const char*>> b{
        {"safe", "safe"}, {"overshoot", "safe"}, {"overshoot", "overshoot"}};
    for (int i = 0; i < 3; ++i) {
      label(b_[i], "trace_criterion", "overshoot_v1", std::get<0>(b[i]));
      label(b_[i], "ground_truth", "sim", std::get<1>(b[i]));
    }
  }

  test::ScratchDir dir_;
  std::string db_;
  std::int64_t a_[8] = {}, corridor_[2] = {}, b_[3] = {};
};

TEST_F(AgreementStore, EveryPairThatSharesTrialsPerCampaignKindAndQuestion) {
  const TrialStore store = TrialStore::open(db_, TrialStore::Access::read_only);
  const Report r = build_report(store, load_study(store));
  const std::string tc = "trace_criterion", gt = "ground_truth", op = "operator", alice = "blind_coder:alice",
                    bob = "blind_coder:bob";
  // Campaign A, stair, outcomes: the pairs in the documented order with their n. carol shares no
  // trial; the operator's lone `fall` trial is in no pair (operator pairs have n = 1, from trial a_[0]).
  std::vector<std::tuple<std::string, std::string, std::int64_t>> pairs;
  for (const auto& g : r.agreement)
    if (g.campaign == std::optional<std::string>("A") && g.kind == "stair" && g.question == "outcome")
      pairs.emplace_back(g.source_a, g.source_b, g.n);
  const std::vector<std::tuple<std::string, std::string, std::int64_t>> expected{
      {tc, gt, 5},    {tc, op, 1},  {tc, alice, 4}, {tc, bob, 2},   {gt, op, 1},
      {gt, alice, 5}, {gt, bob, 2}, {op, alice, 1}, {alice, bob, 1}};
  EXPECT_EQ(pairs, expected);
  for (const auto& g : r.agreement) {
    EXPECT_NE(g.source_a, "blind_coder:carol");
    EXPECT_NE(g.source_b, "blind_coder:carol");
    for (const auto* list : {&g.disagreements, &g.unscorable})
      for (const auto& t : *list) EXPECT_NE(t.trial_id, a_[6]);
  }

  // Trace criterion vs ground truth in A: a_[3] (trace unscorable) left out, a_[2] the one disagreement.
  const Agreement* g = find(r.agreement, "A", "stair", "outcome", tc, gt);
  ASSERT_NE(g, nullptr);
  ASSERT_TRUE(g->result);
  EXPECT_EQ(g->result->categories,
            (std::vector<std::string>{"safe", "overshoot", "non_arrival", "fall", "intervention"}));
  EXPECT_EQ(g->result->table,
            (Table{{2, 0, 1, 0, 0}, {0, 2, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}));
  // kap(matrix(c(2,0,1,0,0, 0,2,0,0,0, rep(0,15)),5,byrow=TRUE))
  //   0.66666666666666674 0.24944382578492941 0.17776575196232153 1.155567581371012 (hi clipped to 1)
  expect_kappa(*g, 0.66666666666666674, 0.24944382578492941, 0.17776575196232153, 1.0);
  EXPECT_EQ(ids(g->disagreements), std::vector<std::int64_t>{a_[2]});
  EXPECT_EQ(g->disagreements[0].outcome_a, "safe");
  EXPECT_EQ(g->disagreements[0].outcome_b, "non_arrival");
  EXPECT_EQ(g->disagreements[0].cell, stair_cell().key());
  EXPECT_EQ(g->disagreements[0].seed, 98);
  EXPECT_EQ(ids(g->unscorable), std::vector<std::int64_t>{a_[3]});

  // Against alice: her second revision on a_[1] (safe) is compared, not her first (overshoot).
  g = find(r.agreement, "A", "stair", "outcome", tc, alice);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->result->table,
            (Table{{1, 0, 1, 0, 0}, {1, 1, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}));
  // kap(matrix(c(1,0,1,0,0, 1,1,0,0,0, rep(0,15)),5,byrow=TRUE))
  //   0.20000000000000001 0.32984845004941282 -0.44649108245320795 0.84649108245320792
  expect_kappa(*g, 0.20000000000000001, 0.32984845004941282, -0.44649108245320795, 0.84649108245320792);
  EXPECT_EQ(ids(g->disagreements), (std::vector<std::int64_t>{a_[2], a_[1]}));  // seed 98, then 99
  EXPECT_EQ(g->disagreements[1].outcome_b, "safe");
  EXPECT_EQ(ids(g->unscorable), std::vector<std::int64_t>{a_[3]});

  // One shared trial, both safe: kappa undefined, and the entry says why.
  g = find(r.agreement, "A", "stair", "outcome", tc, op);
  ASSERT_NE(g, nullptr);
  EXPECT_FALSE(g->result);
  EXPECT_NE(g->error.find("undefined"), std::string::npos) << g->error;
  // Perfect agreement on two trials: kappa 1, se 0.
  expect_kappa(*find(r.agreement, "A", "stair", "outcome", tc, bob), 1.0, 0.0, 1.0, 1.0);

  // Corridor in A: the store's corridor outcomes. kap(matrix(c(0,1,0,0,0, rep(0,5), 0,0,1,0,0,
  //   rep(0,10)),5,byrow=TRUE)) -> 0.33333333333333331 0.15713484026367719 0.0253547057000717
  //   0.64131196096659493
  g = find(r.agreement, "A", "corridor", "outcome", gt, op);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->result->categories,
            (std::vector<std::string>{"success", "contact", "failure", "fall", "intervention"}));
  expect_kappa(*g, 0.33333333333333331, 0.15713484026367719, 0.0253547057000717, 0.64131196096659493);
  EXPECT_EQ(ids(g->disagreements), std::vector<std::int64_t>{corridor_[0]});
  EXPECT_EQ(find(r.agreement, "A", "corridor", "overshoot", gt, op), nullptr);  // a stair-only question

  // Campaign B alone, and both campaigns together (the report read two).
  g = find(r.agreement, "B", "stair", "outcome", tc, gt);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->n, 3);
  EXPECT_EQ(ids(g->disagreements), std::vector<std::int64_t>{b_[1]});
  g = find(r.agreement, std::nullopt, "stair", "outcome", tc, gt);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->n, 8);
  EXPECT_EQ(g->result->table,
            (Table{{3, 0, 1, 0, 0}, {1, 3, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}}));
  // kap(matrix(c(3,0,1,0,0, 1,3,0,0,0, rep(0,15)),5,byrow=TRUE))
  //   0.55555555555555558 0.24380762540903086 0.077701390597622655 1.0334097205134885 (hi clipped to 1)
  expect_kappa(*g, 0.55555555555555558, 0.24380762540903086, 0.077701390597622655, 1.0);
  EXPECT_EQ(ids(g->disagreements), (std::vector<std::int64_t>{a_[2], b_[1]}));  // seeds 98, 199

  // Overshoot or not: non_arrival is no overshoot, so trace vs truth agree on a_[2].
  g = find(r.agreement, "A", "stair", "overshoot", tc, gt);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->result->categories, (std::vector<std::string>{"no_overshoot", "overshoot"}));
  EXPECT_EQ(g->result->table, (Table{{3, 0}, {0, 2}}));
  EXPECT_TRUE(g->disagreements.empty());

  // The `kappa` figure: stair, both campaigns, overshoot or not, only pairs with a scored trial.
  ASSERT_FALSE(r.ablation.kappa.empty());
  for (const auto& k : r.ablation.kappa) {
    EXPECT_FALSE(k.campaign);
    EXPECT_EQ(k.question, "overshoot");
    EXPECT_GT(k.n, 0);
  }
  EXPECT_EQ(r.ablation.kappa[0].source_b, gt);
  EXPECT_EQ(r.ablation.kappa[0].result->table, (Table{{4, 0}, {1, 3}}));
}

TEST_F(AgreementStore, TheJsonCarriesEveryFieldAndTheOneCampaignReportNoPooledEntry) {
  const TrialStore store = TrialStore::open(db_, TrialStore::Access::read_only);
  const auto j = report_to_json(build_report(store, load_study(store, std::string("A"))));
  ASSERT_TRUE(j.contains("agreement"));
  ASSERT_FALSE(j["agreement"].empty());
  for (const auto& e : j["agreement"]) {
    for (const char* k : {"kind", "campaign", "question", "sources", "n", "kappa", "se", "ci95", "confusion",
                          "disagreements", "unscorable"})
      EXPECT_TRUE(e.contains(k)) << k << " in " << e.dump();
    EXPECT_EQ(e["campaign"], "A");
  }
  bool seen = false;
  for (const auto& e : j["agreement"]) {
    if (e["kind"] != "stair" || e["question"] != "outcome" ||
        e["sources"] != nlohmann::json::array({"trace_criterion", "blind_coder:alice"}))
      continue;
    seen = true;
    EXPECT_EQ(e["n"], 4);
    EXPECT_NEAR(e["kappa"].get<double>(), 0.2, 1e-15);
    EXPECT_NEAR(e["ci95"][0].get<double>(), -0.44649108245320795, 1e-14);
    EXPECT_EQ(e["confusion"][1], nlohmann::json::array({1, 1, 0, 0, 0}));
    ASSERT_EQ(e["disagreements"].size(), 2u);
    EXPECT_EQ(e["disagreements"][1]["trial_id"], a_[1]);
    EXPECT_EQ(e["disagreements"][1]["outcomes"]["blind_coder:alice"], "safe");
    EXPECT_EQ(e["disagreements"][1]["outcomes"]["trace_criterion"], "overshoot");
    EXPECT_EQ(e["unscorable"][0]["trial_id"], a_[3]);
  }
  EXPECT_TRUE(seen);
  // An undefined kappa is null with the reason.
  for (const auto& e : j["agreement"])
    if (e["sources"] == nlohmann::json::array({"trace_criterion", "operator"}) &&
        e["question"] == "outcome") {
      EXPECT_TRUE(e["kappa"].is_null());
      EXPECT_TRUE(e["ci95"].is_null());
      EXPECT_TRUE(e.contains("error"));
    }
}

}  // namespace
}  // namespace s2d::campaign
