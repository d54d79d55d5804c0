#include "console/model/truth_render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace s2d::console {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMargin_px = 10;
constexpr int kSideFloorRow_px = 300;  // the floor line of the side view
constexpr int kTopCaption_px = 28;     // room above the top view for its caption

cv::Scalar rgb(int r, int g, int b) { return {double(r), double(g), double(b), 255.0}; }
cv::Scalar rgb(const std::uint8_t (&c)[3]) { return rgb(c[0], c[1], c[2]); }
cv::Point px(PixelPoint p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

const cv::Scalar kSky = rgb(236, 240, 244);
const cv::Scalar kFloor = rgb(205, 196, 180);
const cv::Scalar kInk = rgb(30, 30, 30);
const cv::Scalar kFarEdge = rgb(210, 20, 40);
const cv::Scalar kBody = rgb(90, 96, 104);
const cv::Scalar kBodyEdge = rgb(20, 20, 24);
const cv::Scalar kLeg = rgb(60, 60, 60);
const cv::Scalar kLegFar = rgb(150, 150, 150);
const cv::Scalar kWall = rgb(70, 50, 40);
const cv::Scalar kObstacle = rgb(150, 90, 50);
const cv::Scalar kTape = rgb(15, 15, 15);
const cv::Scalar kBaffle = rgb(185, 150, 95);

// Level i's fill, lighter to darker as it rises.
cv::Scalar level_fill(std::size_t i) {
  const int g = 185 - 30 * static_cast<int>(i);
  return rgb(g, g + 8, g + 18);
}

Vec2 climb_direction(Side s) {
  switch (s) {
    case Side::north: return {0, -1};
    case Side::south: return {0, 1};
    case Side::east: return {-1, 0};
    case Side::west: return {1, 0};
  }
  return {1, 0};
}

void fill_quad(cv::Mat& m, const std::array<PixelPoint, 4>& q, const cv::Scalar& fill, const cv::Scalar* edge) {
  std::array<cv::Point, 4> pts{px(q[0]), px(q[1]), px(q[2]), px(q[3])};
  cv::fillConvexPoly(m, pts.data(), 4, fill, cv::LINE_AA);
  if (edge) {
    const cv::Point* p = pts.data();
    const int n = 4;
    cv::polylines(m, &p, &n, 1, true, *edge, 1, cv::LINE_AA);
  }
}

// A box of size (lx, ly) at `c`, yawed, in the top view.
std::array<PixelPoint, 4> top_box(const ViewTransform& t, Vec2 c, double lx, double ly, double yaw) {
  std::array<PixelPoint, 4> q;
  const std::array<Vec2, 4> corners{Vec2{lx / 2, ly / 2}, Vec2{-lx / 2, ly / 2}, Vec2{-lx / 2, -ly / 2},
                                    Vec2{lx / 2, -ly / 2}};
  for (int i = 0; i < 4; ++i) {
    const Vec2 w = c + rotate(corners[i], yaw);
    q[i] = t.to_px(w.x, w.y);
  }
  return q;
}

void draw_tape(cv::Mat& m, const ViewTransform& t, const Track& tr) {
  const int width = std::max(2, static_cast<int>(std::lround(tr.width_m * t.px_per_m)));
  const double step = 0.02;
  for (double s = tr.begin_m; s < tr.end_m; s += step) {
    const double e = std::min(s + step, tr.end_m);
    if (!tr.tape_at(0.5 * (s + e))) continue;
    const Vec2 a = tr.point_at(s), b = tr.point_at(e);
    cv::line(m, px(t.to_px(a.x, a.y)), px(t.to_px(b.x, b.y)), tr.baffle_at(0.5 * (s + e)) ? kBaffle : kTape,
             width, cv::LINE_8);
  }
}

void draw_side_background(cv::Mat& m, const RenderScene& sc, const RenderLayout& l) {
  const ViewTransform& t = l.side;
  cv::rectangle(m, cv::Rect(0, 0, l.view_width_px, l.height_px), kSky, cv::FILLED);
  const double u_left = t.u0_m - kMargin_px / t.px_per_m;
  const double u_right = t.u0_m + (l.view_width_px - kMargin_px) / t.px_per_m;
  cv::rectangle(m, px(t.to_px(u_left, 0.0)), cv::Point(l.view_width_px - 1, l.height_px - 1), kFloor, cv::FILLED);
  if (const auto& pf = sc.course.platform) {
    for (std::size_t i = 0; i < pf->levels.size(); ++i) {
      const auto& lv = pf->levels[i];
      cv::rectangle(m, px(t.to_px(-lv.size_m / 2, lv.height_m)), px(t.to_px(lv.size_m / 2, 0.0)), level_fill(i),
                    cv::FILLED);
      const PixelPoint label = t.to_px(-lv.size_m / 2, lv.height_m);
      cv::putText(m, lv.name, px({label.x + 2, label.y + 13}), cv::FONT_HERSHEY_SIMPLEX, 0.38, kInk, 1,
                  cv::LINE_AA);
    }
    // The far edge of the top level: where an overshoot's front feet go over.
    // Dashed up to well above a standing body, so the robot never hides all of it; labelled at the top.
    const PixelPoint e0 = t.to_px(l.far_edge_along_m, pf->top_height_m());
    const PixelPoint e1 = t.to_px(l.far_edge_along_m, pf->top_height_m() + 0.65);
    for (double y = e1.y; y < e0.y; y += 8)
      cv::line(m, px({e0.x, y}), px({e0.x, std::min(y + 4, e0.y)}), kFarEdge, 2, cv::LINE_8);
    cv::putText(m, "far edge", px({e1.x - 30, e1.y - 6}), cv::FONT_HERSHEY_SIMPLEX, 0.4, kFarEdge, 1, cv::LINE_AA);
  }
  cv::line(m, px(t.to_px(u_left, 0.0)), px(t.to_px(u_right + 1.0, 0.0)), kInk, 1, cv::LINE_8);
  cv::putText(m, "side", {kMargin_px, l.height_px - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
}

void draw_top_background(cv::Mat& m, const RenderScene& sc, const RenderLayout& l) {
  const ViewTransform& t = l.top;
  const Course& c = sc.course;
  cv::rectangle(m, cv::Rect(l.view_width_px, 0, l.width_px - l.view_width_px, l.height_px), kSky, cv::FILLED);
  cv::rectangle(m, px(t.to_px(0, c.floor.size_y_m)), px(t.to_px(c.floor.size_x_m, 0)), kFloor, cv::FILLED);
  if (c.floor.tile_m > 0) {
    const cv::Scalar grid = rgb(192, 183, 167);
    for (double x = c.floor.tile_m; x < c.floor.size_x_m; x += c.floor.tile_m)
      cv::line(m, px(t.to_px(x, 0)), px(t.to_px(x, c.floor.size_y_m)), grid, 1);
    for (double y = c.floor.tile_m; y < c.floor.size_y_m; y += c.floor.tile_m)
      cv::line(m, px(t.to_px(0, y)), px(t.to_px(c.floor.size_x_m, y)), grid, 1);
  }
  if (c.platform) {
    for (std::size_t i = 0; i < c.platform->levels.size(); ++i) {
      const double h = c.platform->levels[i].size_m / 2;
      const Vec2 o = c.platform->center_m;
      cv::rectangle(m, px(t.to_px(o.x - h, o.y + h)), px(t.to_px(o.x + h, o.y - h)), level_fill(i), cv::FILLED);
      cv::rectangle(m, px(t.to_px(o.x - h, o.y + h)), px(t.to_px(o.x + h, o.y - h)), rgb(120, 125, 135), 1);
    }
  }
  if (c.track) draw_tape(m, t, *c.track);
  for (const Box& b : c.obstacles) {
    const cv::Scalar edge = kInk;
    fill_quad(m, top_box(t, b.center_m, b.size_x_m, b.size_y_m, b.yaw_rad), kObstacle, &edge);
  }
  for (const Wall& w : c.walls) {
    const int th = std::max(2, static_cast<int>(std::lround(w.thickness_m * t.px_per_m)));
    cv::line(m, px(t.to_px(w.from_m.x, w.from_m.y)), px(t.to_px(w.to_m.x, w.to_m.y)), kWall, th, cv::LINE_8);
  }
  cv::rectangle(m, px(t.to_px(0, c.floor.size_y_m)), px(t.to_px(c.floor.size_x_m, 0)), kInk, 1);
  cv::putText(m, "top", {l.view_width_px + kMargin_px, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
}

// Where the feet are drawn: as recorded, or (not recorded) under the hips on the terrain there.
struct DrawnFeet {
  std::array<Vec2, 4> xy_m;
  std::array<double, 4> z_m;
  bool recorded = true;
};

DrawnFeet feet_of(const RenderScene& sc, const TruthSample& g) {
  DrawnFeet f;
  f.recorded = has_foot_positions(g);
  const Pose2 pose{{g.x_m, g.y_m}, g.yaw_deg * kPi / 180.0};
  const double hx = sc.robot.foot_span_x_m / 2, hy = sc.robot.foot_row_y_m;
  const std::array<Vec2, 4> nominal{Vec2{hx, -hy}, Vec2{hx, hy}, Vec2{-hx, -hy}, Vec2{-hx, hy}};
  for (int i = 0; i < 4; ++i) {
    if (f.recorded) {
      f.xy_m[i] = {g.foot_x_m[i], g.foot_y_m[i]};
      f.z_m[i] = g.foot_z_m[i];
    } else {
      f.xy_m[i] = body_to_world(pose, nominal[i]);
      f.z_m[i] = sc.course.platform ? sc.course.platform->height_at(f.xy_m[i]) : 0.0;
    }
  }
  return f;
}

void draw_side_robot(cv::Mat& m, const RenderScene& sc, const RenderLayout& l, const TruthSample& g,
                     const DrawnFeet& feet) {
  const ViewTransform& t = l.side;
  const double pitch = g.pitch_deg * kPi / 180.0;  // + nose down
  const double yaw = g.yaw_deg * kPi / 180.0;
  // The body's forward and left axes along the side axis: an orthographic view from the side of the
  // climb, so a robot turned across it shows its width.
  const double fwd = dot(unit_from_yaw(yaw), l.side_axis.direction);
  const double left = dot(unit_from_yaw(yaw + kPi / 2), l.side_axis.direction);
  const double ub = l.side_axis.along_m({g.x_m, g.y_m});
  const auto body_pt = [&](double bx, double by, double bz) {
    const double f = bx * std::cos(pitch) + bz * std::sin(pitch);
    const double up = -bx * std::sin(pitch) + bz * std::cos(pitch);
    return t.to_px(ub + fwd * f + left * by, g.z_m + up);
  };
  const RobotShape& r = sc.robot;
  const double L = r.body_length_m / 2, W = r.body_width_m / 2, H = r.body_height_m / 2, hx = r.foot_span_x_m / 2;
  const auto foot_px = [&](int i) { return t.to_px(l.side_axis.along_m(feet.xy_m[i]), feet.z_m[i]); };
  const auto hull = [&](double x0, double x1) {  // the box's outline between body x0 and x1
    std::vector<cv::Point> pts, out;
    for (double bx : {x0, x1})
      for (double by : {-W, W})
        for (double bz : {-H, H}) pts.push_back(px(body_pt(bx, by, bz)));
    cv::convexHull(pts, out);
    return out;
  };
  const auto leg = [&](int i, const cv::Scalar& c) {
    const double bx = (i == kFR || i == kFL) ? hx : -hx;
    const double by = (i == kFL || i == kRL) ? r.foot_row_y_m : -r.foot_row_y_m;
    cv::line(m, px(body_pt(bx, by, -H)), px(foot_px(i)), c, 3, cv::LINE_AA);
  };
  // The legs on the far side first. The viewer stands to the right of the side axis (it points right
  // on screen, z up), so the body's left side is far when it points away from that side.
  const Vec2 toward_viewer = rotate(l.side_axis.direction, -kPi / 2);
  const bool left_far = dot(unit_from_yaw(yaw + kPi / 2), toward_viewer) <= 0;
  leg(left_far ? kFL : kFR, kLegFar);
  leg(left_far ? kRL : kRR, kLegFar);
  const auto body = hull(-L, L);
  cv::fillConvexPoly(m, body, kBody, cv::LINE_AA);
  cv::polylines(m, body, true, kBodyEdge, 1, cv::LINE_AA);
  // The head: a darker cap at the front, so the heading reads at a glance (not when the robot faces
  // the viewer or away, where it would cover the whole body).
  if (std::abs(fwd) > 0.3) cv::fillConvexPoly(m, hull(L - 0.08, L), kBodyEdge, cv::LINE_AA);
  leg(left_far ? kFR : kFL, kLeg);
  leg(left_far ? kRR : kRL, kLeg);
}

void draw_top_robot(cv::Mat& m, const RenderScene& sc, const RenderLayout& l, const TruthSample& g) {
  const ViewTransform& t = l.top;
  const double yaw = g.yaw_deg * kPi / 180.0;
  const Vec2 c{g.x_m, g.y_m};
  fill_quad(m, top_box(t, c, sc.robot.body_length_m, sc.robot.body_width_m, yaw), kBody, &kBodyEdge);
  const Vec2 nose = c + rotate({sc.robot.body_length_m / 2, 0}, yaw);
  const Vec2 back_l = c + rotate({sc.robot.body_length_m / 2 - 0.12, 0.08}, yaw);
  const Vec2 back_r = c + rotate({sc.robot.body_length_m / 2 - 0.12, -0.08}, yaw);
  std::array<cv::Point, 3> tri{px(t.to_px(nose.x, nose.y)), px(t.to_px(back_l.x, back_l.y)),
                               px(t.to_px(back_r.x, back_r.y))};
  cv::fillConvexPoly(m, tri.data(), 3, kBodyEdge, cv::LINE_AA);
}

void draw_feet(cv::Mat& m, const ViewTransform& t, const DrawnFeet& feet, double radius_m, bool side,
               const SideAxis& axis) {
  const int r = std::max(5, static_cast<int>(std::lround(radius_m * t.px_per_m)));
  for (int i : {kFL, kRL, kFR, kRR}) {
    const PixelPoint p = side ? t.to_px(axis.along_m(feet.xy_m[i]), feet.z_m[i]) : t.to_px(feet.xy_m[i].x, feet.xy_m[i].y);
    const cv::Scalar c = (i == kFR || i == kFL) ? rgb(kFrontFootRgb) : rgb(kRearFootRgb);
    if (feet.recorded) {
      cv::circle(m, px(p), r, c, cv::FILLED, cv::LINE_AA);
      cv::circle(m, px(p), r, kInk, 1, cv::LINE_AA);
    } else {
      cv::circle(m, px(p), r, c, 2, cv::LINE_AA);  // hollow: not where the foot was, only where it would stand
    }
  }
}

}  // namespace

RenderLayout render_layout(const Course& course) {
  RenderLayout l;
  const double view_w = l.view_width_px - 2 * kMargin_px;
  if (course.platform) {
    const Platform& pf = *course.platform;
    l.side_axis = {pf.center_m, climb_direction(pf.climb_side)};
    const double half_bottom = pf.levels.front().size_m / 2;
    // The approach (a robot length and a half before the first riser) and the whole platform.
    const double u_from = -half_bottom - 1.0, u_to = half_bottom + 0.45;
    l.side.u0_m = u_from;
    l.side.px_per_m = view_w / (u_to - u_from);
    l.far_edge_along_m = pf.top_half_size_m();
  } else {
    l.side_axis = {{0, 0}, {1, 0}};
    l.side.u0_m = 0;
    l.side.px_per_m = view_w / std::max(course.floor.size_x_m, 1.0);
  }
  l.side.left_px = kMargin_px;
  l.side.bottom_px = kSideFloorRow_px;
  l.side.v0_m = 0;

  const double sx = std::max(course.floor.size_x_m, 0.5), sy = std::max(course.floor.size_y_m, 0.5);
  l.top.px_per_m = std::min(view_w / sx, (l.height_px - kTopCaption_px - kMargin_px) / sy);
  l.top.u0_m = 0;
  l.top.v0_m = 0;
  l.top.left_px = l.view_width_px + (l.view_width_px - sx * l.top.px_per_m) / 2;
  l.top.bottom_px = l.height_px - kMargin_px;
  return l;
}

bool has_foot_positions(const TruthSample& g) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(g.foot_x_m[i]) || !std::isfinite(g.foot_y_m[i]) || !std::isfinite(g.foot_z_m[i])) return false;
  return true;
}

std::vector<std::uint8_t> render_background(const RenderScene& scene, const RenderLayout& layout) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(layout.width_px) * layout.height_px * 4);
  cv::Mat m(layout.height_px, layout.width_px, CV_8UC4, rgba.data());
  draw_side_background(m, scene, layout);
  draw_top_background(m, scene, layout);
  cv::line(m, {layout.view_width_px, 0}, {layout.view_width_px, layout.height_px - 1}, kInk, 1);
  return rgba;
}

void render_truth_frame(const RenderScene& scene, const RenderLayout& layout,
                        const std::vector<std::uint8_t>& background, const TruthSample& g,
                        std::vector<std::uint8_t>& rgba) {
  rgba = background;
  cv::Mat m(layout.height_px, layout.width_px, CV_8UC4, rgba.data());
  const DrawnFeet feet = feet_of(scene, g);
  draw_side_robot(m, scene, layout, g, feet);
  draw_feet(m, layout.side, feet, scene.robot.foot_radius_m, true, layout.side_axis);
  draw_top_robot(m, scene, layout, g);
  draw_feet(m, layout.top, feet, scene.robot.foot_radius_m, false, layout.side_axis);
  cv::putText(m, fmt::format("t = {:.2f} s", g.t_s), {kMargin_px, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, kInk, 1,
              cv::LINE_AA);
  // Away from the stair (an end-to-end trial's line and corridor) the side view is empty: say where it is.
  const double ub = layout.side_axis.along_m({g.x_m, g.y_m});
  const double half_view_m = (layout.view_width_px / 2.0) / layout.side.px_per_m;
  const double centre_m = layout.side.u0_m + half_view_m - kMargin_px / layout.side.px_per_m;
  if (std::abs(ub - centre_m) > half_view_m + scene.robot.body_length_m / 2)
    cv::putText(m, "the robot is outside the side view: see the top view", {kMargin_px, 66},
                cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  if (!feet.recorded)
    cv::putText(m, "no foot positions recorded: feet drawn from the body pose", {kMargin_px, 44},
                cv::FONT_HERSHEY_SIMPLEX, 0.42, kFarEdge, 1, cv::LINE_AA);
}

}  // namespace s2d::console
