// Where the camera is and what it sees of the floor plane z = 0: the floor-to-image homography
// H = K [r1 r2 t] and its inverse, for the renderer and for tests and the line follower's metric output.
//
// Frames: world x east, y north, z up; body x forward, y left, z up; camera (OpenCV) x right, y down,
// z along the optical axis. Attitude in the Unitree convention, which is the right-hand rule about the
// body axes: positive pitch = nose DOWN (rotation about +y, which points left), positive roll = right
// side DOWN (rotation about +x), yaw CCW from +x. R_world_body = Rz(yaw) * Ry(pitch) * Rx(roll).
// A consequence the tests check: with roll > 0 the camera's right side drops, so the scene in the
// image turns counter-clockwise: a floor line across the view is higher (smaller v) at its right end.
#pragma once
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <optional>

#include "agent/sim/camera/camera_model.hpp"
#include "shared/math/vec2.hpp"

namespace s2d {

// The body's full pose as the simulator knows it.
struct BodyPose {
  double x_m = 0.0;  // body origin, world frame
  double y_m = 0.0;
  double z_m = 0.0;        // body origin height above the floor
  double roll_rad = 0.0;   // + right side down
  double pitch_rad = 0.0;  // + nose down
  double yaw_rad = 0.0;    // CCW from world +x
};

struct CameraPose {
  cv::Matx33d R_world_camera;  // columns: camera x, y, z axes in world coordinates
  cv::Vec3d center_world_m;    // optical centre
};

cv::Matx33d camera_intrinsics(const CameraModel& model);
cv::Matx33d body_to_world_rotation(const BodyPose& pose);
CameraPose camera_pose(const CameraModel& model, const BodyPose& pose);

// Maps floor points (world x, y in metres, homogeneous) to image pixels. Only points in front of the
// camera (positive third component) are really seen; the rest are behind it.
cv::Matx33d floor_homography(const CameraModel& model, const BodyPose& pose);

// The pixel where a floor point appears, or nothing if it is behind the camera or outside the image.
std::optional<cv::Point2d> project_floor_point(const CameraModel& model, const BodyPose& pose, Vec2 world_xy);

// The floor point seen at a pixel, or nothing if that pixel looks at or above the horizon.
std::optional<Vec2> image_to_floor(const CameraModel& model, const BodyPose& pose, cv::Point2d pixel);

// The horizon as a line in the image: a pixel (u, v) looks below the horizon (at the floor) exactly
// when a*u + b*v + c < 0. The coefficients are the world-z component of the pixel's viewing ray.
cv::Vec3d horizon_coefficients(const CameraModel& model, const BodyPose& pose);

}  // namespace s2d
