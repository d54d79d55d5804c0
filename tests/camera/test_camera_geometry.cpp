// The floor-to-image geometry: a hand-computed view, the sense of every attitude angle (Unitree
// convention), the horizon, and the inverse mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

using testing::clean_camera;

// Level body at (1, 2) facing +x, origin 0.30 m above the floor.
BodyPose level_pose() {
  return {1.0, 2.0, 0.30, 0.0, 0.0, 0.0};
}

cv::Point2d must_project(const CameraModel& m, const BodyPose& p, Vec2 w) {
  const auto px = project_floor_point(m, p, w);
  EXPECT_TRUE(px.has_value()) << "(" << w.x << ", " << w.y << ") not in view";
  return px.value_or(cv::Point2d(-1, -1));
}

TEST(CameraGeometry, OpticalAxisMeetsTheFloorWhereTrigonometrySays) {
  const CameraModel m = clean_camera();
  const BodyPose p = level_pose();
  // Camera 0.35 m up and 0.30 m ahead of the origin, looking 35 deg down: the axis meets the floor
  // 0.35 / tan(35 deg) ahead of the camera, on the body's centre line.
  const double ahead = 0.30 + 0.35 / std::tan(deg_to_rad(35.0));
  const cv::Point2d px = must_project(m, p, {p.x_m + ahead, p.y_m});
  EXPECT_NEAR(px.x, m.cx_px(), 1e-6);
  EXPECT_NEAR(px.y, m.cy_px(), 1e-6);
  // A point 0.1 m to the robot's left at that distance appears left of centre by f * 0.1 / range.
  const double range = 0.35 / std::sin(deg_to_rad(35.0));
  const cv::Point2d left = must_project(m, p, {p.x_m + ahead, p.y_m + 0.1});
  EXPECT_NEAR(left.x, m.cx_px() - m.fx_px() * 0.1 / range, 1e-6);
  EXPECT_NEAR(left.y, m.cy_px(), 1e-6);
}

TEST(CameraGeometry, FacingNorthLooksNorth) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  p.yaw_rad = kPi / 2;
  const double ahead = 0.30 + 0.35 / std::tan(deg_to_rad(35.0));
  const cv::Point2d px = must_project(m, p, {p.x_m, p.y_m + ahead});
  EXPECT_NEAR(px.x, m.cx_px(), 1e-6);
  EXPECT_NEAR(px.y, m.cy_px(), 1e-6);
  // West is the robot's left: left of the image centre.
  EXPECT_LT(must_project(m, p, {p.x_m - 0.1, p.y_m + ahead}).x, m.cx_px());
}

TEST(CameraGeometry, YawLeftMovesTheSceneRight) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  const Vec2 target{p.x_m + 0.7, p.y_m};
  const double u0 = must_project(m, p, target).x;
  p.yaw_rad = deg_to_rad(5.0);  // CCW = turned left
  EXPECT_GT(must_project(m, p, target).x, u0 + 10.0);
  p.yaw_rad = deg_to_rad(-5.0);
  EXPECT_LT(must_project(m, p, target).x, u0 - 10.0);
}

TEST(CameraGeometry, NoseDownPitchMovesTheFloorUp) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  const Vec2 target{p.x_m + 0.7, p.y_m};
  const double v0 = must_project(m, p, target).y;
  p.pitch_rad = deg_to_rad(5.0);  // Unitree: + = nose down
  EXPECT_LT(must_project(m, p, target).y, v0 - 10.0);
  p.pitch_rad = deg_to_rad(-5.0);  // nose up (a climb)
  EXPECT_GT(must_project(m, p, target).y, v0 + 10.0);
}

TEST(CameraGeometry, RightSideDownRollRaisesTheRightOfTheView) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  // Two floor points at the same distance ahead, one left (+y body) and one right.
  const Vec2 left{p.x_m + 0.7, p.y_m + 0.15}, right{p.x_m + 0.7, p.y_m - 0.15};
  EXPECT_NEAR(must_project(m, p, left).y, must_project(m, p, right).y, 1e-9);
  p.roll_rad = deg_to_rad(8.0);  // Unitree: + = right side down
  EXPECT_LT(must_project(m, p, right).y, must_project(m, p, left).y - 5.0);
  p.roll_rad = deg_to_rad(-8.0);
  EXPECT_GT(must_project(m, p, right).y, must_project(m, p, left).y + 5.0);
}

TEST(CameraGeometry, HigherBodySeesAFloorPointLower) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  const Vec2 target{p.x_m + 0.7, p.y_m};
  const double v0 = must_project(m, p, target).y;
  p.z_m += 0.05;  // a steeper view of the same point
  EXPECT_GT(must_project(m, p, target).y, v0 + 5.0);
}

TEST(CameraGeometry, HorizonSitsWhereTheTiltSaysAndTiltsWithRoll) {
  const CameraModel m = clean_camera();
  BodyPose p = level_pose();
  p.pitch_rad = deg_to_rad(-30.0);  // nose up 30: the axis looks 5 deg down, the horizon is in view
  const double v_h = m.cy_px() - m.fy_px() * std::tan(deg_to_rad(5.0));
  const cv::Vec3d h = horizon_coefficients(m, p);
  EXPECT_NEAR(h[0], 0.0, 1e-12);  // no roll: a level horizon
  EXPECT_NEAR(h[1] * v_h + h[2], 0.0, 1e-9);
  EXPECT_FALSE(image_to_floor(m, p, {m.cx_px(), v_h - 1.0}).has_value());
  EXPECT_TRUE(image_to_floor(m, p, {m.cx_px(), v_h + 1.0}).has_value());
  // Right side down: the horizon's right end is higher (smaller v) than its left end.
  p.roll_rad = deg_to_rad(5.0);
  const cv::Vec3d hr = horizon_coefficients(m, p);
  const double v_left = -(hr[0] * 0.0 + hr[2]) / hr[1], v_right = -(hr[0] * (m.width_px - 1) + hr[2]) / hr[1];
  EXPECT_LT(v_right, v_left - 10.0);
}

TEST(CameraGeometry, ImageToFloorInvertsTheProjection) {
  const CameraModel m = clean_camera();
  BodyPose p{2.0, 1.5, 0.31, deg_to_rad(3.0), deg_to_rad(-4.0), deg_to_rad(120.0)};
  for (double u : {10.0, 200.0, 319.5, 630.0}) {
    for (double v : {200.0, 300.0, 479.0}) {
      const auto w = image_to_floor(m, p, {u, v});
      ASSERT_TRUE(w.has_value());
      const auto px = project_floor_point(m, p, *w);
      ASSERT_TRUE(px.has_value());
      EXPECT_NEAR(px->x, u, 1e-6);
      EXPECT_NEAR(px->y, v, 1e-6);
    }
  }
}

TEST(CameraGeometry, PointsBehindOrOutsideTheViewAreNotProjected) {
  const CameraModel m = clean_camera();
  const BodyPose p = level_pose();
  EXPECT_FALSE(project_floor_point(m, p, {p.x_m - 1.0, p.y_m}).has_value());        // behind
  EXPECT_FALSE(project_floor_point(m, p, {p.x_m + 0.7, p.y_m + 3.0}).has_value());  // far to the left
  EXPECT_FALSE(project_floor_point(m, p, {p.x_m + 0.35, p.y_m}).has_value());       // below the view
}

}  // namespace
}  // namespace s2d
