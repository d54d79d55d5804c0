// The console's video panel as a person uses it: a recorded stair trial opened in the `video` layout,
// cursor A on a moment, the frame drawn through EGL where the frame report says, with the feet at the
// pixels the render's own transforms predict; play, pause and frame steps as actions on the state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/script.hpp"
#include "console/app/video_actions.hpp"
#include "console/model/truth_render.hpp"
#include "console_fixture.hpp"
#include "db/interchange/export.hpp"
#include "db/interchange/import.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

class VideoPanel : public ::testing::Test {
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
test::ScratchDir* VideoPanel::dir_ = nullptr;
std::string VideoPanel::db_;
test::RecordedTrial VideoPanel::trial_;

TEST_F(VideoPanel, FeetAreOnScreenWhereTheRenderTransformPutsThem) {
  AppState s = open_app(db_, default_layout_dir());
  select_trial(s, trial_.id);
  wait_loaded(s);
  set_layout(s, "video");
  const auto truth = db::TrialStore::open(db_, db::TrialStore::Access::read_only).truth(trial_.id);
  // All four feet on the top level, facing down the climb axis: the rows apart in both views.
  const auto on_top = std::find_if(truth.begin(), truth.end(), [](const TruthSample& x) { return x.on_top == 1; });
  ASSERT_NE(on_top, truth.end());
  const TruthSample& g = *on_top;
  set_cursor(s, g.t_s);
  HeadlessRenderer r(1600, 900);
  for (int i = 0; i < 3; ++i) r.frame(s);  // the first frame opens the video
  ASSERT_TRUE(s.video.has_value());
  ASSERT_TRUE(s.video->source) << s.video->error;
  const Pixels p = r.pixels();
  if (const char* dir = std::getenv("S2D_RENDER_PNG_DIR")) write_png(p, std::string(dir) + "/video_panel.png");
  ASSERT_TRUE(s.report.images.count("video"));
  const plot::Rect R = s.report.images.at("video");
  const RenderLayout l = render_layout(*s.source->data().context.course);
  const double scale = R.w / l.width_px;
  EXPECT_NEAR(R.h / l.height_px, scale, 1e-3);
  // A pixel of the frame on screen (texture filtering blends edges: compare at dot centres, loosely).
  const auto near_colour = [&](PixelPoint f, const std::uint8_t (&c)[3]) {
    const auto* q = p.at(static_cast<int>(R.x + (f.x + 0.5) * scale), static_cast<int>(R.y + (f.y + 0.5) * scale));
    return std::abs(q[0] - c[0]) < 45 && std::abs(q[1] - c[1]) < 45 && std::abs(q[2] - c[2]) < 45;
  };
  for (int i = 0; i < 4; ++i) {
    const Vec2 foot{g.foot_x_m[i], g.foot_y_m[i]};
    const auto& c = i < 2 ? kFrontFootRgb : kRearFootRgb;
    EXPECT_TRUE(near_colour(l.side.to_px(l.side_axis.along_m(foot), g.foot_z_m[i]), c)) << kFootNames[i] << " side";
    EXPECT_TRUE(near_colour(l.top.to_px(foot.x, foot.y), c)) << kFootNames[i] << " top";
  }
  // And not where the feet were at the start (on the floor before the stair).
  const TruthSample& g0 = truth.front();
  const Vec2 fr0{g0.foot_x_m[kFR], g0.foot_y_m[kFR]};
  EXPECT_FALSE(near_colour(l.side.to_px(l.side_axis.along_m(fr0), g0.foot_z_m[kFR]), kFrontFootRgb));
}

TEST_F(VideoPanel, PlayAdvancesCursorAtRealTimeStepMovesOneFrameAndPauses) {
  AppState s = open_app(db_, default_layout_dir());
  select_trial(s, trial_.id);
  wait_loaded(s);
  open_video(s);
  ASSERT_TRUE(s.video && s.video->source) << (s.video ? s.video->error : "");
  const VideoSource& v = *s.video->source;
  set_cursor(s, v.t_begin_s() + 1.0);
  step_video(s, 3);
  EXPECT_NEAR(*s.cursor_t, v.t_begin_s() + 1.0 + 3 * v.frame_period_s(), 1e-9);
  step_video(s, -1000000);
  EXPECT_EQ(*s.cursor_t, v.t_begin_s());  // clamped
  play_video(s, true);
  EXPECT_TRUE(s.video->playing);
  advance_video(s, 0.5);
  EXPECT_NEAR(*s.cursor_t, v.t_begin_s() + 0.5, 1e-9);
  const RoiImage* img = video_frame_at_cursor(s);
  ASSERT_NE(img, nullptr);
  EXPECT_LE(img->t_s, *s.cursor_t);
  EXPECT_GT(img->t_s, *s.cursor_t - v.frame_period_s() - 1e-9);  // the held frame, not an older one
  play_video(s, false);
  advance_video(s, 0.5);
  EXPECT_NEAR(*s.cursor_t, v.t_begin_s() + 0.5, 1e-9);  // paused: no change
  play_video(s, true);
  advance_video(s, 1e6);
  EXPECT_EQ(*s.cursor_t, v.t_end_s());
  EXPECT_FALSE(s.video->playing);  // stops at the end
  // The same through a script line.
  const auto steps = parse_script("at 0 video step frames=-2\nat 0 video pause\n", "test.actions");
  ScriptRunner runner(steps);
  runner.run_due(s, 0.0, [](const std::string&) {});
  EXPECT_NEAR(*s.cursor_t, v.t_end_s() - 2 * v.frame_period_s(), 1e-9);
  EXPECT_THROW(parse_script("at 0 video rewind\n", "bad.actions"), ConfigError);
}

TEST_F(VideoPanel, ATrialWithoutGroundTruthShowsWhyInThePanel) {
  test::ScratchDir dir;
  const std::string db = dir.file("hw.sqlite");
  std::int64_t id = 0;
  {
    const auto src = db::TrialStore::open(db_, db::TrialStore::Access::read_only);
    db::export_trial_csv(src, trial_.id, dir.file("x"));
    auto store = db::TrialStore::open(db, db::TrialStore::Access::create);
    db::ImportRequest r;
    r.telemetry_csv = dir.file("x/telemetry.csv");
    r.spec.kind = "stair";
    r.spec.origin = db::TrialOrigin::hardware;
    id = db::import_trial_csv(store, r);
  }
  AppState s = open_app(db, default_layout_dir());
  select_trial(s, id);
  wait_loaded(s);
  open_video(s);
  ASSERT_TRUE(s.video.has_value());
  EXPECT_FALSE(s.video->source);
  // A hardware trial without ground truth is watched through an attached file: the panel says how.
  EXPECT_NE(s.video->error.find("no video attached"), std::string::npos) << s.video->error;
  EXPECT_NE(s.video->error.find("s2d db attach-video"), std::string::npos) << s.video->error;
  play_video(s, true);  // nothing to play: no effect, no throw
  EXPECT_FALSE(s.video->playing);
}

}  // namespace
}  // namespace s2d::console
