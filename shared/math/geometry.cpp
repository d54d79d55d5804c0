#include "shared/math/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2d {

std::array<Vec2, 4> OrientedRect::corners() const {
  const Pose2 p{center_m, yaw_rad};
  return {body_to_world(p, {half_x_m, half_y_m}), body_to_world(p, {-half_x_m, half_y_m}),
          body_to_world(p, {-half_x_m, -half_y_m}), body_to_world(p, {half_x_m, -half_y_m})};
}

bool segments_intersect(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
  const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

ClosestPair segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  if (segments_intersect(a0, a1, b0, b1)) {
    // Intersection point: a0 + t (a1 - a0).
    const Vec2 r = a1 - a0, s = b1 - b0;
    const double t = cross(b0 - a0, s) / cross(r, s);
    const Vec2 x = a0 + t * r;
    return {0.0, x, x};
  }
  ClosestPair best{std::numeric_limits<double>::infinity(), {}, {}};
  auto consider = [&](Vec2 p, Vec2 q0, Vec2 q1, bool p_on_a) {
    double t = 0;
    const double d = segment_distance(p, q0, q1, &t);
    if (d < best.distance_m) {
      const Vec2 q = q0 + t * (q1 - q0);
      best = p_on_a ? ClosestPair{d, p, q} : ClosestPair{d, q, p};
    }
  };
  consider(a0, b0, b1, true);
  consider(a1, b0, b1, true);
  consider(b0, a0, a1, false);
  consider(b1, a0, a1, false);
  return best;
}

bool point_in_rect(const OrientedRect& r, Vec2 p) {
  const Vec2 b = world_to_body({r.center_m, r.yaw_rad}, p);
  return std::abs(b.x) <= r.half_x_m && std::abs(b.y) <= r.half_y_m;
}

ClosestPair rect_segment(const OrientedRect& r, Vec2 s0, Vec2 s1) {
  if (point_in_rect(r, s0)) return {0.0, s0, s0};
  if (point_in_rect(r, s1)) return {0.0, s1, s1};
  const auto c = r.corners();
  ClosestPair best{std::numeric_limits<double>::infinity(), {}, {}};
  for (int i = 0; i < 4; ++i) {
    const ClosestPair e = segment_segment(c[i], c[(i + 1) % 4], s0, s1);
    if (e.distance_m < best.distance_m) best = e;
  }
  return best;
}

double ray_segment(Vec2 origin, Vec2 dir, Vec2 s0, Vec2 s1) {
  const Vec2 s = s1 - s0;
  const double denom = cross(dir, s);
  if (std::abs(denom) < 1e-12) return -1.0;
  const double t = cross(s0 - origin, s) / denom;   // along the ray
  const double u = cross(s0 - origin, dir) / denom;  // along the segment
  if (t < 0.0 || u < 0.0 || u > 1.0) return -1.0;
  return t;
}

}  // namespace s2d
