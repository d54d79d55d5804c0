// Headless rendering is real: a stair trial recorded into a real store, drawn through EGL into an
// offscreen framebuffer, checked at the pixels the plot's own transform predicts. The command-line
// path (s2d-console --headless --screenshot) must produce the same pixels.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/label_actions.hpp"
#include "console/app/panels.hpp"
#include "console/app/overlay_actions.hpp"
#include "console/plot/plot.hpp"
#include "console/app/script.hpp"
#include "shared/core/error.hpp"
#include "console_fixture.hpp"

namespace s2d::console {
namespace {

using Rgb = std::array<int, 3>;
constexpr Rgb kNoseDown{255, 60, 60};  // console/app/panels.cpp kNoseDownColor
constexpr Rgb kCursor{255, 220, 0};    // plot::kCursorColor

Rgb px(const Pixels& p, int x, int y) {
  const auto* q = p.at(x, y);
  return {q[0], q[1], q[2]};
}

// Fraction of the pixels on row y, x in [x0, x1), that have colour c.
double row_fraction(const Pixels& p, int y, int x0, int x1, Rgb c) {
  int hit = 0;
  for (int x = x0; x < x1; ++x) hit += px(p, x, y) == c;
  return static_cast<double>(hit) / (x1 - x0);
}
double column_fraction(const Pixels& p, int x, int y0, int y1, Rgb c) {
  int hit = 0;
  for (int y = y0; y < y1; ++y) hit += px(p, x, y) == c;
  return static_cast<double>(hit) / (y1 - y0);
}

struct CliRun {
  int code = -1;
  std::string output;
};
CliRun run(const std::string& args) {
  CliRun r;
  FILE* f = popen((std::string(S2D_CONSOLE) + " " + args + " 2>&1").c_str(), "r");
  char buf[512];
  while (f && fgets(buf, sizeof buf, f)) r.output += buf;
  const int st = f ? pclose(f) : -1;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class Screenshot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    db_ = dir_->file("stair.sqlite");
    trial_ = test::record_lockstep_trial(db_, "stair", 2, "settle");
  }
  static void TearDownTestSuite() { delete dir_; }
  static test::ScratchDir* dir_;
  static std::string db_;
  static test::RecordedTrial trial_;
};
test::ScratchDir* Screenshot::dir_ = nullptr;
std::string Screenshot::db_;
test::RecordedTrial Screenshot::trial_;

TEST_F(Screenshot, ThresholdRowCursorColumnAndLinkedPanelsAreWhereTheTransformSays) {
  AppState s = open_app(db_, default_layout_dir());
  select_trial(s, trial_.id);
  wait_loaded(s);
  const double t_cursor = s.view.min + 0.37 * s.view.span();
  set_cursor(s, t_cursor);
  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);
  const Pixels p = r.pixels();
  ASSERT_EQ(p.width, 1600);
  ASSERT_EQ(p.height, 900);

  // not blank: many colours, and the pitch panel's own line colour is drawn
  std::set<int> colours;
  for (int y = 0; y < p.height; y += 3)
    for (int x = 0; x < p.width; x += 3) {
      const Rgb c = px(p, x, y);
      colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
    }
  EXPECT_GT(colours.size(), 100u);

  ASSERT_TRUE(s.report.plots.count("pitch"));
  const plot::Transform& T = s.report.plots.at("pitch");
  const auto& k = s.source->data().context;
  ASSERT_DOUBLE_EQ(k.nose_down_deg, 12.0);
  EXPECT_LE(T.y.min, k.pitch_deep_deg);  // the autoscale includes both thresholds
  EXPECT_GE(T.y.max, k.nose_down_deg);
  const int row = T.y_row(k.nose_down_deg);
  // the middle of the plot: clear of the legend (top left) and of the line's label (right end)
  const int x0 = static_cast<int>(T.rect.x + T.rect.w * 0.45f), x1 = static_cast<int>(T.rect.x + T.rect.w * 0.8f);
  EXPECT_GT(row_fraction(p, row, x0, x1, kNoseDown), 0.8) << "row " << row;
  EXPECT_LT(row_fraction(p, row - 3, x0, x1, kNoseDown), 0.05);  // only that row
  EXPECT_LT(row_fraction(p, row + 3, x0, x1, kNoseDown), 0.05);

  // one cursor shared by every time plot, at the column each one's transform predicts, and the
  // same x range everywhere (linked)
  int plots = 0;
  for (const auto& [id, Tp] : s.report.plots) {
    ++plots;
    EXPECT_EQ(Tp.x.min, s.view.min) << id;
    EXPECT_EQ(Tp.x.max, s.view.max) << id;
    const int col = Tp.x_col(t_cursor);
    EXPECT_GT(column_fraction(p, col, static_cast<int>(Tp.rect.y) + 1, static_cast<int>(Tp.rect.y + Tp.rect.h) - 1,
                              kCursor),
              0.9)
        << id << " column " << col;
    EXPECT_LT(column_fraction(p, col + 3, static_cast<int>(Tp.rect.y) + 1,
                              static_cast<int>(Tp.rect.y + Tp.rect.h) - 1, kCursor),
              0.1)
        << id;
  }
  EXPECT_GE(plots, 5);  // states, pitch, foot force, velocity, loop period

  // pan: every panel moves together
  pan(s, 0.1 * s.view.span());
  r.frame(s);
  for (const auto& [id, Tp] : s.report.plots) EXPECT_EQ(Tp.x.min, s.view.min) << id;

  // the command line draws the same frame
  const std::string out = dir_->file("cli.png");
  const CliRun cli = run(fmt::format("--db {} --headless --screenshot {} --trial {} --at {:.17g}", db_, out, trial_.id,
                                  t_cursor));
  ASSERT_EQ(cli.code, 0) << cli.output;
  const cv::Mat img = cv::imread(out, cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 1600);
  ASSERT_EQ(img.rows, 900);
  int same = 0;
  for (int x = x0; x < x1; ++x) {
    const cv::Vec3b b = img.at<cv::Vec3b>(row, x);
    same += Rgb{b[2], b[1], b[0]} == kNoseDown;
  }
  EXPECT_GT(static_cast<double>(same) / (x1 - x0), 0.8);
}

TEST_F(Screenshot, ScriptScreenshotsAndBadValuesOnTheCommandLine) {
  const std::string script = dir_->file("demo.actions");
  const std::string shot = dir_->file("scripted.png");
  {
    FILE* f = std::fopen(script.c_str(), "w");
    std::fprintf(f, "at 0 select trial=%lld\nat 0.1 cursor t=3\nat 0.2 layout e2e\nat 0.3 screenshot %s\nat 0.4 quit\n",
                 static_cast<long long>(trial_.id), shot.c_str());
    std::fclose(f);
  }
  const CliRun ok = run(fmt::format("--db {} --headless --actions {} --size 1280x720", db_, script));
  ASSERT_EQ(ok.code, 0) << ok.output;
  const cv::Mat img = cv::imread(shot, cv::IMREAD_COLOR);
  EXPECT_EQ(img.cols, 1280);
  EXPECT_EQ(img.rows, 720);

  const auto refused = [&](const std::string& args, const std::string& needle) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << args << "\n" << r.output;
  };
  refused(fmt::format("--db {} --headless --screenshot x.png --size 10x10", db_), "--size: 10x10 is outside");
  refused(fmt::format("--db {} --headless --screenshot x.png --size wide", db_), "--size: 'wide' is not WxH");
  refused(fmt::format("--db {} --headless --screenshot x.png --trial 77", db_), "trial 77: no such trial");
  refused(fmt::format("--db {} --headless --screenshot x.png --trial {} --at 1e6", db_, trial_.id), "s is outside trial");
  refused(fmt::format("--db {} --headless --screenshot x.png --trial {} --at soon", db_, trial_.id), "--at: 'soon'");
  refused(fmt::format("--db {} --headless --screenshot x.png --layout nope", db_), "--layout: layout 'nope'");
  refused(fmt::format("--db {} --headless --screenshot x.jpg", db_), "must end in .png");
  refused(fmt::format("--db {} --screenshot x.png", db_), "--screenshot: needs --headless");
  {
    FILE* f = std::fopen(script.c_str(), "w");
    std::fprintf(f, "at 0 select trial=1\nat 0.5 estop\n");
    std::fclose(f);
  }
  refused(fmt::format("--db {} --headless --actions {}", db_, script), "demo.actions:2: estop: needs --domain");
}

}  // namespace
}  // namespace s2d::console

namespace s2d::console {
namespace {

// The ROI panel runs the line pipeline on the decoded frame and draws the fit: the green line is at
// the columns the fit predicts through the image's own scale, and it lies on the dark tape.
TEST(RoiLine, TheDetectedLineIsDrawnWhereTheFitSaysOnTheTape) {
  test::ScratchDir dir;
  const std::string db = dir.file("line.sqlite");
  const auto trial = test::record_lockstep_trial(db, "line", 3, "settle", true);
  AppState s = open_app(db, default_layout_dir());
  select_trial(s, trial.id);
  wait_loaded(s);
  set_layout(s, "line");
  set_cursor(s, 3.0);  // on the straight between the first two corners
  const RoiImage* img = s.source->frame_at(3.0);
  ASSERT_NE(img, nullptr);
  ASSERT_TRUE(img->line.valid) << img->line.status;
  // On the decoded image: the fit's column is darker than the floor either side of it.
  const auto gray = [&](int x, int y) {
    const auto* q = &img->rgba[(static_cast<std::size_t>(y) * img->width + x) * 4];
    return (q[0] + q[1] + q[2]) / 3;
  };
  const int v = img->height / 2, u = static_cast<int>(std::lround(img->line.u_at(v)));
  ASSERT_GT(u, 40);
  ASSERT_LT(u, img->width - 40);
  // The dark run (gray < 100) on that row: the fit's column is its centre within 3 px.
  int begin = -1, end = -1;
  for (int x = 0; x < img->width; ++x) {
    if (gray(x, v) < 100) {
      if (begin < 0) begin = x;
      end = x + 1;
    }
  }
  ASSERT_GE(begin, 0);
  EXPECT_GT(end - begin, 20);
  EXPECT_NEAR(u, (begin + end) / 2.0, 3.0) << "tape run " << begin << ".." << end;
  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);
  const Pixels p = r.pixels();
  ASSERT_TRUE(s.report.images.count("roi"));
  const plot::Rect R = s.report.images.at("roi");
  const float scale = R.w / img->width;
  constexpr Rgb kLine{0, 255, 0};  // console/app/panels.cpp kRoiLineColor
  int hits = 0, rows = 0;
  for (int k = 1; k < 10; ++k) {
    const double iv = img->height * (0.35 + 0.06 * k);  // below the status text
    const int y = static_cast<int>(R.y + iv * scale);
    const int x = static_cast<int>(R.x + (img->line.u_at(iv) + 0.5) * scale);
    bool hit = false;
    for (int dx = -1; dx <= 1; ++dx) hit = hit || px(p, x + dx, y) == kLine;
    hits += hit;
    ++rows;
    // 12 px to either side is image, not the line
    EXPECT_NE(px(p, x - 12, y), kLine);
    EXPECT_NE(px(p, x + 12, y), kLine);
  }
  EXPECT_EQ(hits, rows);
}

}  // namespace
}  // namespace s2d::console

namespace s2d::console {
namespace {

// The overlay: stair trials of both cadences aligned on their arrival. Every trace's value at its
// arrival (t = 0, zero-order hold) is drawn, in its condition's colour, at the column and row the
// plot's own transform gives for (0, value).
TEST(Overlay, EveryTraceCrossesTZeroAtItsArrivalValue) {
  test::ScratchDir dir;
  const std::string db = dir.file("stairs.sqlite");
  test::record_lockstep_trial(db, "stair", 2, "settle");
  test::record_lockstep_trial(db, "stair", 3, "continuous");
  test::record_lockstep_trial(db, "stair", 4, "settle");
  AppState s = open_app(db, default_layout_dir());
  ScriptRunner run(parse_script("at 0 filter kind=stair\n"
                                "at 0 layout overlay\n"
                                "at 0 overlay channel=imu_pitch_deg align=arrival by=cadence t0=-3 t1=3\n",
                                "o.actions"));
  run.run_due(s, 1, [](const std::string&) {});
  ASSERT_TRUE(s.overlay);
  const Overlay& o = *s.overlay;
  ASSERT_EQ(o.traces.size(), 3u) << s.status;
  EXPECT_EQ(o.conditions, (std::vector<std::string>{"continuous", "settle"}));
  EXPECT_THROW(show_overlay(s, "upper_state", "arrival", "cadence"), ConfigError);  // not a real column
  EXPECT_THROW(show_overlay(s, "imu_pitch_deg", "no_such_event", "cadence"), ConfigError);
  EXPECT_THROW(show_overlay(s, "imu_pitch_deg", "arrival", "colour"), ConfigError);

  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);
  const Pixels p = r.pixels();
  ASSERT_TRUE(s.report.plots.count("overlay"));
  const plot::Transform& T = s.report.plots.at("overlay");
  EXPECT_DOUBLE_EQ(T.x.min, -3);
  EXPECT_DOUBLE_EQ(T.x.max, 3);
  const int x0 = T.x_col(0.0);
  for (const auto& t : o.traces) {
    // zero-order hold at t = 0: the last sample at or before the event
    const auto it = std::upper_bound(t.t_s.begin(), t.t_s.end(), 0.0);
    ASSERT_NE(it, t.t_s.begin());
    const double v = t.value[static_cast<std::size_t>(it - t.t_s.begin() - 1)];
    const plot::Color c = plot::palette(t.group);
    const Rgb want{static_cast<int>(c & 0xff), static_cast<int>((c >> 8) & 0xff), static_cast<int>((c >> 16) & 0xff)};
    const int y = T.y_row(v);
    bool hit = false;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -3; dy <= 3; ++dy) hit = hit || px(p, x0 + dx, y + dy) == want;
    EXPECT_TRUE(hit) << "trial " << t.trial_id << " (" << t.condition << ") at (" << x0 << ", " << y << ")";
  }
}


// An interval annotation is a translucent band on every time plot: its edges are opaque in the
// kind's colour at the columns the plot's transform gives for t0 and t1, between them the pixels are
// the kind's colour blended at kBandAlpha over the background, and outside it they are not.
TEST_F(Screenshot, AnnotationBandIsWhereTheTransformSays) {
  AppState s = open_app(db_, default_layout_dir());
  s.labelling.operator_name = "olga";
  select_trial(s, trial_.id);
  wait_loaded(s);
  const double t0 = s.view.min + 0.52 * s.view.span(), t1 = s.view.min + 0.64 * s.view.span();
  annotate(s, t0, t1, "wall_contact", "left wall");
  set_cursor(s, s.view.min + 0.2 * s.view.span());  // the cursor clear of the band
  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);
  const Pixels p = r.pixels();
  const plot::Color c = annotation_color("wall_contact");
  const Rgb edge{static_cast<int>(c & 0xFF), static_cast<int>(c >> 8 & 0xFF), static_cast<int>(c >> 16 & 0xFF)};
  const double a = plot::kBandAlpha / 255.0;
  Rgb blend;
  for (int i = 0; i < 3; ++i)
    blend[static_cast<std::size_t>(i)] =
        static_cast<int>(std::lround(edge[static_cast<std::size_t>(i)] * a + kClearColor[i] * 255.0 * (1 - a)));
  const auto near_blend = [&](int x, int y0, int y1) {
    int hit = 0;
    for (int y = y0; y < y1; ++y) {
      const Rgb q = px(p, x, y);
      bool ok = true;
      for (int i = 0; i < 3; ++i) ok = ok && std::abs(q[static_cast<std::size_t>(i)] - blend[static_cast<std::size_t>(i)]) <= 3;
      hit += ok;
    }
    return static_cast<double>(hit) / (y1 - y0);
  };
  int plots = 0;
  for (const auto& [id, T] : s.report.plots) {
    ++plots;
    const int y0 = static_cast<int>(T.rect.y) + 1, y1 = static_cast<int>(T.rect.y + T.rect.h) - 1;
    EXPECT_GT(column_fraction(p, T.x_col(t0), y0, y1, edge), 0.8) << id << " t0 column " << T.x_col(t0);
    EXPECT_GT(column_fraction(p, T.x_col(t1), y0, y1, edge), 0.8) << id << " t1 column " << T.x_col(t1);
    EXPECT_LT(column_fraction(p, T.x_col(t1) + 3, y0, y1, edge), 0.05) << id;
    // lanes are opaque under the band, and the foot-force plot's dwell shade blends with it
    if (id.find("states") != std::string::npos || id == "foot_force") continue;
    const int mid = (T.x_col(t0) + T.x_col(t1)) / 2;
    EXPECT_GT(near_blend(mid, y0, y1), 0.5) << id << " blend " << blend[0] << "," << blend[1] << "," << blend[2];
    EXPECT_LT(near_blend(T.x_col(t1) + 3, y0, y1), 0.05) << id;
    EXPECT_LT(near_blend(T.x_col(t0) - 3, y0, y1), 0.05) << id;
  }
  EXPECT_GE(plots, 5);

  // removed: a new revision, and the band is gone from the frame
  remove_annotation(s, s.labelling.annotations.at(0).id);
  r.frame(s);
  const Pixels q = r.pixels();
  const plot::Transform& T = s.report.plots.at("pitch");
  int hit = 0;
  for (int y = static_cast<int>(T.rect.y) + 1; y < static_cast<int>(T.rect.y + T.rect.h) - 1; ++y)
    hit += px(q, T.x_col(t0), y) == edge;
  EXPECT_LT(hit, 5);
}

}  // namespace
}  // namespace s2d::console
