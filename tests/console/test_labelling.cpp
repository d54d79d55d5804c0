// The operator's labelling as a person does it, through the same actions a click, a key and a
// script line call: the outcome prompt (the kind's vocabulary, nothing chosen, keys 1-9, skip),
// operator labels as revisions, annotations as revisions, the browser's label sources side by side
// with disagreements marked, and the agreement view giving the report's numbers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "console/app/actions.hpp"
#include "console/app/agreement_actions.hpp"
#include "console/app/label_actions.hpp"
#include "console/app/script.hpp"
#include "console/campaign/campaign_cells.hpp"
#include "console/campaign/study.hpp"
#include "console/report/report.hpp"
#include "console_fixture.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

using ::testing::HasSubstr;

// A finished trial with one telemetry row, in `campaign`'s `cell` if given.
std::int64_t bare_trial(const std::string& db, const std::string& kind, const std::string& campaign = "",
                        const std::string& cell = "", std::int64_t seed = 1) {
  db::TrialSpec spec;
  spec.kind = kind;
  spec.seed = seed;
  spec.software_version = "test";
  spec.course_name = "paper-course";
  spec.campaign = campaign;
  spec.cell_key = cell;
  db::Recorder rec(db, spec);
  TelemetrySample s;
  s.t_s = 0.0;
  rec.record(s);
  s.t_s = 10.0;
  rec.record(s);
  rec.finish();
  return rec.trial_id();
}

std::vector<db::Label> operator_labels(const std::string& db, std::int64_t trial) {
  std::vector<db::Label> out;
  for (auto& l : db::TrialStore::open(db, db::TrialStore::Access::read_only).labels(trial))
    if (l.source == "operator") out.push_back(l);
  return out;
}

const TrialRow& row(const AppState& s, std::int64_t id) {
  for (const auto& r : s.trials)
    if (r.info.id == id) return r;
  throw std::runtime_error("no row");
}

class Labelling : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = dir_.file("labels.sqlite");
    stair_ = bare_trial(db_, "stair");
    corridor_ = bare_trial(db_, "corridor");
    s_ = open_app(db_, default_layout_dir());
    s_.labelling.operator_name = "olga";
  }
  test::ScratchDir dir_;
  std::string db_;
  std::int64_t stair_ = 0, corridor_ = 0;
  AppState s_;
};

TEST_F(Labelling, PromptListsTheKindsVocabularyWithNothingChosen) {
  ask_outcome(s_, corridor_);
  ASSERT_TRUE(s_.labelling.outcome_prompt);
  const auto store = db::TrialStore::open(db_, db::TrialStore::Access::read_only);
  EXPECT_EQ(s_.labelling.outcome_prompt->kind, "corridor");
  EXPECT_EQ(s_.labelling.outcome_prompt->outcomes, store.outcomes("corridor"));
  EXPECT_EQ(s_.labelling.outcome_prompt->outcomes.front(), "success");
  EXPECT_TRUE(operator_labels(db_, corridor_).empty());  // asking records nothing: there is no default
  ask_outcome(s_, stair_);
  EXPECT_EQ(s_.labelling.outcome_prompt->outcomes, store.outcomes("stair"));
  EXPECT_THROW(ask_outcome(s_, 999), ConfigError);
}

TEST_F(Labelling, KeyThreeRecordsTheThirdOutcomeAndASecondChoiceIsRevisionTwo) {
  ask_outcome(s_, stair_);
  const auto outcomes = s_.labelling.outcome_prompt->outcomes;
  choose_outcome_key(s_, 3);
  EXPECT_FALSE(s_.labelling.outcome_prompt);  // answered: closed
  auto labels = operator_labels(db_, stair_);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].outcome, outcomes[2]);
  EXPECT_EQ(labels[0].outcome, "non_arrival");
  EXPECT_EQ(labels[0].coder, "olga");
  EXPECT_EQ(labels[0].revision, 1);
  EXPECT_EQ(row(s_, stair_).label("operator"), "non_arrival");  // the browser was refreshed

  ask_outcome(s_, stair_);
  choose_outcome(s_, "overshoot");  // a click on the button
  labels = operator_labels(db_, stair_);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].outcome, "non_arrival");  // the first answer is still there, unchanged
  EXPECT_EQ(labels[0].revision, 1);
  EXPECT_EQ(labels[1].outcome, "overshoot");
  EXPECT_EQ(labels[1].revision, 2);
  EXPECT_EQ(row(s_, stair_).label("operator"), "overshoot");
}

TEST_F(Labelling, SkipRecordsNothingAndTheTrialStaysUnlabelled) {
  ask_outcome(s_, stair_);
  skip_outcome(s_);
  EXPECT_FALSE(s_.labelling.outcome_prompt);
  EXPECT_TRUE(operator_labels(db_, stair_).empty());
  EXPECT_EQ(row(s_, stair_).label("operator"), "");
  TrialFilter f;
  f.label_source = "operator";
  f.label_outcome = "none";
  set_filter(s_, f);
  EXPECT_EQ(browse(s_.trials, s_.filter, SortKey::id, true).size(), 2u);  // both unlabelled
}

TEST_F(Labelling, RefusedAnswersRecordNothing) {
  EXPECT_THAT([&] { choose_outcome_key(s_, 1); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("no outcome prompt")));
  ask_outcome(s_, corridor_);  // six outcomes
  EXPECT_THROW(choose_outcome_key(s_, 7), ConfigError);
  EXPECT_THROW(choose_outcome_key(s_, 0), ConfigError);
  EXPECT_THROW(choose_outcome(s_, "safe"), ConfigError);  // a stair outcome, not a corridor one
  EXPECT_TRUE(s_.labelling.outcome_prompt);                // still asking
  s_.labelling.operator_name.clear();
  EXPECT_THAT([&] { choose_outcome_key(s_, 1); }, ::testing::ThrowsMessage<ConfigError>(HasSubstr("--operator")));
  EXPECT_TRUE(operator_labels(db_, corridor_).empty());
}

TEST_F(Labelling, AnnotationsAreCreatedEditedAndRemovedAsRevisions) {
  select_trial(s_, stair_);
  wait_loaded(s_);
  begin_annotation(s_, 4.0, 2.5);  // a Ctrl+drag from right to left
  ASSERT_TRUE(s_.labelling.annotation_form);
  EXPECT_EQ(s_.labelling.annotation_form->t_begin_s, 2.5);
  EXPECT_EQ(s_.labelling.annotation_form->t_end_s, 4.0);
  EXPECT_THROW(submit_annotation(s_), ConfigError);  // no kind chosen yet
  set_annotation_kind(s_, "wall_contact");
  set_annotation_text(s_, "left wall, rear foot");
  submit_annotation(s_);
  EXPECT_FALSE(s_.labelling.annotation_form);
  ASSERT_EQ(s_.labelling.annotations.size(), 1u);
  const auto id = s_.labelling.annotations[0].id;
  EXPECT_EQ(s_.labelling.annotations[0].author, "olga");

  set_cursor(s_, 7.25);
  begin_point_annotation(s_);  // the N key
  set_annotation_kind(s_, "operator_caught");
  submit_annotation(s_);
  ASSERT_EQ(s_.labelling.annotations.size(), 2u);
  EXPECT_EQ(s_.labelling.annotations[1].t_begin_s, 7.25);
  EXPECT_EQ(s_.labelling.annotations[1].t_end_s, 7.25);

  begin_edit_annotation(s_, id);
  EXPECT_EQ(s_.labelling.annotation_form->text, "left wall, rear foot");
  set_annotation_text(s_, "left wall");
  submit_annotation(s_);
  remove_annotation(s_, s_.labelling.annotations[1].id);
  ASSERT_EQ(s_.labelling.annotations.size(), 1u);
  EXPECT_EQ(s_.labelling.annotations[0].text, "left wall");
  EXPECT_EQ(s_.labelling.annotations[0].revision, 2);

  const auto history = db::TrialStore::open(db_, db::TrialStore::Access::read_only).annotation_history(stair_);
  ASSERT_EQ(history.size(), 4u);  // two created, one edit, one removal: four rows, none overwritten
  EXPECT_EQ(history[0].text, "left wall, rear foot");
  EXPECT_TRUE(history[3].removed);
}

TEST_F(Labelling, ScriptLinesDoWhatTheKeysAndClicksDo) {
  const auto steps = parse_script(
      "at 0 select trial=" + std::to_string(stair_) + "\n"
      "at 0 label-prompt trial=" + std::to_string(stair_) + "\n"
      "at 0 label key=2\n"
      "at 0 label-prompt trial=" + std::to_string(corridor_) + "\n"
      "at 0 label skip\n"
      "at 0 label-prompt trial=" + std::to_string(stair_) + "\n"
      "at 0 label outcome=safe\n"
      "at 0 annotate t0=1 t1=2.5 kind=wall_contact text=\"operator caught it\"\n"
      "at 0 annotate-point t=3 kind=note\n"
      "at 0 annotate-edit id=1 text=\"left wall\"\n"
      "at 0 annotate-remove id=2\n",
      "labels.actions");
  for (const auto& st : steps) run_step(s_, st, [](const std::string&) {});
  const auto labels = operator_labels(db_, stair_);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].outcome, "overshoot");  // key 2 of stair's list
  EXPECT_EQ(labels[1].outcome, "safe");
  EXPECT_TRUE(operator_labels(db_, corridor_).empty());
  ASSERT_EQ(s_.labelling.annotations.size(), 1u);
  EXPECT_EQ(s_.labelling.annotations[0].text, "left wall");
  EXPECT_EQ(db::TrialStore::open(db_, db::TrialStore::Access::read_only).annotation_history(stair_).size(), 4u);

  EXPECT_THAT([] { parse_script("at 0 label key=12\n", "x.actions"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("x.actions:1: key: 12")));
  EXPECT_THAT([] { parse_script("at 0 label skip key=1\n", "x.actions"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("give one of")));
  EXPECT_THAT([] { parse_script("at 0 annotate t0=2 t1=1 kind=note\n", "x.actions"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("t1")));
  EXPECT_THAT([] { parse_script("at 0 annotate t0=1 t1=2 kind=Wall\n", "x.actions"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("kind: 'Wall'")));
  EXPECT_THAT([] { parse_script("at 0 annotate t0=1 t1=2 kind=note text=\"open\n", "x.actions"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("not closed")));
}

TEST(Browser, MarksTrialsWhoseLabelSourcesDisagree) {
  test::ScratchDir dir;
  const std::string db = dir.file("b.sqlite");
  const auto agree = bare_trial(db, "stair"), differ = bare_trial(db, "stair"), coder = bare_trial(db, "stair"),
             unscorable = bare_trial(db, "stair"), pitch_only = bare_trial(db, "stair");
  {
    auto store = db::TrialStore::open(db, db::TrialStore::Access::read_write);
    store.add_label(agree, "trace_criterion", "v1", "safe", "");
    store.add_label(agree, "operator", "olga", "safe", "");
    store.add_label(differ, "trace_criterion", "v1", "overshoot", "");
    store.add_label(differ, "ground_truth", "sim", "safe", "");
    store.add_label(coder, "trace_criterion", "v1", "safe", "");
    store.add_label(coder, "blind_coder", "alice", "safe", "");
    store.add_label(coder, "blind_coder", "bob", "overshoot", "");
    store.add_label(unscorable, "trace_criterion", "v1", "safe", "");
    store.add_label(unscorable, "blind_coder", "alice", "unscorable", "");
    store.add_label(pitch_only, "trace_criterion", "v1", "safe", "");
    store.add_label(pitch_only, "trace_pitch_only", "v1", "overshoot", "");
    // a revised label: the current revisions are compared
    store.add_label(agree, "operator", "olga", "overshoot", "");
    store.add_label(agree, "operator", "olga", "safe", "");
  }
  AppState s = open_app(db, default_layout_dir());
  EXPECT_FALSE(row(s, agree).disagreement);
  EXPECT_TRUE(row(s, differ).disagreement);
  EXPECT_TRUE(row(s, coder).disagreement);  // the two blind coders differ
  EXPECT_EQ(row(s, coder).blind_coders(), "alice: safe, bob: overshoot");
  EXPECT_FALSE(row(s, unscorable).disagreement);  // "cannot tell" is no answer
  EXPECT_FALSE(row(s, pitch_only).disagreement);  // the robustness variant is not a rater
  TrialFilter f;
  f.disagreements_only = true;
  set_filter(s, f);
  const auto shown = browse(s.trials, s.filter, SortKey::id, true);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(s.trials[shown[0]].info.id, differ);
  EXPECT_EQ(s.trials[shown[1]].info.id, coder);
}

// Trace criterion vs operator over six stair trials of one campaign cell:
//   trace    safe safe safe safe      overshoot overshoot
//   operator safe safe safe overshoot overshoot overshoot
// Expected, by hand in R (the kappa function of tests/campaign/test_agreement.cpp):
//   kap(matrix(c(3,0,1,2),2)) -> k 0.66666666666666652, se 0.28688765527462351,
//   lo 0.10437719471926210, hi 1.22895613861407105 (clipped to 1)
TEST(AgreementView, GivesTheReportsKappaForLabelsTheOperatorEntered) {
  test::ScratchDir dir;
  const std::string db = dir.file("k.sqlite");
  campaign::CampaignCell cell;
  cell.kind = TrialKind::stair;
  cell.role = campaign::CellRole::matrix;
  cell.cadence = "settle";
  cell.rate_hz = 20.0;
  cell.speed_mps = 0.30;
  cell.margin_deg = 16.0;
  cell.n = 6;
  {
    auto store = db::TrialStore::open(db, db::TrialStore::Access::create);
    store.create_campaign("A", "custom", nlohmann::json{{"cells", {campaign::cell_to_json(cell)}}}.dump());
  }
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(bare_trial(db, "stair", "A", cell.key(), 10 + i));
  const char* trace[] = {"safe", "safe", "safe", "safe", "overshoot", "overshoot"};
  const char* op[] = {"safe", "safe", "safe", "overshoot", "overshoot", "overshoot"};
  {
    auto store = db::TrialStore::open(db, db::TrialStore::Access::read_write);
    for (int i = 0; i < 6; ++i) store.add_label(ids[static_cast<std::size_t>(i)], "trace_criterion", "v1", trace[i], "");
  }
  AppState s = open_app(db, default_layout_dir());
  s.labelling.operator_name = "olga";
  for (int i = 0; i < 6; ++i) {  // the operator answers each prompt with a click
    ask_outcome(s, ids[static_cast<std::size_t>(i)]);
    choose_outcome(s, op[i]);
  }
  refresh_agreement(s);
  ASSERT_TRUE(s.labelling.agreement);
  const campaign::Agreement* panel = nullptr;
  for (const auto& g : s.labelling.agreement->entries)
    if (g.campaign == std::optional<std::string>("A") && g.kind == "stair" && g.question == "outcome" &&
        g.source_a == "trace_criterion" && g.source_b == "operator")
      panel = &g;
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->result) << panel->error;
  EXPECT_EQ(panel->n, 6);
  EXPECT_NEAR(panel->result->kappa, 0.66666666666666652, 1e-14);
  EXPECT_NEAR(panel->result->se, 0.28688765527462351, 1e-14);
  EXPECT_NEAR(panel->result->ci.lo, 0.10437719471926210, 1e-14);
  EXPECT_EQ(panel->result->ci.hi, 1.0);
  ASSERT_EQ(panel->disagreements.size(), 1u);
  EXPECT_EQ(panel->disagreements[0].trial_id, ids[3]);

  // the report over the same store (what `s2d report --json` writes under `agreement`)
  const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const campaign::Report report = campaign::build_report(store, campaign::load_study(store));
  ASSERT_EQ(report.agreement.size(), s.labelling.agreement->entries.size());
  for (std::size_t i = 0; i < report.agreement.size(); ++i) {
    const auto& r = report.agreement[i];
    const auto& v = s.labelling.agreement->entries[i];
    EXPECT_EQ(r.source_a + r.source_b + r.question, v.source_a + v.source_b + v.question);
    ASSERT_EQ(r.result.has_value(), v.result.has_value());
    if (r.result) {
      EXPECT_EQ(r.result->kappa, v.result->kappa);
      EXPECT_EQ(r.result->table, v.result->table);
    }
  }

  // one click opens the trial they disagree on
  open_disagreement(s, panel->disagreements[0].trial_id);
  EXPECT_EQ(s.selected_trial, ids[3]);
  // a new label drops the view, so the panel recomputes it
  ask_outcome(s, ids[0]);
  choose_outcome(s, "overshoot");
  EXPECT_FALSE(s.labelling.agreement);
}

}  // namespace
}  // namespace s2d::console
