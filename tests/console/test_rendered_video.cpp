// The simulated trial's rendered video: a recorded lockstep stair trial's ground truth says where each
// foot stands, consistent with the level under it; the side view puts a front foot past the far edge
// exactly where its own transform says; frames are a zero-order hold over the truth samples; a trial
// whose truth has no foot positions is drawn from the body pose and says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "agent/sim/robot_model.hpp"
#include "console/model/rendered_video.hpp"
#include "console/model/truth_render.hpp"
#include "console_fixture.hpp"
#include "db/interchange/export.hpp"
#include "db/interchange/import.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"
#include "shared/course/course.hpp"

namespace s2d::console {
namespace {

using test::RecordedTrial;
using test::ScratchDir;

// Pixel (x, y) of an RGBA frame.
std::array<int, 3> pixel(const VideoFrame& f, PixelPoint p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  EXPECT_TRUE(x >= 0 && y >= 0 && x < f.width && y < f.height) << x << "," << y;
  const std::size_t i = (static_cast<std::size_t>(y) * f.width + x) * 4;
  return {f.rgba[i], f.rgba[i + 1], f.rgba[i + 2]};
}
std::array<int, 3> pixel(const std::vector<std::uint8_t>& rgba, const RenderLayout& l, PixelPoint p) {
  VideoFrame f;
  f.width = l.width_px;
  f.height = l.height_px;
  f.rgba = rgba;
  return pixel(f, p);
}
std::array<int, 3> colour(const std::uint8_t (&c)[3]) { return {c[0], c[1], c[2]}; }

// Writes a frame as PNG beside the test's output, to look at (S2D_RENDER_PNG_DIR).
void keep_png(const VideoFrame& f, const std::string& name) {
  const char* dir = std::getenv("S2D_RENDER_PNG_DIR");
  if (!dir) return;
  cv::Mat rgba(f.height, f.width, CV_8UC4, const_cast<std::uint8_t*>(f.rgba.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  cv::imwrite(std::string(dir) + "/" + name + ".png", bgra);
}

struct StairTrial {
  ScratchDir dir;
  std::string db;
  RecordedTrial trial;
  StairTrial() : db(dir.file("s.db")), trial(test::record_lockstep_trial(db, "stair", 3, "continuous")) {}
};

StairTrial& stair_trial() {
  static StairTrial t;
  return t;
}

TEST(RenderedVideo, RecordedFootPositionsStandOnTheLevelTheTruthNames) {
  const auto& t = stair_trial();
  const auto store = db::TrialStore::open(t.db, db::TrialStore::Access::read_only);
  const auto truth = store.truth(t.trial.id);
  ASSERT_GT(truth.size(), 100u);
  const Course course = load_course(default_course_file(), "stair");
  const Platform& pf = *course.platform;
  int on_l2 = 0, on_top = 0, on_floor = 0;
  for (const TruthSample& g : truth) {
    ASSERT_TRUE(has_foot_positions(g)) << "t = " << g.t_s;
    for (int i = 0; i < 4; ++i) {
      const int level = g.foot_level[i];
      const double want_z = level < 0 ? 0.0 : pf.levels[static_cast<std::size_t>(level)].height_m;
      EXPECT_NEAR(g.foot_z_m[i], want_z, 1e-4) << kFootNames[i] << " at t = " << g.t_s;
      // Inside the tread of its level: the level's square, and not the next one up (1 mm for float rounding).
      const Vec2 p{g.foot_x_m[i], g.foot_y_m[i]};
      bool inside = false;
      for (double dx : {-1e-3, 0.0, 1e-3})
        for (double dy : {-1e-3, 0.0, 1e-3}) inside = inside || pf.level_at(p + Vec2{dx, dy}) == level;
      EXPECT_TRUE(inside) << kFootNames[i] << " at (" << p.x << ", " << p.y << ") level " << level << " t = " << g.t_s;
      on_l2 += level == 1;
      on_top += level == 2;
      on_floor += level == -1;
    }
  }
  // The climb visits every level, so the check above covered each.
  EXPECT_GT(on_l2, 0);
  EXPECT_GT(on_top, 0);
  EXPECT_GT(on_floor, 0);
}

TEST(RenderedVideo, FeetAreDrawnWhereTheSideAndTopTransformsPutThem) {
  const auto& t = stair_trial();
  auto video = open_rendered_video(t.db, t.trial.id);
  const auto store = db::TrialStore::open(t.db, db::TrialStore::Access::read_only);
  const auto truth = store.truth(t.trial.id);
  const RenderLayout l = render_layout(load_course(default_course_file(), "stair"));
  // The first sample with all four feet on the top level: the robot faces down the climb axis there,
  // so the front and rear rows are apart in both views.
  const auto on_top = std::find_if(truth.begin(), truth.end(), [](const TruthSample& s) { return s.on_top == 1; });
  ASSERT_NE(on_top, truth.end());
  const TruthSample& g = *on_top;
  const VideoFrame f = video->frame_at(g.t_s);
  keep_png(f, "recorded_on_top");
  keep_png(video->frame_at(truth.back().t_s), "recorded_last");
  ASSERT_EQ(f.width, l.width_px);
  ASSERT_EQ(f.height, l.height_px);
  for (int i = 0; i < 4; ++i) {
    const Vec2 p{g.foot_x_m[i], g.foot_y_m[i]};
    const auto want = colour(i < 2 ? kFrontFootRgb : kRearFootRgb);
    EXPECT_EQ(pixel(f, l.side.to_px(l.side_axis.along_m(p), g.foot_z_m[i])), want) << kFootNames[i] << " side";
    EXPECT_EQ(pixel(f, l.top.to_px(p.x, p.y)), want) << kFootNames[i] << " top";
  }
}

TEST(RenderedVideo, AFrontFootOverTheFarEdgeIsDrawnPastIt) {
  RenderScene scene{load_course(default_course_file(), "stair"), RobotShape{}};
  const RenderLayout l = render_layout(scene.course);
  const auto bg = render_background(scene, l);
  const Platform& pf = *scene.course.platform;
  const double top_z = pf.top_height_m(), l2_z = pf.levels[1].height_m;
  // On the top level, then moved on so the front pair stands on L2 beyond the far edge. The climb
  // heads south (-y), so along the side axis is -(y - centre y).
  const auto stance = [&](double body_along, double front_z, double rear_z) {
    TruthSample g;
    g.t_s = 10;
    g.x_m = static_cast<float>(pf.center_m.x);
    g.y_m = static_cast<float>(pf.center_m.y - body_along);
    g.z_m = static_cast<float>(top_z + 0.3);
    g.yaw_deg = -90;
    for (int i = 0; i < 4; ++i) {
      const bool front = i < 2;
      g.foot_x_m[i] = static_cast<float>(pf.center_m.x + (i % 2 == 0 ? 0.142 : -0.142));
      g.foot_y_m[i] = static_cast<float>(pf.center_m.y - body_along - (front ? 0.18 : -0.18));
      g.foot_z_m[i] = static_cast<float>(front ? front_z : rear_z);
    }
    return g;
  };
  const TruthSample on_top = stance(0.0, top_z, top_z);
  const TruthSample over = stance(0.14, l2_z, top_z);  // front row at along 0.32, past the edge at 0.25
  std::vector<std::uint8_t> a, b;
  render_truth_frame(scene, l, bg, on_top, a);
  render_truth_frame(scene, l, bg, over, b);
  const PixelPoint front_on_top = l.side.to_px(0.18, top_z);
  const PixelPoint front_over = l.side.to_px(0.32, l2_z);
  const PixelPoint edge = l.side.to_px(l.far_edge_along_m, top_z);
  EXPECT_NEAR(l.far_edge_along_m, 0.25, 1e-12);
  EXPECT_GT(front_over.x, edge.x + 10);  // clearly past the marked edge, below the top
  EXPECT_GT(front_over.y, edge.y + 10);
  EXPECT_EQ(pixel(a, l, front_on_top), colour(kFrontFootRgb));
  EXPECT_NE(pixel(a, l, front_over), colour(kFrontFootRgb));
  EXPECT_EQ(pixel(b, l, front_over), colour(kFrontFootRgb));
  EXPECT_NE(pixel(b, l, front_on_top), colour(kFrontFootRgb));
  // The rear pair has not moved off the top in either.
  EXPECT_EQ(pixel(b, l, l.side.to_px(0.14 - 0.18, top_z)), colour(kRearFootRgb));
  VideoFrame fa{10, l.width_px, l.height_px, a}, fb{10, l.width_px, l.height_px, b};
  keep_png(fa, "front_on_top");
  keep_png(fb, "front_over_edge");
}

TEST(RenderedVideo, FramesHoldTheLastTruthSampleAndClampToTheRecording) {
  const auto& t = stair_trial();
  auto video = open_rendered_video(t.db, t.trial.id);
  const auto store = db::TrialStore::open(t.db, db::TrialStore::Access::read_only);
  const auto truth = store.truth(t.trial.id);
  EXPECT_EQ(video->t_begin_s(), truth.front().t_s);
  EXPECT_EQ(video->t_end_s(), truth.back().t_s);
  EXPECT_NEAR(video->frame_period_s(), truth[11].t_s - truth[10].t_s, 1e-9);
  // Pick a moment the robot is walking, so consecutive samples draw differently.
  std::size_t k = truth.size() / 3;
  while (k + 2 < truth.size() && std::abs(truth[k + 1].x_m - truth[k].x_m) + std::abs(truth[k + 1].y_m - truth[k].y_m) < 1e-3) ++k;
  ASSERT_LT(k + 2, truth.size());
  const double t0 = truth[k].t_s, t1 = truth[k + 1].t_s;
  const VideoFrame at0 = video->frame_at(t0);
  const VideoFrame mid = video->frame_at(0.5 * (t0 + t1));
  const VideoFrame just_before = video->frame_at(std::nextafter(t1, t0));
  const VideoFrame at1 = video->frame_at(t1);
  EXPECT_EQ(at0.t_s, t0);
  EXPECT_EQ(mid.t_s, t0);
  EXPECT_EQ(just_before.t_s, t0);
  EXPECT_EQ(mid.rgba, at0.rgba);
  EXPECT_EQ(just_before.rgba, at0.rgba);
  EXPECT_EQ(at1.t_s, t1);
  EXPECT_NE(at1.rgba, at0.rgba);
  EXPECT_EQ(video->frame_at(truth.front().t_s - 5.0).t_s, truth.front().t_s);
  EXPECT_EQ(video->frame_at(truth.back().t_s + 5.0).t_s, truth.back().t_s);
}

// truth.csv without the foot position columns, as a store that did not record them exported it.
void drop_foot_columns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<bool> keep;
  std::ostringstream out;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (header)
      for (const auto& f : fields) keep.push_back(f.rfind("foot_x_", 0) && f.rfind("foot_y_", 0) && f.rfind("foot_z_", 0));
    header = false;
    std::string joined;
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (keep[i]) joined += (joined.empty() ? "" : ",") + fields[i];
    out << joined << "\n";
  }
  in.close();
  std::ofstream(path) << out.str();
}

TEST(RenderedVideo, TruthWithoutFootPositionsIsDrawnFromTheBodyPoseAndSaysSo) {
  const auto& t = stair_trial();
  ScratchDir dir;
  const std::string db = dir.file("old.db");
  std::int64_t id = 0;
  {
    const auto src = db::TrialStore::open(t.db, db::TrialStore::Access::read_only);
    db::export_trial_csv(src, t.trial.id, dir.file("x"));
    drop_foot_columns(dir.file("x/truth.csv"));
    auto store = db::TrialStore::open(db, db::TrialStore::Access::create);
    db::ImportRequest r;
    r.telemetry_csv = dir.file("x/telemetry.csv");
    r.truth_csv = dir.file("x/truth.csv");
    r.spec.kind = "stair";
    r.spec.config_json = src.trial(t.trial.id).config_json;
    r.spec.course_name = "stair";
    id = db::import_trial_csv(store, r);
    const auto truth = store.truth(id);
    ASSERT_FALSE(truth.empty());
    EXPECT_TRUE(std::isnan(truth.front().foot_x_m[kFR]));
  }
  auto video = open_rendered_video(db, id);
  EXPECT_NE(video->describe().find("no foot positions recorded"), std::string::npos) << video->describe();
  const VideoFrame f = video->frame_at(video->t_end_s());
  keep_png(f, "no_foot_positions");
  // The message is drawn in the far-edge red under the time readout.
  int red = 0;
  for (int y = 30; y < 50; ++y)
    for (int x = 10; x < 300; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * f.width + x) * 4;
      red += f.rgba[i] > 150 && f.rgba[i + 1] < 90 && f.rgba[i + 2] < 100;
    }
  EXPECT_GT(red, 50);
  // Feet are hollow rings: the centre under the front hip is not foot-coloured, the ring is.
  const RenderLayout l = render_layout(load_course(default_course_file(), "stair"));
  const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const TruthSample g = store.truth(id).back();
  const sim::RobotModel rm = sim::load_robot_model(sim::default_robot_file());
  const Vec2 fr = body_to_world({{g.x_m, g.y_m}, g.yaw_deg * 3.14159265358979323846 / 180.0},
                                {rm.body.foot_span_x_m / 2, -rm.body.foot_row_y_m});
  const PixelPoint c = l.top.to_px(fr.x, fr.y);
  EXPECT_NE(pixel(f, c), colour(kFrontFootRgb));
  EXPECT_EQ(pixel(f, {c.x + 5, c.y}), colour(kFrontFootRgb));
}

TEST(RenderedVideo, ATrialWithoutGroundTruthIsRefusedNamingIt) {
  ScratchDir dir;
  const std::string db = dir.file("hw.db");
  std::int64_t id = 0;
  {
    const auto& t = stair_trial();
    const auto src = db::TrialStore::open(t.db, db::TrialStore::Access::read_only);
    db::export_trial_csv(src, t.trial.id, dir.file("x"));
    auto store = db::TrialStore::open(db, db::TrialStore::Access::create);
    db::ImportRequest r;
    r.telemetry_csv = dir.file("x/telemetry.csv");
    r.spec.kind = "stair";
    r.spec.origin = db::TrialOrigin::hardware;
    id = db::import_trial_csv(store, r);
  }
  try {
    open_rendered_video(db, id);
    FAIL() << "rendered a trial without ground truth";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("trial " + std::to_string(id)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no ground truth"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2d::console
