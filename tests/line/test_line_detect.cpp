// The line pipeline on rendered camera frames of the shipped course: offsets and slopes against the
// camera geometry, exposure changes, the empty floor, the gap and the baffle, and the corners (side and
// distance against the course geometry; the floor model against the camera's).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/sim/camera/render_camera.hpp"
#include "shared/core/error.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

using testing::default_camera;
using testing::e2e_course;
using testing::e2e_texture;
using testing::pose_on_tape;

// Where the tape's centre line crosses image row v, from the geometry alone: the tape points near the
// robot projected, and the crossing interpolated. Nothing if the tape does not cross that row.
std::optional<cv::Point2d> tape_crossing(const CameraModel& m, const BodyPose& p, double v, double s_from,
                                         double s_to) {
  const Track& t = *e2e_course().track;
  std::optional<cv::Point2d> prev;
  for (double s = s_from; s <= s_to; s += 0.002) {
    const auto px = project_floor_point(m, p, t.point_at(s));
    if (px && prev && (prev->y - v) * (px->y - v) <= 0 && prev->y != px->y) {
      const double a = (v - prev->y) / (px->y - prev->y);
      return cv::Point2d(prev->x + a * (px->x - prev->x), v);
    }
    prev = px;
  }
  return std::nullopt;
}

struct Expected {
  double offset;
  double slope;
};

// The offset and slope the pipeline should report for a straight stretch of tape in view.
Expected expected_line(const CameraModel& m, const BodyPose& p, const LinePipelineParams& lp, double s_from,
                       double s_to) {
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  const double v_la = first + lp.lookahead_fraction * (last - 1 - first);
  const auto a = tape_crossing(m, p, v_la, s_from, s_to), b = tape_crossing(m, p, v_la + 60.0, s_from, s_to);
  EXPECT_TRUE(a && b);
  if (!a || !b) return {0, 0};
  return {-(a->x - (m.width_px - 1) / 2.0) / (m.width_px / 2.0), (b->x - a->x) / (b->y - a->y)};
}

LineMeasurement detect_at(const BodyPose& p, std::uint64_t seed, const LinePipelineParams& lp = {}) {
  cv::Mat img;
  render_camera(default_camera(), e2e_texture(), p, seed, img);
  return detect_line(img, lp);
}

// Segment 2 of the course runs 2 m west from (2.6, 0.8); at s = 1.0 m only that straight is in the ROI.
constexpr double kStraight_s = 1.0;

TEST(LineDetect, LateralOffsetsGiveTheSignAndAMonotoneMagnitude) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp;
  double previous = -2.0;
  std::uint64_t seed = 100;
  for (double lateral : {-0.15, -0.10, -0.05, 0.0, 0.05, 0.10, 0.15}) {
    SCOPED_TRACE(lateral);
    const BodyPose p = pose_on_tape(kStraight_s, lateral, 0.0);
    const LineMeasurement r = detect_at(p, ++seed);
    ASSERT_TRUE(r.valid) << to_string(r.status);
    const Expected e = expected_line(m, p, lp, kStraight_s - 0.2, kStraight_s + 1.2);
    EXPECT_NEAR(r.offset, e.offset, 0.01);
    EXPECT_NEAR(r.slope, e.slope, 0.02);
    if (lateral > 0) {  // tape to the left: + (turn left)
      EXPECT_GT(r.offset, 0.05);
    }
    if (lateral < 0) {
      EXPECT_LT(r.offset, -0.05);
    }
    if (lateral == 0) {
      EXPECT_NEAR(r.offset, 0.0, 0.01);
    }
    EXPECT_GT(r.offset, previous);
    previous = r.offset;
    EXPECT_GT(r.confidence, 0.8);
  }
}

// The image slope is not the heading error: pitched 35 deg down, the camera sees every floor line
// converge on its vanishing point, and a tape through the body origin turned by the heading stays nearly
// upright in the image. Slopes are checked against the geometry; the offset carries the sign.
TEST(LineDetect, HeadingErrorsGiveTheSignAndAMonotoneOffset) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp;
  double previous_offset = 1e9;
  std::uint64_t seed = 200;
  for (double heading_deg : {-12.0, -6.0, 0.0, 6.0, 12.0}) {
    SCOPED_TRACE(heading_deg);
    const BodyPose p = pose_on_tape(kStraight_s, 0.0, deg_to_rad(heading_deg));
    const LineMeasurement r = detect_at(p, ++seed);
    ASSERT_TRUE(r.valid) << to_string(r.status);
    const Expected e = expected_line(m, p, lp, kStraight_s - 0.2, kStraight_s + 1.2);
    EXPECT_NEAR(r.offset, e.offset, 0.01);
    EXPECT_NEAR(r.slope, e.slope, 0.02);
    // Turned left of the tape: it runs off to the right ahead, so the robot should turn right.
    if (heading_deg > 0) {
      EXPECT_LT(r.offset, -0.05);
    }
    if (heading_deg < 0) {
      EXPECT_GT(r.offset, 0.05);
    }
    EXPECT_LT(r.offset, previous_offset);
    previous_offset = r.offset;
  }
}

TEST(LineDetect, PerspectiveMakesAParallelTapeLeanTowardTheCentre) {
  // Tape parallel to the heading, 10 cm to the left: it converges on the vanishing point at the image
  // centre, so it leans right going up (negative slope) although the heading error is zero.
  const BodyPose p = pose_on_tape(kStraight_s, 0.10, 0.0);
  const LineMeasurement r = detect_at(p, 7);
  ASSERT_TRUE(r.valid);
  EXPECT_GT(r.offset, 0.1);
  EXPECT_LT(r.slope, -0.1);
  const Expected e = expected_line(default_camera(), p, {}, kStraight_s - 0.2, kStraight_s + 1.2);
  EXPECT_NEAR(r.slope, e.slope, 0.02);
}

TEST(LineDetect, ExposureChangesDoNotMoveTheLine) {
  cv::Mat img, scaled;
  const BodyPose p = pose_on_tape(kStraight_s, 0.07, deg_to_rad(5));
  render_camera(default_camera(), e2e_texture(), p, 5, img);
  const LineMeasurement ref = detect_line(img, {});
  ASSERT_TRUE(ref.valid);
  for (double gain : {0.5, 0.75, 1.2}) {
    SCOPED_TRACE(gain);
    img.convertTo(scaled, CV_8U, gain);
    const LineMeasurement r = detect_line(scaled, {});
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.offset, ref.offset, 0.01);
    EXPECT_NEAR(r.slope, ref.slope, 0.02);
    EXPECT_NEAR(r.floor_gray, gain * ref.floor_gray, 2.0);  // the threshold follows the exposure
  }
}

TEST(LineDetect, EmptyFloorDarkAndFlatImagesGiveNoLine) {
  const Course& c = e2e_course();
  // On the floor's open east part, facing east: make sure no tape is in view, then look.
  const BodyPose p{3.0, 2.0, testing::kBodyHeight_m, 0.0, 0.0, 0.0};
  const Track& t = *c.track;
  const int roi_first = line_roi_rows(default_camera().height_px, {}).first;
  for (double s = t.begin_m; s <= t.end_m; s += 0.01) {
    const auto px = project_floor_point(default_camera(), p, t.point_at(s));
    ASSERT_FALSE(px && px->y >= roi_first - 5) << s;
  }
  const LineMeasurement r = detect_at(p, 3);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.status, LineStatus::too_few_rows);
  EXPECT_EQ(r.rows_used, 0);  // not even grout lines pass for tape

  const LineMeasurement dark = detect_line(cv::Mat(480, 640, CV_8UC1, cv::Scalar(30)), {});
  EXPECT_FALSE(dark.valid);
  EXPECT_EQ(dark.status, LineStatus::low_contrast);
  EXPECT_FALSE(detect_line(cv::Mat(480, 640, CV_8UC1, cv::Scalar(180)), {}).valid);
}

TEST(LineDetect, TheBaffleHidesTheLine) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp;
  const Track& t = *e2e_course().track;
  const auto& baffle = t.baffles.front();
  const double heading = t.heading_at((baffle.from_m + baffle.to_m) / 2);
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  // Stand on the baffle's line, facing along it, where the whole ROI looks at the board: found from the
  // geometry (the ROI's nearest and farthest floor points on the centre column).
  std::optional<BodyPose> covered;
  for (double back = 0.0; back < 1.5 && !covered; back += 0.005) {
    const Vec2 at = t.point_at(baffle.from_m) - back * unit_from_yaw(heading);
    const BodyPose p{at.x, at.y, testing::kBodyHeight_m, 0.0, 0.0, heading};
    const auto near = image_to_floor(m, p, {m.cx_px(), last - 1.0}),
               far = image_to_floor(m, p, {m.cx_px(), first * 1.0});
    if (!near || !far) continue;
    const double s_near = t.project(*near), s_far = t.project(*far);
    if (s_near > baffle.from_m + 0.01 && s_far < baffle.to_m - 0.01) covered = p;
  }
  ASSERT_TRUE(covered.has_value()) << "the ROI is longer than the baffle";
  const LineMeasurement r = detect_at(*covered, 4);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.rows_used, 0);  // the mid-grey board is not tape

  // Approaching it, the tape still shows below the board's near edge.
  BodyPose before = *covered;
  before.x_m -= 0.2 * std::cos(heading);
  before.y_m -= 0.2 * std::sin(heading);
  const LineMeasurement approach = detect_at(before, 5);
  EXPECT_TRUE(approach.valid) << to_string(approach.status);
  EXPECT_NEAR(approach.offset, 0.0, 0.03);
}

TEST(LineDetect, TheGapIsBridged) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp;
  const Track& t = *e2e_course().track;
  const auto& gap = t.gaps.front();
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  std::vector<int> rows;
  line_sample_rows(m.height_px, lp, rows);
  int poses = 0, gap_on_sampled_row = 0;
  std::uint64_t seed = 300;
  // Every position from which the gap is inside the ROI, on the segment that contains it.
  double segment_start = 0.0;  // arc length where the straight holding the gap begins
  for (double s : t.arclength_m)
    if (s <= gap.from_m) segment_start = s;
  for (double s = segment_start + 0.001; s < gap.from_m; s += 0.01) {
    const BodyPose p = pose_on_tape(s, 0.0, 0.0);
    const auto g0 = project_floor_point(m, p, t.point_at(gap.from_m)),
               g1 = project_floor_point(m, p, t.point_at(gap.to_m));
    if (!g0 || !g1 || g1->y < first || g0->y > last - 1) continue;
    ++poses;
    SCOPED_TRACE(s);
    const LineMeasurement r = detect_at(p, ++seed);
    EXPECT_TRUE(r.valid) << to_string(r.status);
    EXPECT_NEAR(r.offset, 0.0, 0.02);
    for (int v : rows)
      if (v <= g0->y && v >= g1->y) {
        ++gap_on_sampled_row;
        EXPECT_LT(r.rows_used, r.rows_sampled);  // that row saw no tape...
        break;
      }
  }
  EXPECT_GT(poses, 10);
  EXPECT_GT(gap_on_sampled_row, 2);  // ...and the line was still found
}

// The pipeline's floor model calibrated for the camera and the body height the test renders at.
LinePipelineParams calibrated(double body_height_m = testing::kBodyHeight_m) {
  const CameraModel m = default_camera();
  LinePipelineParams lp;
  lp.camera_height_m = body_height_m + m.position_m[2];
  lp.camera_ahead_m = m.position_m[0];
  lp.camera_pitch_down_deg = m.pitch_down_deg;
  lp.camera_hfov_deg = m.hfov_deg;
  return lp;
}

bool turns_left(const Track& t, std::size_t i) {  // heading change at point i
  return cross(t.points_m[i] - t.points_m[i - 1], t.points_m[i + 1] - t.points_m[i]) > 0;
}

TEST(LineDetect, TheFloorModelMatchesTheCameraGeometry) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp = calibrated();
  const BodyPose level{0.0, 0.0, testing::kBodyHeight_m, 0.0, 0.0, 0.0};  // world = body frame
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  int checked = 0;
  for (int v = first; v < last; v += 37)
    for (int u = 0; u < m.width_px; u += 91) {
      const auto truth = image_to_floor(m, level, {static_cast<double>(u), static_cast<double>(v)});
      ASSERT_TRUE(truth.has_value());
      double x = 0, y = 0;
      ASSERT_TRUE(line_floor_point(lp, m.width_px, m.height_px, u, v, x, y));
      EXPECT_NEAR(x, truth->x, 1e-3) << u << "," << v;
      EXPECT_NEAR(y, truth->y, 1e-3) << u << "," << v;
      ++checked;
    }
  EXPECT_GT(checked, 20);
  double x = 0, y = 0;
  EXPECT_FALSE(line_floor_point(lp, m.width_px, m.height_px, 320, -300, x, y));  // above the horizon
}

TEST(LineDetect, ShippedCalibrationMatchesTheRobot) {
  // params.json's floor model is the camera of robot.json on a body at its standing height.
  std::ifstream pf(std::string(S2D_ASSETS_DIR) + "/params.json"),
      rf(std::string(S2D_ASSETS_DIR) + "/robot.json");
  const auto params = nlohmann::json::parse(pf), robot = nlohmann::json::parse(rf);
  const LinePipelineParams lp =
      parse_line_pipeline_params(JsonObject(params["line_pipeline"], "params.json", "line_pipeline"));
  const auto& cam = robot["camera"];
  EXPECT_NEAR(lp.camera_height_m,
              robot["body"]["standing_height_m"].get<double>() + cam["position_m"][2].get<double>(), 1e-9);
  EXPECT_NEAR(lp.camera_ahead_m, cam["position_m"][0].get<double>(), 1e-9);
  EXPECT_NEAR(lp.camera_pitch_down_deg, cam["pitch_down_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(lp.camera_hfov_deg, cam["hfov_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(cam["position_m"][1].get<double>(), 0.0, 1e-9);  // the model puts it on the centre line
}

TEST(LineDetect, TheLineOnTheFloorGivesLateralPlaceAndHeading) {
  const LinePipelineParams lp = calibrated();
  std::uint64_t seed = 500;
  for (double lateral : {-0.08, 0.0, 0.06})
    for (double heading_deg : {-8.0, 0.0, 5.0}) {
      SCOPED_TRACE(fmt::format("lateral {} heading {}", lateral, heading_deg));
      const LineMeasurement r =
          detect_at(pose_on_tape(kStraight_s, lateral, deg_to_rad(heading_deg)), ++seed, lp);
      ASSERT_TRUE(r.valid);
      EXPECT_FALSE(r.corner);
      // Turned left of the tape by h, the tape runs off to the right by h.
      EXPECT_NEAR(rad_to_deg(r.heading_rad), -heading_deg, 1.0);
      EXPECT_NEAR(r.lateral_m, lateral, 0.01);
      EXPECT_GT(r.stem_length_m, 0.25);
    }
}

TEST(LineDetect, CornersAreReportedWithTheirSideAndDistance) {
  const Track& t = *e2e_course().track;
  const LinePipelineParams lp = calibrated();
  int lefts = 0, rights = 0;
  std::uint64_t seed = 400;
  for (std::size_t i = 1; i + 1 < t.points_m.size(); ++i) {
    if (t.arclength_m[i] - t.arclength_m[i - 1] < 0.9) continue;  // the robot stands on the incoming straight
    const int side = turns_left(t, i) ? 1 : -1;
    (side > 0 ? lefts : rights)++;
    for (double ahead : {0.55, 0.65, 0.75}) {
      SCOPED_TRACE(fmt::format("corner {} at {} m", i, ahead));
      const LineMeasurement r = detect_at(pose_on_tape(t.arclength_m[i] - ahead, 0.0, 0.0), ++seed, lp);
      ASSERT_TRUE(r.corner);
      EXPECT_EQ(r.corner_side, side);
      EXPECT_NEAR(r.corner_ahead_m, ahead, 0.02);
      EXPECT_NEAR(r.corner_lateral_m, 0.0, 0.02);
      // The stem below the corner is the line: not pulled into the turn.
      if (r.valid) {
        EXPECT_NEAR(r.offset, 0.0, 0.03);
      }
    }
    // Off the tape's centre and turned, the corner is still where the geometry puts it.
    const BodyPose skewed = pose_on_tape(t.arclength_m[i] - 0.7, 0.05, deg_to_rad(5.0));
    const LineMeasurement r = detect_at(skewed, ++seed, lp);
    const Vec2 corner_body = world_to_body({{skewed.x_m, skewed.y_m}, skewed.yaw_rad}, t.points_m[i]);
    ASSERT_TRUE(r.corner) << i;
    EXPECT_EQ(r.corner_side, side);
    EXPECT_NEAR(r.corner_ahead_m, corner_body.x, 0.03);
    EXPECT_NEAR(r.corner_lateral_m, corner_body.y, 0.03);
    // Beyond the ROI's far edge (0.8 m) the corner is not yet in view.
    EXPECT_FALSE(detect_at(pose_on_tape(t.arclength_m[i] - 0.95, 0.0, 0.0), ++seed, lp).corner) << i;
  }
  EXPECT_GT(lefts, 0);
  EXPECT_GT(rights, 0);
}

// Standing on a corner of the zigzag facing its short next leg (0.54 m, all of it under the camera's
// blind zone), the corner at its far end is in view: what lets the follower take the U-turns.
TEST(LineDetect, AfterTurningOntoAShortLegTheNextCornerIsInView) {
  const Track& t = *e2e_course().track;
  const LinePipelineParams lp = calibrated();
  int checked = 0;
  std::uint64_t seed = 600;
  for (std::size_t i = 1; i + 2 < t.points_m.size(); ++i) {
    const double leg = t.arclength_m[i + 1] - t.arclength_m[i];
    if (leg > 0.7) continue;
    const int side = turns_left(t, i + 1) ? 1 : -1;
    for (const auto& [along, turned_deg] :
         {std::pair{0.0, 0.0}, {0.04, -5.0}, {0.04, 5.0}, {0.0, 10.0 * side}}) {
      SCOPED_TRACE(fmt::format("corner {} at {} m, turned {}", i + 1, along, turned_deg));
      const BodyPose p = pose_on_tape(t.arclength_m[i] + 0.001 + along, 0.0, deg_to_rad(turned_deg));
      const LineMeasurement r = detect_at(p, ++seed, lp);
      EXPECT_FALSE(r.valid);  // no stem: the leg itself is out of view
      ASSERT_TRUE(r.corner);
      EXPECT_EQ(r.corner_side, side);
      const Vec2 corner_body = world_to_body({{p.x_m, p.y_m}, p.yaw_rad}, t.points_m[i + 1]);
      // A sideways run slanted by the robot's turn spreads over more rows: a coarser distance.
      EXPECT_NEAR(r.corner_ahead_m, corner_body.x, turned_deg == 0.0 ? 0.02 : 0.04);
      ++checked;
    }
  }
  EXPECT_GT(checked, 8);
}

TEST(LineDetect, SampledRowsAloneGiveTheSameMeasurement) {
  const CameraModel m = default_camera();
  const LinePipelineParams lp;
  std::vector<int> rows;
  line_sample_rows(m.height_px, lp, rows);
  ASSERT_EQ(static_cast<int>(rows.size()), lp.sample_rows);
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  for (int v : rows) {
    EXPECT_GE(v, first);
    EXPECT_LT(v, last);
  }
  BodyPose p = pose_on_tape(kStraight_s, 0.04, deg_to_rad(-7));
  p.roll_rad = deg_to_rad(2.0);
  cv::Mat full, sparse(m.height_px, m.width_px, CV_8UC1, cv::Scalar(0));
  render_camera(m, e2e_texture(), p, 9, full);
  render_camera_rows(m, e2e_texture(), p, 9, sparse, rows);
  const LineMeasurement a = detect_line(full, lp), b = detect_line(sparse, lp);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.slope, b.slope);
  EXPECT_EQ(a.rows_used, b.rows_used);
  EXPECT_EQ(a.floor_gray, b.floor_gray);
}

TEST(LineDetect, WorkspaceIsReusedWithoutReallocation) {
  cv::Mat img;
  render_camera(default_camera(), e2e_texture(), pose_on_tape(kStraight_s, 0.0, 0.0), 1, img);
  LineWorkspace ws;
  const LinePipelineParams lp;
  detect_line(img, lp, ws);
  const double* data = ws.row_u.data();
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(detect_line(img, lp, ws).valid);
  EXPECT_EQ(ws.row_u.data(), data);
}

TEST(LineDetect, RejectsImagesOfTheWrongType) {
  EXPECT_THROW(detect_line(cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(detect_line(cv::Mat(480, 640, CV_8UC3), {}), std::invalid_argument);
}

nlohmann::json pipeline_json() {
  return nlohmann::json::parse(R"({"roi_top_fraction": 0.5, "sample_rows": 24, "lookahead_fraction": 0.3,
    "dark_ratio": 0.5, "min_contrast_gray": 50, "min_run_px": 4, "max_run_fraction": 0.8, "min_rows": 6,
    "max_gap_rows": 4, "tape_width_m": 0.1, "sideways_width_ratio": 2.0, "min_corner_rows": 2,
    "camera_height_m": 0.37, "camera_ahead_m": 0.3, "camera_pitch_down_deg": 35, "camera_hfov_deg": 70})");
}

std::string pipeline_error(const nlohmann::json& j) {
  try {
    parse_line_pipeline_params(JsonObject(j, "params.json", "line.pipeline"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LinePipelineParams, ParsedAndValidatedNamingTheField) {
  const LinePipelineParams p =
      parse_line_pipeline_params(JsonObject(pipeline_json(), "params.json", "line.pipeline"));
  EXPECT_EQ(p.sample_rows, 24);
  EXPECT_DOUBLE_EQ(p.dark_ratio, 0.5);
  const std::pair<const char*, nlohmann::json> bad[] = {{"roi_top_fraction", 1.0},
                                                        {"sample_rows", 1},
                                                        {"dark_ratio", 0.0},
                                                        {"min_contrast_gray", 300},
                                                        {"max_run_fraction", 0.0},
                                                        {"lookahead_fraction", 1.5},
                                                        {"min_rows", 30},
                                                        {"max_gap_rows", -1},
                                                        {"tape_width_m", 0.0},
                                                        {"sideways_width_ratio", 1.0},
                                                        {"min_corner_rows", 25},
                                                        {"camera_height_m", -0.1},
                                                        {"camera_pitch_down_deg", 90.0},
                                                        {"camera_hfov_deg", 180.0},
                                                        {"camera_ahead_m", "far"}};
  for (const auto& [key, value] : bad) {
    SCOPED_TRACE(key);
    auto j = pipeline_json();
    j[key] = value;
    EXPECT_NE(pipeline_error(j).find(std::string("line.pipeline.") + key), std::string::npos)
        << pipeline_error(j);
  }
  const nlohmann::json all = pipeline_json();
  for (const auto& [key, _] : all.items()) {
    auto missing = pipeline_json();
    missing.erase(key);
    EXPECT_NE(pipeline_error(missing).find("missing"), std::string::npos) << key;
  }
  auto j = pipeline_json();
  j.erase("min_run_px");
  EXPECT_NE(pipeline_error(j).find("min_run_px"), std::string::npos);
  j = pipeline_json();
  j["roi_top"] = 0.5;
  EXPECT_NE(pipeline_error(j).find("line.pipeline.roi_top"), std::string::npos);
}

}  // namespace
}  // namespace s2d
