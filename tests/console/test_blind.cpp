// Blind coding: what the blind view must not show, the coder's order, resume, labels with revisions,
// and the headless frame (its text and the video's pixels where the frame's own report puts them).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <numeric>
#include <set>

#include "blind_fixture.hpp"
#include "console/app/blind_actions.hpp"
#include "console/app/blind_frame.hpp"
#include "console/app/blind_order.hpp"
#include "console/app/blind_script.hpp"
#include "console/app/gl_render.hpp"
#include "console_fixture.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

using ::testing::HasSubstr;
using test::BlindTrial;

constexpr int kTrials = 6;

struct BlindStore {
  test::ScratchDir dir;
  std::string db = dir.file("blind.sqlite");
  std::vector<BlindTrial> trials = test::make_blind_store(db, dir.path, kTrials);
};

// Every value of the view as text. The structured binding names each field of BlindView: a field
// added to the view breaks this line's compilation, so whoever adds one must decide here whether
// it may reveal a condition.
std::string serialise(const BlindView& v) {
  const auto& [coder, position, count, coded, all_coded, outcomes, my_outcome, has_video, video_problem, play_s,
               duration_s, frame_period_s, playing, image, status, status_error, quit] = v;
  std::string out = fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}x{}#{}|{}|{}|{}", coder, position, count,
                                coded, all_coded, fmt::join(outcomes, ","), my_outcome, has_video, video_problem,
                                play_s, duration_s, frame_period_s, playing, image.width, image.height, image.index,
                                status, status_error, quit);
  return out;
}

// The strings a blind coder must never see for these trials: ids, seeds, rates, margins, cadences,
// campaign, cell keys, another coder's name, the operator's label source.
std::vector<std::string> forbidden(const std::vector<BlindTrial>& trials) {
  std::vector<std::string> f{"settle", "continuous", "cadence", "rate", "seed", "margin", "Hz", "dose_cell_study",
                             "zed_other", "operator", "trace", "700000", "cam_", ".avi"};
  for (const auto& t : trials) {
    f.push_back(std::to_string(t.id));
    f.push_back(std::to_string(t.seed));
    f.push_back(fmt::format("{}", t.rate_hz));
    f.push_back(fmt::format("{}", t.margin_deg));
  }
  return f;
}

void expect_reveals_nothing(const std::string& text, const std::vector<BlindTrial>& trials) {
  for (const auto& word : forbidden(trials)) EXPECT_THAT(text, ::testing::Not(HasSubstr(word))) << "in: " << text;
}

TEST(BlindOrder, KnownHashesStableAndPerCoder) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);   // FNV-1a 64 test vectors (Fowler, Noll, Vo)
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);  // first output of splitmix64 seeded with 0
  std::vector<std::int64_t> ids(40);
  std::iota(ids.begin(), ids.end(), 1);
  const auto alice = blind_order(ids, "alice");
  EXPECT_EQ(alice, blind_order(ids, "alice"));
  std::vector<std::int64_t> reversed(ids.rbegin(), ids.rend());
  EXPECT_EQ(alice, blind_order(reversed, "alice")) << "the order depends on the trials, not how they are listed";
  const auto bob = blind_order(ids, "bob");
  EXPECT_NE(alice, bob);
  EXPECT_NE(alice, ids) << "shuffled, not the store's order";
  auto sorted = alice;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, ids) << "a permutation of the trials";
  // A trial added later takes its own place; the others keep their order relative to each other.
  ids.push_back(41);
  auto more = blind_order(ids, "alice");
  more.erase(std::find(more.begin(), more.end(), 41));
  EXPECT_EQ(more, alice);
}

TEST(Blind, ViewHoldsNoConditionOnAnyTrial) {
  BlindStore st;
  BlindSession s = open_blind(st.db, "coder_kim", "dose_cell_study");
  ASSERT_EQ(s.view.count, kTrials);
  std::set<std::int64_t> seen;
  for (int i = 0; i < kTrials; ++i) {
    seen.insert(s.order[s.current]);
    const std::string text = serialise(s.view);
    expect_reveals_nothing(text, st.trials);
    const BlindTrial& t = *std::find_if(st.trials.begin(), st.trials.end(),
                                        [&](const BlindTrial& b) { return b.id == s.order[s.current]; });
    EXPECT_EQ(s.view.has_video, t.has_video);
    EXPECT_EQ(s.view.outcomes, s.store->outcomes(t.kind)) << "the kind's vocabulary";
    EXPECT_NE(std::find(s.view.outcomes.begin(), s.view.outcomes.end(), "unscorable"), s.view.outcomes.end());
    EXPECT_EQ(s.view.my_outcome, "") << "another coder's and the operator's labels are not this coder's";
    if (i + 1 < kTrials) next_blind(s);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kTrials));
  EXPECT_EQ(seen.count(700000), 0u) << "--campaign leaves the other trials out";
}

TEST(Blind, ResumesAtTheFirstUncodedTrialWithRevisions) {
  BlindStore st;
  std::vector<std::int64_t> order;
  {
    BlindSession s = open_blind(st.db, "coder_kim", "");
    EXPECT_EQ(s.view.count, kTrials + 1) << "without --campaign, every trial";
    order = s.order;
    EXPECT_EQ(s.view.position, 1);
    code_blind(s, s.view.outcomes.back());  // unscorable
    EXPECT_EQ(s.view.position, 2);
    EXPECT_EQ(s.view.coded, 1);
    EXPECT_THROW(code_blind(s, "not_an_outcome"), ConfigError);
    code_blind(s, s.view.outcomes.front());
    EXPECT_EQ(s.view.position, 3);
  }
  {
    BlindSession s = open_blind(st.db, "coder_kim", "");
    EXPECT_EQ(s.order, order) << "the same order every session";
    EXPECT_EQ(s.view.position, 3) << "resumes at the first trial without this coder's label";
    EXPECT_EQ(s.view.coded, 2);
    previous_blind(s);
    EXPECT_EQ(s.view.position, 2);
    EXPECT_EQ(s.view.my_outcome, s.view.outcomes.front());
    code_blind(s, s.view.outcomes.back());  // changes its label: a new revision
    EXPECT_EQ(s.view.position, 3);
    auto store = db::TrialStore::open(st.db, db::TrialStore::Access::read_only);
    std::vector<db::Label> mine;
    for (const auto& l : store.labels(order[1]))
      if (l.source == "blind_coder" && l.coder == "coder_kim") mine.push_back(l);
    ASSERT_EQ(mine.size(), 2u) << "nothing overwritten";
    EXPECT_EQ(mine[0].revision, 1);
    EXPECT_EQ(mine[1].revision, 2);
  }
  BlindSession other = open_blind(st.db, "coder_lee", "");
  EXPECT_NE(other.order, order) << "another coder, another order";
  EXPECT_EQ(other.view.coded, 0);
}

TEST(Blind, PlaybackStepsSeeksAndPlaysAtRealTime) {
  BlindStore st;
  BlindSession s = open_blind(st.db, "coder_kim", "dose_cell_study");
  while (!s.view.has_video) next_blind(s);
  EXPECT_DOUBLE_EQ(s.view.frame_period_s, 0.1);
  EXPECT_NEAR(s.view.duration_s, (test::kVideoFrames - 1) * 0.1, 1e-9);
  const auto bar = [&] { return test::read_bar_index(s.view.image.rgba, s.view.image.width, s.view.image.height); };
  EXPECT_EQ(bar(), 0);
  step_blind(s, 3);
  EXPECT_EQ(bar(), 3);
  step_blind(s, -1);
  EXPECT_EQ(bar(), 2);
  seek_blind(s, 1.05);
  EXPECT_EQ(bar(), 10);
  seek_blind(s, 99);
  EXPECT_EQ(bar(), test::kVideoFrames - 1) << "clamped to the last frame";
  seek_blind(s, 0);
  play_blind(s);
  for (int i = 0; i < 30; ++i) tick_blind(s, 1.0 / 60);  // 0.5 s of real time
  EXPECT_EQ(bar(), 5);
  pause_blind(s);
  tick_blind(s, 1.0);
  EXPECT_EQ(bar(), 5) << "paused";
  play_blind(s);
  tick_blind(s, 10.0);
  EXPECT_FALSE(s.view.playing) << "stops at the end";
  EXPECT_EQ(bar(), test::kVideoFrames - 1);
}

TEST(Blind, HeadlessFrameShowsTheVideoAndNoCondition) {
  BlindStore st;
  BlindSession s = open_blind(st.db, "coder_kim", "dose_cell_study");
  while (!s.view.has_video) next_blind(s);
  seek_blind(s, 0.7);  // frame 7
  HeadlessRenderer r(1000, 700);
  BlindServices sv{[&](const BlindImage& im) { return r.texture_rgba(im.index, im.width, im.height, im.rgba.data()); }};
  for (int i = 0; i < 3; ++i) {
    BlindActions act;
    r.frame_with([&] { act = draw_blind_frame(s.view, sv, s.report); });
    apply_blind_actions(s, act);
  }
  r.finish();
  std::string all;
  for (const auto& t : s.report.texts) all += t + "\n";
  expect_reveals_nothing(all, st.trials);
  EXPECT_THAT(all, HasSubstr(fmt::format("trial {} of {}", s.view.position, kTrials)));
  EXPECT_THAT(all, HasSubstr("unscorable"));
  EXPECT_THAT(all, HasSubstr("0.70 / 1.90 s"));
  ASSERT_TRUE(s.report.video.has_value());
  const plot::Rect v = *s.report.video;
  const Pixels px = r.pixels();
  const float scale = v.w / test::kVideoW;
  const auto lum = [&](double video_x) {
    const auto* p = px.at(static_cast<int>(v.x + video_x * scale), static_cast<int>(v.y + v.h / 2));
    return (p[0] + p[1] + p[2]) / 3;
  };
  EXPECT_GT(lum(test::bar_x(7) + test::kBarW / 2.0), 200) << "frame 7's bar where the frame's report puts the image";
  EXPECT_LT(lum(test::bar_x(3) + test::kBarW / 2.0), 80);
  EXPECT_LT(lum(test::bar_x(11) + test::kBarW / 2.0), 80);
}

TEST(Blind, NoVideoSaysWhatToDoWithoutNamingTheTrial) {
  BlindStore st;
  BlindSession s = open_blind(st.db, "coder_kim", "dose_cell_study");
  while (s.view.has_video) next_blind(s);
  EXPECT_THAT(s.view.video_problem, HasSubstr("unscorable"));
  EXPECT_THROW(play_blind(s), ConfigError);
  expect_reveals_nothing(serialise(s.view), st.trials);
  code_blind(s, "unscorable");
  EXPECT_EQ(s.view.coded, 1);
}

TEST(Blind, RefusesBadCoderAndCampaign) {
  BlindStore st;
  EXPECT_THROW(open_blind(st.db, "", ""), ConfigError);
  EXPECT_THROW(open_blind(st.db, " kim", ""), ConfigError);
  try {
    open_blind(st.db, "kim", "no_such_campaign");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such_campaign"));
  }
  EXPECT_THROW(open_blind(st.dir.file("missing.sqlite"), "kim", ""), ConfigError);
}

TEST(BlindScript, ValidatesEveryLineFirst) {
  const auto err = [](const std::string& text) {
    try {
      parse_blind_script(text, "x.actions");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(err("at 0 play\nat 0.5 step n=-2\nat 1 seek t=0.3\nat 1 code outcome=safe\nat 2 next\nat 3 quit\n"),
            "accepted");
  EXPECT_THAT(err("at 0 play\nat 1 select trial=3\n"), HasSubstr("x.actions:2: unknown blind-coding action 'select'"));
  EXPECT_THAT(err("at 0 step n=0\n"), HasSubstr("x.actions:1: n: '0'"));
  EXPECT_THAT(err("at 0 seek t=abc\n"), HasSubstr("t: 'abc' is not a number"));
  EXPECT_THAT(err("at 0 code\n"), HasSubstr("missing field 'outcome'"));
  EXPECT_THAT(err("at 1 play\nat 0 pause\n"), HasSubstr("before the previous line"));
}

}  // namespace
}  // namespace s2d::console

namespace s2d::console {
namespace {

// The program as a coder runs it: headless, a script that watches, codes two trials and quits; then
// a second run resumes at the third trial.
TEST(BlindConsole, ScriptCodesTrialsAndARestartResumes) {
  BlindStore st;
  const std::string script = st.dir.file("code.actions");
  const std::string shot = st.dir.file("blind.png");
  {
    std::ofstream f(script);
    f << "at 0 play\nat 0.5 pause\nat 0.6 step n=2\nat 0.7 screenshot " << shot
      << "\nat 0.8 code outcome=unscorable\nat 0.9 code outcome=unscorable\nat 1 quit\n";
  }
  const auto run = [&](const std::string& args) {
    const std::string cmd = std::string(S2D_CONSOLE) + " --blind --db " + st.db + " " + args + " 2>&1";
    std::FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int status = pclose(p);
    return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, out);
  };
  auto [code, out] = run("--coder coder_kim --campaign dose_cell_study --headless --size 900x600 --actions " + script);
  ASSERT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr("wrote " + shot));
  expect_reveals_nothing(out, st.trials);
  const cv::Mat png = cv::imread(shot);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 900);
  EXPECT_EQ(png.rows, 600);
  BlindSession s = open_blind(st.db, "coder_kim", "dose_cell_study");
  EXPECT_EQ(s.view.coded, 2);
  EXPECT_EQ(s.view.position, 3);
  for (int i = 0; i < 2; ++i) {
    const auto labels = s.store->current_labels(s.order[i]);
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [](const db::Label& l) {
      return l.source == "blind_coder" && l.coder == "coder_kim" && l.outcome == "unscorable";
    })) << "position " << i + 1;
  }
  // Refused on the command line, by name.
  std::tie(code, out) = run("--coder coder_kim --trial 700001 --headless --screenshot " + shot);
  EXPECT_EQ(code, 2);
  EXPECT_THAT(out, HasSubstr("--trial: not available with --blind"));
  std::tie(code, out) = run("--headless --screenshot " + shot);
  EXPECT_EQ(code, 2);
  EXPECT_THAT(out, HasSubstr("--blind: needs --coder"));
}

}  // namespace
}  // namespace s2d::console
