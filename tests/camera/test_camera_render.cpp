// Rendered camera images against the course and the geometry: the tape is dark where the projection
// puts it, attitude changes move it the right way, rows render independently, and noise and exposure
// are deterministic per frame seed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "agent/sim/camera/render_camera.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

using testing::clean_camera;
using testing::default_camera;
using testing::e2e_course;
using testing::e2e_texture;
using testing::pose_on_tape;

// Grey-level classes with a wide margin: tape ~25, tiles ~200 +- 6 (x gain 0.9..1.1, x vignetting
// down to 0.9), grout 150, board 140.
constexpr int kDarkBelow = 70;
constexpr int kLightAbove = 130;

enum class FloorClass { tape, tile, other };

// What the course says lies at a floor point, from the course model alone (not the texture).
FloorClass floor_class(Vec2 p) {
  const Course& c = e2e_course();
  const Track& t = *c.track;
  if (p.x < 0.02 || p.y < 0.02 || p.x > c.floor.size_x_m - 0.02 || p.y > c.floor.size_y_m - 0.02)
    return FloorClass::other;
  double d = 0;
  const double s = t.project(p, &d);
  for (const auto& b : t.baffles)
    if (s > b.from_m - 0.3 && s < b.to_m + 0.3 && d < b.width_m) return FloorClass::other;
  for (const auto& g : t.gaps)
    if (s > g.from_m - 0.02 && s < g.to_m + 0.02 && d < t.width_m) return FloorClass::other;
  if (d < t.width_m / 2 - 0.012) return t.tape_at(s) ? FloorClass::tape : FloorClass::other;
  if (d < t.width_m / 2 + 0.012) return FloorClass::other;  // the tape's edge
  // Corners are laid square: the outer corner square is tape too, beyond the centre line's reach.
  for (std::size_t i = 1; i + 1 < t.points_m.size(); ++i)
    if (norm(p - t.points_m[i]) < t.width_m / std::sqrt(2.0) + 0.012) return FloorClass::other;
  auto near_grout = [&](double x) {
    const double r = std::fmod(x, c.floor.tile_m);
    return std::min(r, c.floor.tile_m - r) < 0.012;
  };
  if (near_grout(p.x) || near_grout(p.y)) return FloorClass::other;
  return FloorClass::tile;
}

// Mean of a 3x3 neighbourhood (the pixel itself may sit on a noise extreme).
double mean3(const cv::Mat& img, cv::Point2d px) {
  const int u = static_cast<int>(std::lround(px.x)), v = static_cast<int>(std::lround(px.y));
  double s = 0;
  int n = 0;
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du)
      if (u + du >= 0 && v + dv >= 0 && u + du < img.cols && v + dv < img.rows) {
        s += img.at<std::uint8_t>(v + dv, u + du);
        ++n;
      }
  return s / n;
}

// Centre of the widest dark run in row v (the tape's column there), or -1.
double dark_run_centre(const cv::Mat& img, int v) {
  const std::uint8_t* row = img.ptr<std::uint8_t>(v);
  int best_b = -1, best_w = 0;
  for (int u = 0; u < img.cols;) {
    if (row[u] >= kDarkBelow) {
      ++u;
      continue;
    }
    const int b = u;
    while (u < img.cols && row[u] < kDarkBelow) ++u;
    if (u - b > best_w) {
      best_w = u - b;
      best_b = b;
    }
  }
  return best_b < 0 ? -1.0 : best_b + (best_w - 1) / 2.0;
}

TEST(CameraRender, TapeIsDarkWhereTheProjectionPutsItAndTilesAreLight) {
  const CameraModel m = default_camera();  // with noise, gain jitter and vignetting
  const FloorTexture& tex = e2e_texture();
  std::vector<BodyPose> poses = {pose_on_tape(1.0, 0.0, 0.0), pose_on_tape(1.3, 0.08, deg_to_rad(10)),
                                 pose_on_tape(3.2, -0.05, deg_to_rad(-8)), pose_on_tape(9.0, 0.0, 0.0),
                                 pose_on_tape(13.5, 0.02, deg_to_rad(20))};
  poses[3].pitch_rad = deg_to_rad(6.0);
  poses[3].roll_rad = deg_to_rad(-4.0);
  poses[4].roll_rad = deg_to_rad(7.0);
  poses[4].z_m = 0.27;
  cv::Mat img;
  int tape_checked = 0, tile_checked = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    SCOPED_TRACE(k);
    render_camera(m, tex, poses[k], 1000 + k, img);
    // A grid of floor points around the robot; each one in view is checked against the course.
    for (double fwd = 0.4; fwd <= 1.6; fwd += 0.05) {
      for (double lat = -0.8; lat <= 0.8; lat += 0.025) {
        const Vec2 w = body_to_world({{poses[k].x_m, poses[k].y_m}, poses[k].yaw_rad}, {fwd, lat});
        const auto px = project_floor_point(m, poses[k], w);
        if (!px || px->x < 2 || px->y < 2 || px->x > m.width_px - 3 || px->y > m.height_px - 3) continue;
        // Far away a pixel covers more than the classification margin: keep to the near field.
        const auto neighbour = image_to_floor(m, poses[k], {px->x, px->y - 1.0});
        if (!neighbour || norm(*neighbour - w) > 0.004) continue;
        switch (floor_class(w)) {
          case FloorClass::tape:
            EXPECT_LT(mean3(img, *px), kDarkBelow) << "tape at (" << w.x << ", " << w.y << ")";
            ++tape_checked;
            break;
          case FloorClass::tile:
            EXPECT_GT(mean3(img, *px), kLightAbove) << "tile at (" << w.x << ", " << w.y << ")";
            ++tile_checked;
            break;
          case FloorClass::other:
            break;
        }
      }
    }
  }
  EXPECT_GT(tape_checked, 100);
  EXPECT_GT(tile_checked, 1000);
}

TEST(CameraRender, TapeMovesWithTheBodyAttitude) {
  const CameraModel m = clean_camera();
  const FloorTexture& tex = e2e_texture();
  cv::Mat img;
  const int row = 400;
  const BodyPose straight = pose_on_tape(1.0, 0.0, 0.0);
  render_camera(m, tex, straight, 1, img);
  const double u0 = dark_run_centre(img, row);
  ASSERT_NEAR(u0, m.cx_px(), 3.0);  // centred on the tape: centred in the image

  BodyPose yawed = straight;
  yawed.yaw_rad += deg_to_rad(6.0);  // turned left: the tape moves right
  render_camera(m, tex, yawed, 1, img);
  EXPECT_GT(dark_run_centre(img, row), u0 + 20.0);
  yawed.yaw_rad = straight.yaw_rad - deg_to_rad(6.0);
  render_camera(m, tex, yawed, 1, img);
  EXPECT_LT(dark_run_centre(img, row), u0 - 20.0);

  // The tape to the robot's left appears left of centre.
  render_camera(m, tex, pose_on_tape(1.0, 0.08, 0.0), 1, img);
  EXPECT_LT(dark_run_centre(img, row), u0 - 20.0);
}

// The image row of the 3 cm gap, found in the image alone: the light band on the tape's column.
double gap_row(const cv::Mat& img, int u) {
  int first = -1, last = -1;
  for (int v = img.rows - 1; v > img.rows / 4; --v) {
    const int g = img.at<std::uint8_t>(v, u);
    if (g > kLightAbove && first < 0) first = v;
    if (first >= 0 && g < kDarkBelow) {
      last = v + 1;
      break;
    }
  }
  return first < 0 || last < 0 ? -1.0 : (first + last) / 2.0;
}

TEST(CameraRender, NoseDownPitchMovesTheGapUpTheImageAsTheProjectionSays) {
  const CameraModel m = clean_camera();
  const FloorTexture& tex = e2e_texture();
  const Track& t = *e2e_course().track;
  const auto& gap = t.gaps.front();
  const Vec2 gap_centre = t.point_at((gap.from_m + gap.to_m) / 2);
  cv::Mat img;
  double previous = 1e9;
  for (double pitch_deg : {-4.0, 0.0, 4.0}) {  // nose up, level, nose down
    SCOPED_TRACE(pitch_deg);
    BodyPose p = pose_on_tape(gap.from_m - 0.6, 0.0, 0.0);
    p.pitch_rad = deg_to_rad(pitch_deg);
    const auto px = project_floor_point(m, p, gap_centre);
    ASSERT_TRUE(px.has_value());
    render_camera(m, tex, p, 3, img);
    const double v = gap_row(img, static_cast<int>(std::lround(px->x)));
    EXPECT_NEAR(v, px->y, 2.0);
    EXPECT_LT(v, previous - 10.0);  // each step nose-down moves the gap up
    previous = v;
  }
}

// Row where the floor begins (first non-background row from the top) in column u.
int floor_start_row(const cv::Mat& img, int u, int background) {
  for (int v = 0; v < img.rows; ++v)
    if (img.at<std::uint8_t>(v, u) > background + 40) return v;
  return img.rows;
}

TEST(CameraRender, RollTiltsTheHorizonTheUnitreeWay) {
  const CameraModel m = clean_camera();
  const FloorTexture& tex = e2e_texture();
  const int bg = tex.style().background_gray;
  cv::Mat img;
  // In the middle of the floor facing east, nose up so the horizon (the far floor edge) is in view.
  BodyPose p{1.0, 2.0, 0.30, 0.0, deg_to_rad(-30.0), 0.0};
  render_camera(m, tex, p, 5, img);
  // The boundary seen is the floor's far (east) edge, a world line across the view like the horizon;
  // columns stay inside the floor's side edges.
  const int left_u = 160, right_u = 480;
  const int level_left = floor_start_row(img, left_u, bg), level_right = floor_start_row(img, right_u, bg);
  ASSERT_GT(level_left, 20);  // the boundary is in view
  ASSERT_LT(level_left, m.height_px - 60);
  EXPECT_NEAR(level_left, level_right, 2);
  p.roll_rad = deg_to_rad(6.0);  // right side down: the right end of the horizon rises
  render_camera(m, tex, p, 5, img);
  EXPECT_LT(floor_start_row(img, right_u, bg), floor_start_row(img, left_u, bg) - 15);
  p.roll_rad = deg_to_rad(-6.0);
  render_camera(m, tex, p, 5, img);
  EXPECT_GT(floor_start_row(img, right_u, bg), floor_start_row(img, left_u, bg) + 15);
}

TEST(CameraRender, SkyAndBeyondTheSurroundAreBackground) {
  const CameraModel m = clean_camera();
  // Without a surround the dark background starts at the course floor's edge.
  FloorTextureStyle bare;
  bare.surround_m = 0.0;
  const FloorTexture tex(e2e_course(), bare);
  cv::Mat img;
  // At the west edge facing west: everything in view is off the floor or above the horizon.
  const BodyPose at_edge{0.05, 2.0, 0.30, 0.0, 0.0, kPi};
  render_camera(m, tex, at_edge, 9, img);
  double lo = 0, hi = 0;
  cv::minMaxLoc(img, &lo, &hi);
  EXPECT_EQ(lo, bare.background_gray);
  EXPECT_EQ(hi, bare.background_gray);
  // With the default surround, the tiles continue past the edge (no tape-dark band at the border) and
  // the background begins beyond them.
  const FloorTexture& surrounded = e2e_texture();
  render_camera(m, surrounded, at_edge, 9, img);
  EXPECT_GT(mean3(img, {m.cx_px(), m.height_px - 2.0}), kLightAbove);
  const auto far = image_to_floor(m, at_edge, {m.cx_px(), 5.0});
  ASSERT_TRUE(far && far->x < -surrounded.style().surround_m);
  EXPECT_EQ(img.at<std::uint8_t>(5, static_cast<int>(m.cx_px())), surrounded.style().background_gray);
  // A camera below the floor sees nothing either (and does not crash).
  render_camera(m, tex, {2.0, 2.0, -0.5, 0.0, 0.0, 0.0}, 9, img);
  cv::minMaxLoc(img, &lo, &hi);
  EXPECT_EQ(hi, bare.background_gray);
}

TEST(CameraRender, SameSeedSameImageDifferentSeedDifferentNoise) {
  const CameraModel m = default_camera();
  const FloorTexture& tex = e2e_texture();
  const BodyPose p = pose_on_tape(1.0, 0.0, 0.0);
  cv::Mat a, b, c;
  render_camera(m, tex, p, 42, a);
  render_camera(m, tex, p, 42, b);
  render_camera(m, tex, p, 43, c);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(a != c), a.total() / 2);
}

TEST(CameraRender, NoiseAndExposureFollowTheModel) {
  CameraModel m = clean_camera();
  m.noise_sigma_gray = 4.0;
  const FloorTexture& tex = e2e_texture();
  // Looking at a patch of one tile, away from tape and grout.
  const BodyPose p{3.1, 2.6, 0.30, 0.0, 0.0, 0.0};
  cv::Mat a, b;
  render_camera(m, tex, p, 7, a);
  render_camera(m, tex, p, 8, b);
  const cv::Rect patch(280, 380, 80, 60);
  cv::Mat diff;
  cv::subtract(a(patch), b(patch), diff, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff, mean, sd);
  EXPECT_NEAR(sd[0], std::sqrt(2.0) * 4.0, 0.6);  // two independent draws of sigma 4
  EXPECT_NEAR(mean[0], 0.0, 0.5);

  // Exposure: the patch's brightness scales with the frame's gain, which stays within the jitter.
  CameraModel jm = clean_camera();
  jm.exposure_jitter = 0.2;
  const double flat = cv::mean(a(patch))[0];
  bool varied = false;
  for (std::uint64_t seed = 1; seed < 20; ++seed) {
    const double g = exposure_gain(jm, seed);
    EXPECT_GE(g, 0.8);
    EXPECT_LE(g, 1.2);
    varied |= std::abs(g - 1.0) > 0.05;
    render_camera(jm, tex, p, seed, b);
    EXPECT_NEAR(cv::mean(b(patch))[0], g * flat, 1.0);
  }
  EXPECT_TRUE(varied);
}

TEST(CameraRender, VignettingDarkensTheCorners) {
  CameraModel m = clean_camera();
  m.vignetting = 0.3;
  const FloorTexture& tex = e2e_texture();
  cv::Mat img, flat;
  const BodyPose p{3.1, 2.6, 0.30, 0.0, 0.0, 0.0};
  render_camera(m, tex, p, 7, img);
  render_camera(clean_camera(), tex, p, 7, flat);
  const cv::Point corner(m.width_px - 1, m.height_px - 1);
  EXPECT_NEAR(img.at<std::uint8_t>(corner), 0.7 * flat.at<std::uint8_t>(corner), 1.0);
  EXPECT_NEAR(img.at<std::uint8_t>(240, 320), flat.at<std::uint8_t>(240, 320), 1.0);
}

TEST(CameraRender, RowsRenderAloneExactlyAsInTheFullFrame) {
  const CameraModel m = default_camera();
  const FloorTexture& tex = e2e_texture();
  BodyPose p = pose_on_tape(3.3, 0.03, deg_to_rad(4));
  p.roll_rad = deg_to_rad(3.0);
  cv::Mat full, roi(m.height_px, m.width_px, CV_8UC1, cv::Scalar(7)), sampled = roi.clone();
  render_camera(m, tex, p, 11, full);
  render_camera(m, tex, p, 11, roi, 240, 480);
  EXPECT_EQ(cv::norm(full.rowRange(240, 480), roi.rowRange(240, 480), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(roi.rowRange(0, 240) != 7), 0);  // rows outside the range untouched
  const std::vector<int> rows = {479, 400, 301, 250};
  render_camera_rows(m, tex, p, 11, sampled, rows);
  for (int v = 0; v < m.height_px; ++v) {
    const bool listed = std::find(rows.begin(), rows.end(), v) != rows.end();
    const cv::Mat expected = listed ? full.row(v) : cv::Mat(1, m.width_px, CV_8UC1, cv::Scalar(7));
    EXPECT_EQ(cv::norm(sampled.row(v), expected, cv::NORM_INF), 0.0) << "row " << v;
  }
}

TEST(CameraRender, BadRowRangesAreRejected) {
  const CameraModel m = default_camera();
  cv::Mat img;
  const BodyPose p = pose_on_tape(1.0, 0.0, 0.0);
  EXPECT_THROW(render_camera(m, e2e_texture(), p, 1, img, 0, 481), std::invalid_argument);
  EXPECT_THROW(render_camera(m, e2e_texture(), p, 1, img, 300, 300), std::invalid_argument);
  EXPECT_THROW(render_camera(m, e2e_texture(), p, 1, img, -1, 10), std::invalid_argument);
  const std::vector<int> rows = {480};
  EXPECT_THROW(render_camera_rows(m, e2e_texture(), p, 1, img, rows), std::invalid_argument);
}

TEST(FloorTexture, DrawsTapeGapBaffleAndNothingStanding) {
  const FloorTexture& tex = e2e_texture();
  const Course& c = e2e_course();
  const Track& t = *c.track;
  const auto& st = tex.style();
  EXPECT_EQ(tex.gray_at(t.point_at(1.0)), st.tape_gray);
  const auto& gap = t.gaps.front();
  EXPECT_GT(tex.gray_at(t.point_at((gap.from_m + gap.to_m) / 2)), kLightAbove);  // tape absent in the gap
  EXPECT_EQ(tex.gray_at(t.point_at(gap.from_m - 0.01)), st.tape_gray);
  EXPECT_EQ(tex.gray_at(t.point_at(gap.to_m + 0.01)), st.tape_gray);
  const auto& baffle = t.baffles.front();
  const double mid = (baffle.from_m + baffle.to_m) / 2;
  EXPECT_EQ(tex.gray_at(t.point_at(mid)), st.board_gray);
  // The board's full width covers the floor beside the tape too.
  const Vec2 n = rotate({0.0, 1.0}, t.heading_at(mid));
  EXPECT_EQ(tex.gray_at(t.point_at(mid) + (baffle.width_m / 2 - 0.01) * n), st.board_gray);
  EXPECT_GT(tex.gray_at(t.point_at(mid) + (baffle.width_m / 2 + 0.01) * n), kLightAbove);
  // A square corner: the tape fills the corner point's outer square.
  const Vec2 corner = t.points_m[1];
  EXPECT_EQ(tex.gray_at(corner + Vec2{0.04, 0.04}), st.tape_gray);
  // Grout on a tile edge; walls and the platform are not drawn (they stand up from the floor).
  EXPECT_EQ(tex.gray_at({3.0, 2.0}), st.grout_gray);
  EXPECT_GT(tex.gray_at({(c.walls[0].from_m.x + c.walls[0].to_m.x) / 2 + 0.05, c.walls[0].from_m.y}),
            kLightAbove);
  EXPECT_GT(tex.gray_at(c.platform->center_m + Vec2{0.1, 0.15}), kLightAbove);
  EXPECT_GT(tex.gray_at({-0.2, 1.2}), kLightAbove);  // the surround: more tiles
  EXPECT_EQ(tex.gray_at({-st.surround_m - 0.1, 1.0}), st.background_gray);
}

TEST(CameraRender, SampleFramesWriteAsPng) {
  // Frames the lead can look at: build-dir/camera_samples/*.png (and a check that they round-trip).
  const CameraModel m = default_camera();
  const std::filesystem::path dir = std::filesystem::path(S2D_BINARY_DIR) / "camera_samples";
  std::filesystem::create_directories(dir);
  const Track& t = *e2e_course().track;
  const std::pair<const char*, BodyPose> frames[] = {
      {"straight", pose_on_tape(1.0, 0.0, 0.0)},
      {"gap", pose_on_tape(t.gaps.front().from_m - 0.6, 0.0, 0.0)},
      {"corner", pose_on_tape(t.arclength_m[2] - 0.6, 0.0, 0.0)},
  };
  cv::Mat img;
  for (const auto& [name, pose] : frames) {
    render_camera(m, e2e_texture(), pose, 1, img);
    const std::string path = (dir / (std::string(name) + ".png")).string();
    ASSERT_TRUE(cv::imwrite(path, img)) << path;
    EXPECT_EQ(cv::norm(cv::imread(path, cv::IMREAD_GRAYSCALE), img, cv::NORM_INF), 0.0);
  }
}

}  // namespace
}  // namespace s2d
