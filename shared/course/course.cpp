#include "shared/course/course.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/math/geometry.hpp"

#ifndef S2D_ASSETS_DIR
#error "S2D_ASSETS_DIR must be defined by the build"
#endif

namespace s2d {

// ----- queries ---------------------------------------------------------------------------------

Vec2 Track::point_at(double s) const {
  if (points_m.size() < 2) return points_m.empty() ? Vec2{} : points_m[0];
  s = std::clamp(s, 0.0, length_m());
  auto it = std::upper_bound(arclength_m.begin(), arclength_m.end(), s);
  std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - arclength_m.begin(), 1), points_m.size() - 1);
  const double seg = arclength_m[i] - arclength_m[i - 1];
  const double t = seg > 0 ? (s - arclength_m[i - 1]) / seg : 0.0;
  return points_m[i - 1] + t * (points_m[i] - points_m[i - 1]);
}

double Track::heading_at(double s) const {
  s = std::clamp(s, 0.0, length_m());
  auto it = std::upper_bound(arclength_m.begin(), arclength_m.end(), s);
  std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - arclength_m.begin(), 1), points_m.size() - 1);
  const Vec2 d = points_m[i] - points_m[i - 1];
  return std::atan2(d.y, d.x);
}

double Track::project(Vec2 p, double* distance_m) const {
  double best = 1e18, best_s = 0.0;
  for (std::size_t i = 1; i < points_m.size(); ++i) {
    double t = 0;
    const double d = segment_distance(p, points_m[i - 1], points_m[i], &t);
    const double s = arclength_m[i - 1] + t * (arclength_m[i] - arclength_m[i - 1]);
    if (s < begin_m - 1e-9 || s > end_m + 1e-9) continue;
    if (d < best) {
      best = d;
      best_s = s;
    }
  }
  if (distance_m) *distance_m = best;
  return best_s;
}

bool Track::tape_at(double s) const {
  if (s < begin_m || s > end_m) return false;
  for (const auto& g : gaps)
    if (s >= g.from_m && s <= g.to_m) return false;
  return true;
}

bool Track::baffle_at(double s) const {
  for (const auto& b : baffles)
    if (s >= b.from_m && s <= b.to_m) return true;
  return false;
}

int Platform::level_at(Vec2 p) const {
  const Vec2 d = p - center_m;
  for (int i = static_cast<int>(levels.size()) - 1; i >= 0; --i) {
    const double h = levels[i].size_m / 2.0;
    if (std::abs(d.x) <= h && std::abs(d.y) <= h) return i;
  }
  return -1;
}

double Platform::height_at(Vec2 p) const {
  const int i = level_at(p);
  return i < 0 ? 0.0 : levels[i].height_m;
}

const char* to_string(RouteStep s) {
  switch (s) {
    case RouteStep::obstacle: return "obstacle";
    case RouteStep::corridor: return "corridor";
    case RouteStep::stair: return "stair";
    case RouteStep::line_end: return "line_end";
  }
  return "?";
}

const char* to_string(Side s) {
  switch (s) {
    case Side::north: return "north";
    case Side::east: return "east";
    case Side::south: return "south";
    case Side::west: return "west";
  }
  return "?";
}

std::string assets_dir() {
  if (const char* env = std::getenv("S2D_ASSETS"); env && *env) return env;
  return S2D_ASSETS_DIR;
}
std::string default_course_file() { return assets_dir() + "/course.json"; }

// ----- loading ---------------------------------------------------------------------------------
namespace {

// Table 3: standing body 0.75 x 0.35 m. Used only to check that a start pose is clear.
constexpr double kFootprintLength_m = 0.75;
constexpr double kFootprintWidth_m = 0.35;

Side parse_side(const JsonObject& o, const char* key) {
  const std::string s = o.one_of(key, {"north", "east", "south", "west"});
  if (s == "north") return Side::north;
  if (s == "east") return Side::east;
  if (s == "south") return Side::south;
  return Side::west;
}

Vec2 to_vec(std::array<double, 2> a) { return {a[0], a[1]}; }

bool inside_floor(const Floor& f, Vec2 p, double margin = 0.0) {
  return p.x >= margin - 1e-9 && p.y >= margin - 1e-9 && p.x <= f.size_x_m - margin + 1e-9 &&
         p.y <= f.size_y_m - margin + 1e-9;
}

Floor load_floor(const JsonObject& o) {
  o.only_keys({"size_m", "tile_m"});
  const auto size = o.vec2("size_m", 0.5, 100.0);
  Floor f{size[0], size[1], o.number("tile_m", 0.05, 5.0)};
  return f;
}

Track load_track(const JsonObject& o, const Floor& floor) {
  o.only_keys({"width_m", "points_m", "gaps", "baffles"});
  Track t;
  t.width_m = o.number("width_m", 0.01, 0.5);
  for (auto p : o.points("points_m", -1e6, 1e6)) t.points_m.push_back(to_vec(p));
  if (t.points_m.size() < 2) o.fail("points_m", "a track needs at least two points");
  t.arclength_m.push_back(0.0);
  for (std::size_t i = 0; i < t.points_m.size(); ++i) {
    if (!inside_floor(floor, t.points_m[i], t.width_m / 2.0)) {
      o.fail(fmt::format("points_m[{}]", i),
             fmt::format("point ({}, {}) leaves the {} x {} m floor (the tape must lie on the floor)",
                         t.points_m[i].x, t.points_m[i].y, floor.size_x_m, floor.size_y_m));
    }
    if (i > 0) {
      const double d = norm(t.points_m[i] - t.points_m[i - 1]);
      if (d < 1e-6) o.fail(fmt::format("points_m[{}]", i), "repeats the previous point");
      t.arclength_m.push_back(t.arclength_m.back() + d);
    }
  }
  auto intervals = [&](const char* key, bool baffle) {
    std::vector<TrackInterval> out;
    if (!o.has(key)) return out;
    for (const auto& g : o.objects(key)) {
      TrackInterval iv;
      iv.name = g.string("name");
      if (baffle) {
        g.only_keys({"name", "from_m", "to_m", "width_m"});
        iv.from_m = g.number("from_m", 0.0, t.length_m());
        iv.to_m = g.number("to_m", 0.0, t.length_m());
        iv.width_m = g.number("width_m", t.width_m, 2.0);
        if (iv.to_m <= iv.from_m) g.fail("to_m", "must be greater than from_m");
      } else {
        g.only_keys({"name", "at_m", "length_m"});
        const double at = g.number("at_m", 0.0, t.length_m());
        const double len = g.number("length_m", 0.001, 1.0);
        iv.from_m = at;
        iv.to_m = at + len;
        if (iv.to_m > t.length_m()) g.fail("length_m", "the gap runs past the end of the track");
      }
      out.push_back(iv);
    }
    return out;
  };
  t.gaps = intervals("gaps", false);
  t.baffles = intervals("baffles", true);
  t.begin_m = 0.0;
  t.end_m = t.length_m();
  return t;
}

Box load_box(const JsonObject& o, const Floor& floor) {
  o.only_keys({"name", "center_m", "size_m", "yaw_deg", "height_m"});
  Box b;
  b.name = o.string("name");
  b.center_m = to_vec(o.vec2("center_m", -1e6, 1e6));
  const auto size = o.vec2("size_m", 0.01, 5.0);
  b.size_x_m = size[0];
  b.size_y_m = size[1];
  b.yaw_rad = deg_to_rad(o.number("yaw_deg", -360.0, 360.0));
  b.height_m = o.number("height_m", 0.01, 3.0);
  const OrientedRect r{b.center_m, b.yaw_rad, b.size_x_m / 2, b.size_y_m / 2};
  for (const Vec2 c : r.corners())
    if (!inside_floor(floor, c)) o.fail("center_m", "the obstacle extends beyond the floor");
  return b;
}

Wall load_wall(const JsonObject& o, const Floor& floor) {
  o.only_keys({"name", "from_m", "to_m", "thickness_m", "height_m"});
  Wall w;
  w.name = o.string("name");
  w.from_m = to_vec(o.vec2("from_m", -1e6, 1e6));
  w.to_m = to_vec(o.vec2("to_m", -1e6, 1e6));
  w.thickness_m = o.number("thickness_m", 0.001, 1.0);
  w.height_m = o.number("height_m", 0.05, 5.0);
  if (norm(w.to_m - w.from_m) < 0.01) o.fail("to_m", "a wall must be at least 1 cm long");
  if (!inside_floor(floor, w.from_m)) o.fail("from_m", "the wall starts outside the floor");
  if (!inside_floor(floor, w.to_m)) o.fail("to_m", "the wall ends outside the floor");
  return w;
}

Platform load_platform(const JsonObject& o, const Floor& floor) {
  o.only_keys({"center_m", "levels", "climb_side", "descend_side"});
  Platform p;
  p.center_m = to_vec(o.vec2("center_m", -1e6, 1e6));
  const auto levels = o.objects("levels");
  if (levels.empty()) o.fail("levels", "a platform needs at least one level");
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const auto& l = levels[i];
    l.only_keys({"name", "size_m", "height_m"});
    PlatformLevel lv{l.string("name"), l.number("size_m", 0.05, 10.0), l.number("height_m", 0.01, 3.0)};
    if (i > 0) {
      const auto& parent = p.levels.back();
      if (lv.size_m >= parent.size_m)
        l.fail("size_m", fmt::format("level {} ({} m) is not smaller than its parent level {} ({} m)", lv.name,
                                     lv.size_m, parent.name, parent.size_m));
      if (lv.height_m <= parent.height_m)
        l.fail("height_m", fmt::format("level {} ({} m) is not higher than its parent level {} ({} m)",
                                       lv.name, lv.height_m, parent.name, parent.height_m));
    }
    p.levels.push_back(lv);
  }
  const double h = p.levels.front().size_m / 2.0;
  for (Vec2 c : {Vec2{-h, -h}, Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}})
    if (!inside_floor(floor, p.center_m + c)) o.fail("center_m", "the platform extends beyond the floor");
  p.climb_side = parse_side(o, "climb_side");
  p.descend_side = parse_side(o, "descend_side");
  if (p.climb_side == p.descend_side) o.fail("descend_side", "must differ from climb_side");
  return p;
}

RouteStep parse_step(const JsonObject& o, std::size_t i, const std::string& s) {
  if (s == "obstacle") return RouteStep::obstacle;
  if (s == "corridor") return RouteStep::corridor;
  if (s == "stair") return RouteStep::stair;
  if (s == "line_end") return RouteStep::line_end;
  o.fail(fmt::format("route[{}]", i), fmt::format("'{}' is not one of: obstacle, corridor, stair, line_end", s));
}

void check_start_clear(const Course& c, const JsonObject& o) {
  const Pose2& p = c.start.pose;
  const OrientedRect fp{p.position_m, p.yaw_rad, kFootprintLength_m / 2, kFootprintWidth_m / 2};
  for (const Vec2 corner : fp.corners())
    if (!inside_floor(c.floor, corner))
      o.fail("start", "the robot's 0.75 x 0.35 m footprint at the start pose extends beyond the floor");
  for (const auto& w : c.walls) {
    const ClosestPair cp = rect_segment(fp, w.from_m, w.to_m);
    if (cp.distance_m <= w.thickness_m / 2)
      o.fail("start", fmt::format("wall '{}' crosses the robot's footprint at the start pose", w.name));
  }
  for (const auto& b : c.obstacles) {
    const OrientedRect br{b.center_m, b.yaw_rad, b.size_x_m / 2, b.size_y_m / 2};
    const auto bc = br.corners();
    for (int i = 0; i < 4; ++i)
      if (rect_segment(fp, bc[i], bc[(i + 1) % 4]).distance_m <= 0.0)
        o.fail("start", fmt::format("obstacle '{}' overlaps the robot's footprint at the start pose", b.name));
  }
  if (c.platform && c.platform->level_at(p.position_m) >= 0)
    o.fail("start", "the start pose is on the platform; trials start on the floor");
}

}  // namespace

std::vector<std::string> course_names(const std::string& path) {
  const auto j = load_json_file(path);
  JsonObject top(j, path, "");
  std::vector<std::string> out;
  const auto& cs = top.raw("courses");
  for (auto it = cs.begin(); it != cs.end(); ++it) out.push_back(it.key());
  return out;
}

Course load_course(const std::string& path, const std::string& name) {
  const auto j = load_json_file(path);
  JsonObject top(j, path, "");
  top.only_keys({"floor", "track", "obstacles", "walls", "platform", "courses"});
  Course c;
  c.name = name;
  c.source_file = path;
  c.floor = load_floor(top.object("floor"));

  const JsonObject courses = top.object("courses");
  if (!courses.has(name)) {
    std::string list;
    for (const auto& n : course_names(path)) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError(fmt::format("{}: courses: no course named '{}' (the file defines: {})", path, name, list));
  }
  const JsonObject cj = courses.object(name);
  cj.only_keys({"elements", "start", "start_jitter", "route", "track_begin_m", "track_end_m"});

  const auto elements = cj.strings("elements");
  auto wants = [&](const char* e) { return std::find(elements.begin(), elements.end(), e) != elements.end(); };
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto& e = elements[i];
    if (e != "track" && e != "obstacles" && e != "walls" && e != "platform")
      cj.fail(fmt::format("elements[{}]", i), fmt::format("'{}' is not one of: track, obstacles, walls, platform", e));
  }
  if (wants("track")) {
    c.track = load_track(top.object("track"), c.floor);
    if (cj.has("track_begin_m")) c.track->begin_m = cj.number("track_begin_m", 0.0, c.track->length_m());
    if (cj.has("track_end_m")) c.track->end_m = cj.number("track_end_m", 0.0, c.track->length_m());
    if (c.track->end_m <= c.track->begin_m) cj.fail("track_end_m", "must be greater than track_begin_m");
  }
  if (wants("obstacles"))
    for (const auto& b : top.objects("obstacles")) c.obstacles.push_back(load_box(b, c.floor));
  if (wants("walls"))
    for (const auto& w : top.objects("walls")) c.walls.push_back(load_wall(w, c.floor));
  if (wants("platform")) c.platform = load_platform(top.object("platform"), c.floor);

  const JsonObject st = cj.object("start");
  st.only_keys({"position_m", "yaw_deg"});
  c.start.pose.position_m = to_vec(st.vec2("position_m", -1e6, 1e6));
  c.start.pose.yaw_rad = deg_to_rad(st.number("yaw_deg", -360.0, 360.0));
  if (cj.has("start_jitter")) {
    const JsonObject sj = cj.object("start_jitter");
    sj.only_keys({"lateral_m", "heading_deg"});
    c.start.jitter_lateral_m = sj.number("lateral_m", 0.0, 0.2);
    c.start.jitter_heading_rad = deg_to_rad(sj.number("heading_deg", 0.0, 20.0));
  }
  if (!inside_floor(c.floor, c.start.pose.position_m)) cj.fail("start", "the start position is outside the floor");
  check_start_clear(c, cj);

  const auto route = cj.strings("route");
  if (route.empty()) cj.fail("route", "a route needs at least one step");
  for (std::size_t i = 0; i < route.size(); ++i) c.route.push_back(parse_step(cj, i, route[i]));
  for (std::size_t i = 0; i < c.route.size(); ++i) {
    const RouteStep s = c.route[i];
    if (s == RouteStep::stair && !c.platform) cj.fail("route", "the route has a stair step but no platform element");
    if (s == RouteStep::corridor && c.walls.empty()) cj.fail("route", "the route has a corridor step but no walls");
    if (s == RouteStep::obstacle && c.obstacles.empty() && c.walls.empty())
      cj.fail("route", "the route has an obstacle step but no obstacle");
    if ((s == RouteStep::line_end) && !c.track) cj.fail("route", "the route follows a line but the course has no track");
  }
  return c;
}

}  // namespace s2d
