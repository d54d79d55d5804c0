// The top-down course map: the course file's floor, platform, walls, obstacles and tape, the
// odometry path (anchored at the trial's start pose), the true path (simulated trials) and the
// robot's footprint at cursor A.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "console/app/panels.hpp"
#include "console/plot/readout.hpp"

namespace s2d::console {

using plot::rgb;

namespace {

struct MapView {
  ImVec2 origin;  // pixel of world (0, 0)
  float scale;    // px per m
  ImVec2 px(Vec2 w) const { return ImVec2(origin.x + static_cast<float>(w.x) * scale, origin.y - static_cast<float>(w.y) * scale); }
};

void polygon(ImDrawList* dl, const MapView& v, const std::vector<Vec2>& pts, plot::Color fill, plot::Color edge) {
  std::vector<ImVec2> p;
  for (const auto& w : pts) p.push_back(v.px(w));
  if (fill) dl->AddConvexPolyFilled(p.data(), static_cast<int>(p.size()), fill);
  if (edge) dl->AddPolyline(p.data(), static_cast<int>(p.size()), edge, ImDrawFlags_Closed, 1.0f);
}

std::vector<Vec2> box(Vec2 c, double sx, double sy, double yaw) {
  std::vector<Vec2> out;
  for (const auto& [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
    out.push_back(c + rotate(Vec2{a * sx / 2, b * sy / 2}, yaw));
  return out;
}

// At most ~600 vertices of a path up to index `end` (the map is a few hundred pixels wide).
void path(ImDrawList* dl, const MapView& v, std::span<const double> t, std::span<const float> xs,
          std::span<const float> ys, const Pose2& anchor, std::size_t end, plot::Color color, float thick) {
  const std::size_t n = std::min({t.size(), xs.size(), ys.size(), end});
  if (n < 2) return;
  const std::size_t stride = std::max<std::size_t>(1, n / 600);
  std::vector<ImVec2> p;
  for (std::size_t i = 0; i < n; i += stride) p.push_back(v.px(body_to_world(anchor, Vec2{xs[i], ys[i]})));
  p.push_back(v.px(body_to_world(anchor, Vec2{xs[n - 1], ys[n - 1]})));
  dl->AddPolyline(p.data(), static_cast<int>(p.size()), color, ImDrawFlags_None, thick);
}

}  // namespace

void draw_map(PanelContext& c, const PanelSpec& p, float w, float h) {
  const TrialData& d = *c.data;
  ImGui::TextUnformatted(p.title.empty() ? "Course map (white: true path, blue: odometry)" : p.title.c_str());
  if (!d.context.course) {
    ImGui::TextDisabled("no course map for this trial");
    return;
  }
  const Course& course = *d.context.course;
  const ImVec2 top = ImGui::GetCursorScreenPos();
  const float avail_h = h - ImGui::GetTextLineHeightWithSpacing() - 2;
  ImGui::Dummy(ImVec2(w, avail_h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // the region worth showing: the course's elements and the paths, with a margin, inside the floor
  Vec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  const auto grow = [&](Vec2 q) { lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)}; };
  if (course.platform) {
    const double e = course.platform->levels.front().size_m / 2;
    grow(course.platform->center_m - Vec2{e, e});
    grow(course.platform->center_m + Vec2{e, e});
  }
  for (const auto& wall : course.walls) grow(wall.from_m), grow(wall.to_m);
  for (const auto& o : course.obstacles) grow(o.center_m);
  if (course.track && course.route.size() != 1)
    for (double a = course.track->begin_m; a <= course.track->end_m; a += 0.25) grow(course.track->point_at(a));
  {
    const auto tt = d.truth.time();
    if (!tt.empty()) {
      const auto xs = d.truth.real("x_m"), ys = d.truth.real("y_m");
      const std::size_t stride = std::max<std::size_t>(1, tt.size() / 500);
      for (std::size_t i = 0; i < std::min(xs.size(), ys.size()); i += stride) grow(Vec2{xs[i], ys[i]});
    } else {
      grow(course.start.pose.position_m);
    }
  }
  if (hi.x < lo.x) lo = {0, 0}, hi = {course.floor.size_x_m, course.floor.size_y_m};
  lo = {std::max(0.0, lo.x - 0.4), std::max(0.0, lo.y - 0.4)};
  hi = {std::min(course.floor.size_x_m, hi.x + 0.4), std::min(course.floor.size_y_m, hi.y + 0.4)};
  const float margin = 6;
  const float sx = (w - 2 * margin) / static_cast<float>(hi.x - lo.x);
  const float sy = (avail_h - 2 * margin) / static_cast<float>(hi.y - lo.y);
  const float scale = std::max(1.0f, std::min(sx, sy));
  const float used_w = scale * static_cast<float>(hi.x - lo.x), used_h = scale * static_cast<float>(hi.y - lo.y);
  MapView v{ImVec2(top.x + (w - used_w) / 2 - static_cast<float>(lo.x) * scale,
                   top.y + (avail_h - used_h) / 2 + used_h + static_cast<float>(lo.y) * scale),
            scale};
  dl->PushClipRect(top, ImVec2(top.x + w, top.y + avail_h), true);
  dl->AddRectFilled(v.px({0, course.floor.size_y_m}), v.px({course.floor.size_x_m, 0}), rgb(48, 48, 52));
  if (course.platform)
    for (std::size_t i = 0; i < course.platform->levels.size(); ++i) {
      const auto& l = course.platform->levels[i];
      const int g = 70 + 30 * static_cast<int>(i);
      polygon(dl, v, box(course.platform->center_m, l.size_m, l.size_m, 0), rgb(g, g, g + 10), rgb(20, 20, 20));
    }
  if (course.track) {  // the laid part of the tape
    std::vector<ImVec2> tp;
    const Track& tr = *course.track;
    for (double a = tr.begin_m; a < tr.end_m + 0.025; a += 0.05) tp.push_back(v.px(tr.point_at(std::min(a, tr.end_m))));
    dl->AddPolyline(tp.data(), static_cast<int>(tp.size()), rgb(20, 20, 20), ImDrawFlags_None,
                    std::max(1.0f, std::round(static_cast<float>(tr.width_m) * scale)));
  }
  for (const auto& wall : course.walls)
    dl->AddLine(v.px(wall.from_m), v.px(wall.to_m), rgb(230, 200, 120),
                std::max(2.0f, static_cast<float>(wall.thickness_m) * scale));
  for (const auto& o : course.obstacles)
    polygon(dl, v, box(o.center_m, o.size_x_m, o.size_y_m, o.yaw_rad), rgb(150, 90, 60), rgb(230, 160, 100));

  // the odometry frame starts at the robot's own start pose: the first true pose when there is one
  // (the seed jitters it), else the course's nominal start
  const auto tt = d.truth.time();
  Pose2 start = course.start.pose;
  if (!tt.empty())
    start = Pose2{{d.truth.real("x_m")[0], d.truth.real("y_m")[0]}, deg_to_rad(d.truth.real("yaw_deg")[0])};
  const auto t = d.telemetry.time();
  const std::size_t all = t.size();
  const std::size_t cur = c.s.cursor_t ? plot::hold_index(t, *c.s.cursor_t).value_or(0) + 1 : all;
  const auto ox = d.telemetry.real("odom_x_m"), oy = d.telemetry.real("odom_y_m");
  path(dl, v, t, ox, oy, start, all, rgb(80, 160, 255, 70), 1.0f);
  path(dl, v, t, ox, oy, start, cur, rgb(80, 160, 255), 2.0f);
  const Pose2 world{{0, 0}, 0};
  std::optional<Pose2> robot;
  if (!tt.empty()) {
    const auto xs = d.truth.real("x_m"), ys = d.truth.real("y_m"), yaw = d.truth.real("yaw_deg");
    path(dl, v, tt, xs, ys, world, tt.size(), rgb(255, 255, 255, 60), 1.0f);
    const std::size_t tcur = c.s.cursor_t ? plot::hold_index(tt, *c.s.cursor_t).value_or(0) + 1 : tt.size();
    path(dl, v, tt, xs, ys, world, tcur, rgb(255, 255, 255), 2.0f);
    const std::size_t i = std::min(tcur, tt.size()) - 1;
    robot = Pose2{{xs[i], ys[i]}, deg_to_rad(yaw[i])};
  } else if (all > 0) {
    const std::size_t i = std::min(cur, all) - 1;
    const Pose2 odom{{ox[i], oy[i]}, deg_to_rad(d.telemetry.real("imu_yaw_deg")[i])};
    robot = Pose2{body_to_world(start, odom.position_m), start.yaw_rad + odom.yaw_rad};
  }
  if (robot) {
    polygon(dl, v, box(robot->position_m, d.context.footprint_length_m, d.context.footprint_width_m, robot->yaw_rad),
            rgb(255, 220, 0, 90), plot::kCursorColor);
    const Vec2 nose = robot->position_m + rotate(Vec2{d.context.footprint_length_m / 2, 0}, robot->yaw_rad);
    dl->AddLine(v.px(robot->position_m), v.px(nose), plot::kCursorColor, 2.0f);
  }
  dl->PopClipRect();
}

}  // namespace s2d::console
