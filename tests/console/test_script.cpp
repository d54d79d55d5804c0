// Action scripts: every line validated before anything runs; errors name file, line and field; a
// script drives the same actions as the UI.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "console/app/actions.hpp"
#include "console/app/script.hpp"
#include "console_fixture.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_script(text, "demo.actions");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(Script, ParsesTheIssuesExample) {
  const auto steps = parse_script(
      "# a demo\n"
      "at 0.5 select trial=3\n"
      "at 1.0 cursor t=12.5\n"
      "at 1.5 zoom t0=10 t1=20\n"
      "at 2 layout corridor   # switch\n"
      "at 3 screenshot out.png\n"
      "at 4 quit\n",
      "demo.actions");
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(steps[0].verb, "select");
  EXPECT_EQ(steps[0].args.at("trial"), "3");
  EXPECT_EQ(steps[0].where, "demo.actions:2");
  EXPECT_EQ(steps[3].word, "corridor");
  EXPECT_DOUBLE_EQ(steps[4].at_s, 3.0);
}

TEST(Script, BadLinesNameFileLineAndField) {
  EXPECT_EQ(refusal("at 1 cursor t=abc\n"), "demo.actions:1: t: 'abc' is not a number");
  EXPECT_EQ(refusal("\nat 1 zoom t0=5\n"), "demo.actions:2: zoom: missing field 't1'");
  EXPECT_EQ(refusal("at 1 zoom t0=5 t1=4\n"), "demo.actions:1: t1: must be greater than t0");
  EXPECT_EQ(refusal("at 1 cursor t=1 colour=red\n"), "demo.actions:1: cursor: unknown field 'colour'");
  EXPECT_EQ(refusal("at 2 fit\nat 1 fit\n"),
            "demo.actions:2: at: 1 s is before the previous line's 2 s (lines run in time order)");
  EXPECT_EQ(refusal("cursor t=1\n"), "demo.actions:1: expected 'at T_S ACTION [key=value ...]', found 'cursor t=1'");
  EXPECT_EQ(refusal("at 1 screenshot out.jpg\n"), "demo.actions:1: screenshot: the file 'out.jpg' must end in .png");
  EXPECT_EQ(refusal("at 1 select trial=-2\n"), "demo.actions:1: trial: must be >= 0, found -2");
  EXPECT_NE(refusal("at 1 dance\n").find("unknown action 'dance'"), std::string::npos);
  EXPECT_NE(refusal("at 1 sort by=colour\n").find("by: unknown sort key 'colour'"), std::string::npos);
  EXPECT_EQ(refusal("at 1 filter kind=stairs\n"),
            "demo.actions:1: kind: 'stairs' is not one of stair | corridor | line | e2e");
}

TEST(Script, LiveActionsAreRefusedUntilTheConsoleJoinsADomain) {
  // They parse (every field checked first) and are refused when run on a console with no --domain.
  test::ScratchDir d;
  AppState s = open_app(d.file("t.sqlite"), default_layout_dir());
  const auto none = [](const std::string&) {};
  const auto run_refusal = [&](const std::string& text) {
    const auto steps = parse_script(text, "demo.actions");
    try {
      run_step(s, steps.at(0), none);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(run_refusal("at 0.5 start kind=stair cadence=settle rate=15 seed=3\n")
                .find("demo.actions:1: start: needs --domain"),
            std::string::npos);
  EXPECT_NE(run_refusal("at 2.0 estop\n").find("estop: needs --domain"), std::string::npos);
  EXPECT_NE(run_refusal("at 2.0 clear\n").find("clear: needs --domain"), std::string::npos);
  EXPECT_EQ(refusal("at 1 start kind=stairs\n"), "demo.actions:1: kind: 'stairs' is not one of stair | corridor | line | e2e");
  EXPECT_EQ(refusal("at 1 stall ms=99999\n"), "demo.actions:1: ms: 99999 is outside [0, 60000]");
  EXPECT_EQ(refusal("at 1 follow maybe\n"), "demo.actions:1: follow: expected on or off, found 'maybe'");
}

TEST(Script, DrivesTheSameActionsAsTheUi) {
  test::ScratchDir d;
  const std::string db = d.file("t.sqlite");
  const auto trial = test::record_lockstep_trial(db, "stair", 5, "continuous");
  AppState s = open_app(db, default_layout_dir());
  ScriptRunner run(parse_script(fmt::format("at 0 select trial={}\n"
                                            "at 0.1 wait\n"
                                            "at 0.2 cursor t=4.25\n"
                                            "at 0.2 cursor2 t=6\n"
                                            "at 0.3 zoom t0=2 t1=8\n"
                                            "at 0.4 pan dt=1\n"
                                            "at 0.5 layout e2e\n"
                                            "at 0.6 panel-y panel=pitch min=-30 max=15\n"
                                            "at 0.7 filter kind=stair cadence=continuous\n"
                                            "at 0.8 sort by=seed order=desc\n"
                                            "at 0.9 screenshot shot.png\n"
                                            "at 1.0 layout nope\n",
                                            trial.id),
                                "t.actions"));
  std::vector<std::string> shots;
  const auto shot = [&](const std::string& p) { shots.push_back(p); };
  run.run_due(s, 0.25, shot);
  EXPECT_EQ(*s.cursor_t, 4.25);
  EXPECT_EQ(*s.cursor2_t, 6);
  EXPECT_TRUE(s.source->complete());
  run.run_due(s, 0.95, shot);
  EXPECT_EQ(s.view.min, 3);
  EXPECT_EQ(s.view.max, 9);
  EXPECT_EQ(s.layout.name, "e2e");
  EXPECT_FALSE(s.panels.at("pitch").y_auto);
  EXPECT_EQ(s.filter.cadence, "continuous");
  EXPECT_EQ(s.sort, SortKey::seed);
  EXPECT_FALSE(s.sort_ascending);
  EXPECT_EQ(shots, std::vector<std::string>{"shot.png"});
  EXPECT_FALSE(run.done());
  try {  // a line that parses but cannot be done names its line when it runs
    run.run_due(s, 2.0, shot);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.actions:12: layout 'nope': not found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2d::console
