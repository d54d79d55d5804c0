// The swept set of a rectangular footprint at a right-angle corridor corner, and its penetration
// into the walls. This is the geometric engine behind `s2d feasibility` (feasibility.hpp).
//
// Corner frame (metres). The outer corner is the origin. Leg 1 is the strip 0 <= x <= C below the
// junction (y <= 0): the robot arrives along it heading +y (yaw 90 deg). Leg 2 is the strip
// -C <= y <= 0 right of the outer wall (x >= 0): the robot leaves along it heading +x (yaw 0). The
// turn is to the right (yaw decreasing), so the robot's left side faces the outer walls x = 0
// (leg 1) and y = 0 (leg 2); the inner corner is (C, -C). Growing C only grows the free space, so
// every "smallest C" in this library is well defined and found by bisection.
//
// Depth of a point = its Euclidean distance to the free space (0 when free): the penetration of
// the footprint into the walls is the largest depth of any of its points.
#pragma once
#include <string>
#include <vector>

#include "shared/math/vec2.hpp"

namespace s2d::feasibility {

enum class Wall { kNone, kOuterLeg1, kOuterLeg2, kOuterCorner, kInnerLeg1, kInnerLeg2, kInnerCorner };
const char* wall_name(Wall w);

// Rectangular footprint: length along the heading (body x), width across it (body y, +y = left).
struct Footprint {
  double length_m = 0.0;
  double width_m = 0.0;
  double half_l() const { return 0.5 * length_m; }
  double half_w() const { return 0.5 * width_m; }
};

// One vertex of a piece of the swept set: where it is relative to the stop position (the body
// centre where the maneuver starts), which body-frame point it is, and the maneuver parameter t at
// which the body is there (in-place: t in [0, 1]; split: first yaw [0, 1], push [1, 2], second yaw
// [2, 3]; a single pose: 0).
struct SweptVertex {
  Vec2 rel;
  Vec2 body;
  double t = 0.0;
};

// A convex piece of the swept set: a point (n = 1, an exact arc extreme), a segment (n = 2, a
// corner's straight path during the push) or the footprint in one pose (n = 4).
struct Piece {
  int n = 0;
  SweptVertex v[4];
  double max_x = 0.0, min_y = 0.0;  // relative bounding values, for quick rejection
};

enum class ManeuverKind { kInPlace, kSplit, kPose };

struct Sweep {
  ManeuverKind kind = ManeuverKind::kPose;
  Footprint footprint;
  double push_m = 0.0;
  double pivot_offset_m = 0.0;  // body-x coordinate of the yaw pivot (0 = body centre)
  double yaw_step_deg = 0.0;
  std::vector<Piece> pieces;
  std::vector<SweptVertex> hull;  // convex hull of every vertex: the outer-wall depth is convex
  double min_x = 0.0;             // westmost relative x of the swept set
  double max_y = 0.0;             // northmost relative y of the swept set
  Vec2 end_offset;                // body centre at the end relative to the stop position
};

// 90 deg yaw about the body centre, from heading +y to heading +x.
Sweep inplace_sweep(const Footprint& f, double yaw_step_deg);
// 45 deg yaw about the pivot, push `push_m` along the new heading, 45 deg yaw about the pivot.
Sweep split_sweep(const Footprint& f, double push_m, double pivot_offset_m, double yaw_step_deg);
// The footprint in one pose (used for the slices of the any-rigid-motion bound).
Sweep pose_sweep(const Footprint& f, double yaw_rad);

struct Contact {
  double depth_m = 0.0;
  Wall wall = Wall::kNone;
  Vec2 world;  // the deepest point, corner frame
  Vec2 body;   // the same point in the body frame
  double t = 0.0;
};

// Depth of a world point into the walls of a corner of width C (0 in free space).
double point_depth(Vec2 p, double corridor_m, Wall* wall = nullptr);

// Largest depth of the swept set placed with its stop position at `stop` (exact for the pieces:
// outer walls at vertices, inner corner at vertices and at crossings of the diagonal x + y = 0).
// With `contacts`, also appends the deepest penetrating point of every piece, for reporting.
Contact max_depth(const Sweep& s, Vec2 stop, double corridor_m, std::vector<Contact>* contacts = nullptr);

// Where maneuver parameter t is: phase ("inplace_yaw", "first_yaw", "push", "second_yaw", "pose"),
// yaw turned so far (deg) and push travelled (m).
struct PhasePose {
  std::string phase;
  double turned_deg = 0.0;
  double pushed_m = 0.0;
};
PhasePose phase_pose(const Sweep& s, double t);

// "rear-left corner", "right side", "front edge", ... for a point on the footprint's boundary.
std::string body_feature(const Footprint& f, Vec2 body);

}  // namespace s2d::feasibility
