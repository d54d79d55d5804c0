// The console as an operator uses it: a real window (GLFW) on an Xvfb display, clicks and keys from
// xdotool, screenshots of the display (ImageMagick's import) kept for a person to look at. Against
// s2d-sim + s2d-agent --robot go2 over DDS on domain 185. One case, three trials:
//   1. click Start (the launcher's default: a climb-settle stair trial at 15 Hz) -> it finishes and
//      is in the console's store;
//   2. click Start on a fresh simulator, press the e-stop key (Escape) mid-trial -> the agent latches
//      and the trial ends aborted with "e-stop"; Clear + Confirm releases the latch;
//   3. click Start again, kill -9 the console mid-trial -> the agent stops within 500 ms.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <thread>

#include "db/store/trial_store.hpp"
#include "shared/dds/dds.hpp"
#include "tests/console_live/live_fixture.hpp"

namespace s2d::console {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 185;
constexpr int kDisplay = 185;  // Xvfb :185
// Where the live bar's buttons are in the 1600x900 window (the launcher's Start; E-STOP; Clear and
// its Confirm), read off the console's own screenshot of this layout.
constexpr int kStartX = 30, kStartY = 141;
constexpr int kClearX = 636, kClearY = 136;
constexpr int kConfirmX = 605, kConfirmY = 136;

std::string display() { return fmt::format(":{}", kDisplay); }

int x(const std::string& args) {  // runs an X client on the test display
  return std::system(fmt::format("DISPLAY={} {} >/dev/null 2>&1", display(), args).c_str());
}

void click(int px, int py) {
  x(fmt::format("xdotool mousemove {} {} click 1", px, py));
}

std::string shot(const std::string& dir, const std::string& name) {
  const std::string p = dir + "/" + name;
  x(fmt::format("import -window root {}", p));
  std::printf("screenshot: %s\n", p.c_str());
  return p;
}

std::uint64_t wait_running(const TrialClient& w, const std::string& holder, std::chrono::seconds timeout) {
  std::uint64_t uid = 0;
  test::wait_until(
      [&] {
        const auto st = w.latest_status();
        if (!st || st->trial_uid == 0 || st->lease_holder != holder) return false;
        uid = st->trial_uid;
        return true;
      },
      timeout);
  return uid;
}

TEST(ConsoleWindow, StartEstopClearAndKillAsAnOperatorDoes) {
  const std::string db = test::fresh_db_path("window");
  const std::string dir = std::filesystem::path(db).parent_path().string();
  test::ChildProcess xvfb({"/usr/bin/Xvfb", display(), "-screen", "0", "1600x900x24", "-nolisten", "tcp"}, {}, false);
  ASSERT_TRUE(test::wait_until([] { return x("xdpyinfo") == 0; }, 10s)) << "Xvfb did not come up";
  dds::Participant pp(kDomain);
  TrialClient watcher(pp, "window-watcher");
  auto robot = std::make_unique<test::SimAndAgent>(kDomain, 3);
  ASSERT_TRUE(robot->ready(watcher));
  const std::string id = "console-window";
  auto console = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{test::bin("s2d-console"), "--db", db, "--domain", std::to_string(kDomain),
                               "--console-id", id, "--size", "1600x900"},
      std::vector<std::string>{"DISPLAY=" + display()}, false);
  ASSERT_TRUE(test::wait_until([] { return x("xdotool search --name s2d-console") == 0; }, 15s));
  ASSERT_TRUE(test::wait_until([&] { return watcher.agents().size() == 1; }, 5s));
  std::this_thread::sleep_for(1500ms);  // the console's reader matched the agent's status
  shot(dir, "window-0-open.png");

  // 1. Start -> finished, in the store.
  click(kStartX, kStartY);
  const std::uint64_t uid1 = wait_running(watcher, id, 15s);
  ASSERT_NE(uid1, 0u) << "clicking Start did not start a trial";
  std::this_thread::sleep_for(6s);
  shot(dir, "window-1-live.png");
  const auto end1 = watcher.wait_trial_end(uid1, 90s);
  ASSERT_TRUE(end1.has_value());
  EXPECT_EQ(end1->kind, "finished") << end1->detail;
  std::this_thread::sleep_for(1500ms);  // the recorder's close grace and the store's commit
  shot(dir, "window-1-done.png");
  {
    const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
    const auto trials = store.trials();
    ASSERT_EQ(trials.size(), 1u);
    EXPECT_EQ(trials[0].status, db::TrialStatus::finished);
    EXPECT_GT(trials[0].rows.telemetry, 100);
  }

  // The console asks the operator who launched it for the outcome; key 1 is the kind's first one.
  // (Held for a few frames: ImGui 1.86 reads key state once a frame and loses a shorter tap.)
  x("xdotool keydown 1");
  std::this_thread::sleep_for(250ms);
  x("xdotool keyup 1");
  ASSERT_TRUE(test::wait_until(
      [&] {
        const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
        for (const auto& l : store.current_labels(store.trials()[0].id))
          if (l.source == "operator") return true;
        return false;
      },
      5s))
      << "key 1 on the outcome prompt recorded no operator label";
  {
    const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
    const auto id1 = store.trials()[0].id;
    const auto outcomes = store.outcomes(store.trial(id1).kind);
    for (const auto& l : store.current_labels(id1))
      if (l.source == "operator") {
        EXPECT_EQ(l.outcome, outcomes.at(0));
        EXPECT_EQ(l.revision, 1);
      }
  }
  shot(dir, "window-1-labelled.png");

  // 2. Fresh simulator (a robot on DDS stays where its trial left it), Start, Escape.
  robot.reset();  // never two simulators on one domain
  robot = std::make_unique<test::SimAndAgent>(kDomain, 4);
  ASSERT_TRUE(robot->ready(watcher));
  std::this_thread::sleep_for(1500ms);
  click(kStartX, kStartY);
  const std::uint64_t uid2 = wait_running(watcher, id, 15s);
  ASSERT_NE(uid2, 0u);
  std::this_thread::sleep_for(3s);
  x("xdotool key Escape");
  const auto end2 = watcher.wait_trial_end(uid2, 5s);
  ASSERT_TRUE(end2.has_value()) << "the e-stop key did not end the trial";
  EXPECT_EQ(end2->kind, "aborted");
  EXPECT_NE(end2->detail.find("e-stop"), std::string::npos) << end2->detail;
  ASSERT_TRUE(test::wait_until([&] { const auto s = watcher.latest_status(); return s && s->estop_latched; }, 3s));
  std::this_thread::sleep_for(700ms);
  shot(dir, "window-2-estop.png");
  click(kClearX, kClearY);  // first step: asks for the confirm; nothing is sent
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(watcher.latest_status()->estop_latched);
  shot(dir, "window-2-confirm.png");
  click(kConfirmX, kConfirmY);
  EXPECT_TRUE(test::wait_until([&] { return !watcher.latest_status()->estop_latched; }, 3s));

  // 3. Start, then kill -9 the console: the agent's 500 ms rule stops the robot.
  robot.reset();  // never two simulators on one domain
  robot = std::make_unique<test::SimAndAgent>(kDomain, 5);
  ASSERT_TRUE(robot->ready(watcher));
  std::this_thread::sleep_for(1500ms);
  click(kStartX, kStartY);
  const std::uint64_t uid3 = wait_running(watcher, id, 15s);
  ASSERT_NE(uid3, 0u);
  std::this_thread::sleep_for(2s);
  const std::int64_t kill_ns = dds::wall_clock_ns();
  console->kill(SIGKILL);
  const auto end3 = watcher.wait_trial_end(uid3, 5s);
  ASSERT_TRUE(end3.has_value());
  EXPECT_EQ(end3->kind, "aborted");
  EXPECT_NE(end3->detail.find("heartbeat lost"), std::string::npos) << end3->detail;
  const double stop_ms = static_cast<double>(end3->stamp_ns - kill_ns) * 1e-6;
  std::printf("window console killed -> agent stopped after %.0f ms: %s\n", stop_ms, end3->detail.c_str());
  EXPECT_LE(stop_ms, 500.0 + 67.0);
}

}  // namespace
}  // namespace s2d::console
