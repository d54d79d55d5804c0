// Closest-point queries between planar shapes: the footprint (an oriented rectangle) against walls
// (segments) and boxes. Used by course validation and the simulator's contact model.
#pragma once
#include <array>

#include "shared/math/vec2.hpp"

namespace s2d {

struct ClosestPair {
  double distance_m = 0.0;  // 0 when the shapes intersect
  Vec2 on_a;                // closest point on the first shape
  Vec2 on_b;                // closest point on the second shape
};

// An oriented rectangle: centre, heading of its x axis, half extents.
struct OrientedRect {
  Vec2 center_m;
  double yaw_rad = 0.0;
  double half_x_m = 0.0;
  double half_y_m = 0.0;
  std::array<Vec2, 4> corners() const;  // CCW, world frame
};

bool segments_intersect(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);
ClosestPair segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);
// Rectangle (first shape) against a segment (second shape).
ClosestPair rect_segment(const OrientedRect& r, Vec2 s0, Vec2 s1);
bool point_in_rect(const OrientedRect& r, Vec2 p);
// Distance along a ray from `origin` in direction `dir` (unit) to the segment; negative if missed.
double ray_segment(Vec2 origin, Vec2 dir, Vec2 s0, Vec2 s1);

}  // namespace s2d
