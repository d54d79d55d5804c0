#include "agent/sim/camera/camera_geometry.hpp"

#include <cmath>
#include <opencv2/core.hpp>  // Matx::inv

namespace s2d {
namespace {

cv::Matx33d rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, c, -s, 0, s, c};
}
cv::Matx33d rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, 0, s, 0, 1, 0, -s, 0, c};
}
cv::Matx33d rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

// Camera axes in the body frame before the downward tilt: x right = -body y, y down = -body z,
// optical axis = body x. Columns are the camera axes.
const cv::Matx33d kBodyFromCameraUntilted{0, 0, 1, -1, 0, 0, 0, -1, 0};

}  // namespace

cv::Matx33d camera_intrinsics(const CameraModel& m) {
  return {m.fx_px(), 0, m.cx_px(), 0, m.fy_px(), m.cy_px(), 0, 0, 1};
}

cv::Matx33d body_to_world_rotation(const BodyPose& p) {
  return rot_z(p.yaw_rad) * rot_y(p.pitch_rad) * rot_x(p.roll_rad);
}

CameraPose camera_pose(const CameraModel& m, const BodyPose& p) {
  const cv::Matx33d R_wb = body_to_world_rotation(p);
  // Tilting the optical axis down is a positive rotation about body +y (same sense as nose-down pitch).
  const cv::Matx33d R_bc = rot_y(deg_to_rad(m.pitch_down_deg)) * kBodyFromCameraUntilted;
  const cv::Vec3d mount(m.position_m[0], m.position_m[1], m.position_m[2]);
  return {R_wb * R_bc, cv::Vec3d(p.x_m, p.y_m, p.z_m) + R_wb * mount};
}

cv::Matx33d floor_homography(const CameraModel& m, const BodyPose& p) {
  const CameraPose c = camera_pose(m, p);
  const cv::Matx33d R_cw = c.R_world_camera.t();
  const cv::Vec3d t = -(R_cw * c.center_world_m);
  // A floor point (X, Y, 0) in camera coordinates is X*r1 + Y*r2 + t.
  const cv::Matx33d Rt{R_cw(0, 0), R_cw(0, 1), t[0],       R_cw(1, 0), R_cw(1, 1),
                       t[1],       R_cw(2, 0), R_cw(2, 1), t[2]};
  return camera_intrinsics(m) * Rt;
}

std::optional<cv::Point2d> project_floor_point(const CameraModel& m, const BodyPose& p, Vec2 w) {
  const cv::Vec3d h = floor_homography(m, p) * cv::Vec3d(w.x, w.y, 1.0);
  if (h[2] <= 1e-9) return std::nullopt;
  const cv::Point2d px(h[0] / h[2], h[1] / h[2]);
  if (px.x < -0.5 || px.y < -0.5 || px.x >= m.width_px - 0.5 || px.y >= m.height_px - 0.5)
    return std::nullopt;
  return px;
}

std::optional<Vec2> image_to_floor(const CameraModel& m, const BodyPose& p, cv::Point2d px) {
  const CameraPose c = camera_pose(m, p);
  if (c.center_world_m[2] <= 0.0) return std::nullopt;
  const cv::Vec3d ray = c.R_world_camera * (camera_intrinsics(m).inv() * cv::Vec3d(px.x, px.y, 1.0));
  if (ray[2] >= -1e-12) return std::nullopt;
  const double lambda = -c.center_world_m[2] / ray[2];
  return Vec2{c.center_world_m[0] + lambda * ray[0], c.center_world_m[1] + lambda * ray[1]};
}

cv::Vec3d horizon_coefficients(const CameraModel& m, const BodyPose& p) {
  const CameraPose c = camera_pose(m, p);
  const cv::Matx33d G = c.R_world_camera * camera_intrinsics(m).inv();
  return {G(2, 0), G(2, 1), G(2, 2)};
}

}  // namespace s2d
