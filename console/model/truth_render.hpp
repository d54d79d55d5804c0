// A simulated trial's video frame drawn from one ground-truth sample: a side view along the stair's
// climb axis (the L1/L2/L3 profile, the body box at its height and pitch, the legs and feet, the top
// level's far edge marked) and a top view of the course (walls, obstacle, platform, tape, the body
// footprint at its yaw, the feet), side by side, with the trial time and nothing else: it is what a
// blind coder watches. The scene is immutable (built once per trial); a frame is a function of
// (scene, layout, sample). The view transforms are public so a test predicts where a foot must be.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "shared/course/course.hpp"
#include "shared/math/vec2.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::console {

// What the render needs besides the course: the robot's standing geometry (robot.json body).
struct RobotShape {
  double body_length_m = 0.70;    // box drawn for the trunk, along body x
  double body_width_m = 0.31;     // along body y
  double body_height_m = 0.11;    // along body z, centred on the body origin
  double foot_span_x_m = 0.36;    // front row to rear row
  double foot_row_y_m = 0.142;    // each foot's lateral offset from the body's centre line
  double foot_radius_m = 0.022;
};

struct RenderScene {
  Course course;
  RobotShape robot;
};

struct PixelPoint {
  double x = 0;  // px from the frame's left
  double y = 0;  // px from the frame's top
};

// World (u, v) in metres to frame pixels: u to the right, v up, uniform scale.
struct ViewTransform {
  double u0_m = 0;        // u at pixel column left_px
  double v0_m = 0;        // v at pixel row bottom_px
  double px_per_m = 1;
  double left_px = 0;
  double bottom_px = 0;
  PixelPoint to_px(double u_m, double v_m) const {
    return {left_px + (u_m - u0_m) * px_per_m, bottom_px - (v_m - v0_m) * px_per_m};
  }
};

// The side view's horizontal axis: distance along the climb direction (climb side toward the
// platform's centre), m from the platform's centre; world x from 0 on a course without a platform.
struct SideAxis {
  Vec2 origin_m{0, 0};
  Vec2 direction{1, 0};  // unit, world frame
  double along_m(Vec2 p) const { return dot(p - origin_m, direction); }
};

struct RenderLayout {
  int width_px = 960;   // two 480 x 360 views side by side
  int height_px = 360;
  int view_width_px = 480;
  SideAxis side_axis;
  ViewTransform side;   // (along_m, z_m) -> px, left half
  ViewTransform top;    // (world x, world y) -> px, right half
  double far_edge_along_m = 0;  // the top level's far edge on the side axis (platform only)
};

// Fixed for the trial (the views do not pan): the side view spans the approach and the platform,
// the top view the whole floor.
RenderLayout render_layout(const Course& course);

// Colours (RGBA), so a test can check what it predicts.
inline constexpr std::uint8_t kFrontFootRgb[3] = {235, 110, 20};  // FR, FL
inline constexpr std::uint8_t kRearFootRgb[3] = {30, 110, 230};   // RR, RL

// Whether the sample carries where each foot stands (NaN in a trial recorded before the store kept it).
bool has_foot_positions(const TruthSample& g);

// The parts of a frame that do not move (course, levels, far edge, captions), drawn once per trial.
std::vector<std::uint8_t> render_background(const RenderScene& scene, const RenderLayout& layout);

// Draws the frame for `g` over `background` into `rgba` (width * height * 4 bytes): the robot, its
// feet (front pair kFrontFootRgb, rear pair kRearFootRgb, a dot centred where the foot stands) and the
// time readout "t = <g.t_s> s". Without foot positions the feet are drawn hollow under the hips and
// the frame says "no foot positions recorded".
void render_truth_frame(const RenderScene& scene, const RenderLayout& layout,
                        const std::vector<std::uint8_t>& background, const TruthSample& g,
                        std::vector<std::uint8_t>& rgba);

}  // namespace s2d::console
