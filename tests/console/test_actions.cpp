// Actions are plain functions on the application state: what a click, a key and a script line do.
#include <gtest/gtest.h>

#include <cmath>

#include "console/app/actions.hpp"
#include "console_fixture.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

class Actions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    db_ = dir_->file("trials.sqlite");
    stair_ = test::record_lockstep_trial(db_, "stair", 3, "settle");
  }
  static void TearDownTestSuite() { delete dir_; }
  AppState open() { return open_app(db_, default_layout_dir()); }

  static test::ScratchDir* dir_;
  static std::string db_;
  static test::RecordedTrial stair_;
};
test::ScratchDir* Actions::dir_ = nullptr;
std::string Actions::db_;
test::RecordedTrial Actions::stair_;

TEST_F(Actions, OpenCreatesAMissingStoreAndListsItsTrials) {
  test::ScratchDir d;
  AppState empty = open_app(d.file("new.sqlite"), default_layout_dir());
  EXPECT_TRUE(empty.trials.empty());
  AppState s = open();
  ASSERT_EQ(s.trials.size(), 1u);
  EXPECT_EQ(s.trials[0].info.kind, "stair");
  EXPECT_EQ(s.trials[0].cadence, "settle");
}

TEST_F(Actions, SelectLoadsEverySampleTheStoreHasAndFitsTheWholeTrial) {
  AppState s = open();
  select_trial(s, stair_.id);
  wait_loaded(s);
  const TrialData& d = s.source->data();
  EXPECT_EQ(d.telemetry.ready(), stair_.telemetry_rows);  // nothing the recorder stored is missing
  EXPECT_EQ(d.telemetry.ready(), static_cast<std::size_t>(d.info.rows.telemetry));
  EXPECT_EQ(d.truth.ready(), static_cast<std::size_t>(d.info.rows.truth));
  EXPECT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(s.layout.name, "stair");
  EXPECT_DOUBLE_EQ(s.view.min, d.t_first());
  EXPECT_DOUBLE_EQ(s.view.max, d.t_last());
  ASSERT_TRUE(s.cursor_t);
  EXPECT_DOUBLE_EQ(*s.cursor_t, d.t_first());
  // thresholds come from the trial's own parameters (assets/params.json, Table 2)
  EXPECT_DOUBLE_EQ(d.context.pitch_deep_deg, -24.5);
  EXPECT_DOUBLE_EQ(d.context.recovery_margin_deg, 12.0);
  EXPECT_DOUBLE_EQ(d.context.contact_threshold, 24.0);
  EXPECT_DOUBLE_EQ(d.context.nose_down_deg, 12.0);
  EXPECT_TRUE(d.dwell_ready.load());
  EXPECT_FALSE(d.four_foot.empty());
  ASSERT_TRUE(d.context.course);
  EXPECT_EQ(d.context.course->name, "stair");
}

TEST_F(Actions, SelectingAnUnknownTrialIsRefusedWithItsId) {
  AppState s = open();
  try {
    select_trial(s, 999);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("trial 999"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(s.source);
}

TEST_F(Actions, ZoomPanAndWheelMoveTheOneSharedRange) {
  AppState s = open();
  zoom(s, 10, 20);
  EXPECT_EQ(s.view.min, 10);
  EXPECT_EQ(s.view.max, 20);
  pan(s, 2.5);
  EXPECT_EQ(s.view.min, 12.5);
  EXPECT_EQ(s.view.max, 22.5);
  zoom_about(s, 15, 0.5);  // 15 s stays where it was on screen (a quarter in)
  EXPECT_DOUBLE_EQ(s.view.min, 13.75);
  EXPECT_DOUBLE_EQ(s.view.max, 18.75);
  EXPECT_THROW(zoom(s, 5, 5), ConfigError);
  EXPECT_THROW(zoom(s, 5, NAN), ConfigError);
  EXPECT_THROW(pan(s, INFINITY), ConfigError);
  EXPECT_THROW(zoom_about(s, 1, 0), ConfigError);
  EXPECT_DOUBLE_EQ(s.view.min, 13.75);  // a refused action changes nothing
}

TEST_F(Actions, CursorsAndPanelYRanges) {
  AppState s = open();
  select_trial(s, stair_.id);
  wait_loaded(s);
  set_cursor(s, 12.5);
  set_cursor2(s, 14.0);
  EXPECT_EQ(*s.cursor_t, 12.5);
  EXPECT_EQ(*s.cursor2_t, 14.0);
  set_cursor2(s, std::nullopt);
  EXPECT_FALSE(s.cursor2_t);
  set_panel_y(s, "pitch", -40, 20);
  EXPECT_FALSE(s.panels.at("pitch").y_auto);
  EXPECT_THROW(set_panel_y(s, "pitch", 3, 3), ConfigError);
  EXPECT_THROW(set_panel_y(s, "no_such_panel", 0, 1), ConfigError);
  zoom(s, 1, 2);
  fit(s);  // whole trial, every panel back to auto
  EXPECT_TRUE(s.panels.at("pitch").y_auto);
  EXPECT_DOUBLE_EQ(s.view.max, s.source->data().t_last());
}

TEST_F(Actions, LayoutsFollowTheTrialKindUntilTheUserPicksOne) {
  AppState s = open();
  EXPECT_EQ(layout_for_kind(s, "corridor"), "corridor");
  EXPECT_EQ(layout_for_kind(s, "line"), "line");
  EXPECT_EQ(layout_for_kind(s, "e2e"), "e2e");
  set_layout(s, "corridor");
  select_trial(s, stair_.id);
  EXPECT_EQ(s.layout.name, "corridor");  // the user's choice stays
  try {
    set_layout(s, "nope");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'nope'"), std::string::npos);
    EXPECT_NE(m.find("stair"), std::string::npos) << "lists the known layouts: " << m;
  }
}

TEST_F(Actions, SavedLayoutKeepsTheUsersChangesAndLoadsBack) {
  test::ScratchDir d;
  AppState s = open();
  s.layout_dir = d.path;
  set_layout(s, "stair");
  set_panel_visible(s, "loop_period", false);
  const std::string path = save_layout(s, "mine");
  EXPECT_EQ(path, d.file("mine.json"));
  const Layout back = load_layout(path);
  EXPECT_EQ(back.name, "mine");
  bool found = false;
  for (const auto& c : back.columns)
    for (const auto& p : c.panels)
      if (p.id == "loop_period") {
        found = true;
        EXPECT_FALSE(p.visible);
      }
  EXPECT_TRUE(found);
  EXPECT_TRUE(s.layouts.count("mine"));
  EXPECT_THROW(set_panel_visible(s, "ghost", true), ConfigError);
}

}  // namespace
}  // namespace s2d::console
