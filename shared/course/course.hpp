// The inspection course as an immutable description (Sections 5.2, Table 3, Figure 1).
// Loaded once from assets/course.json and validated; everything that moves lives elsewhere.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "shared/math/vec2.hpp"

namespace s2d {

struct Floor {
  double size_x_m = 0.0;  // extent along world x
  double size_y_m = 0.0;  // extent along world y
  double tile_m = 0.0;    // tile edge, for the camera's floor texture
};

// A stretch of the track, by arc length from the first point.
struct TrackInterval {
  std::string name;
  double from_m = 0.0;
  double to_m = 0.0;
  double width_m = 0.0;  // baffles only: the board's extent across the tape
};

struct Track {
  double width_m = 0.0;             // tape width (100 mm)
  std::vector<Vec2> points_m;       // centre-line polyline, world frame
  std::vector<double> arclength_m;  // cumulative arc length at each point
  std::vector<TrackInterval> gaps;  // tape absent
  std::vector<TrackInterval> baffles;  // tape covered by a board
  double begin_m = 0.0;             // the part of the tape laid on this course
  double end_m = 0.0;

  double length_m() const { return arclength_m.empty() ? 0.0 : arclength_m.back(); }
  Vec2 point_at(double s_m) const;
  double heading_at(double s_m) const;  // tangent yaw, rad
  // Closest point on the laid part of the centre line: arc length and distance.
  double project(Vec2 p, double* distance_m = nullptr) const;
  // Tape present at arc length s (inside [begin, end] and not in a gap).
  bool tape_at(double s_m) const;
  bool baffle_at(double s_m) const;
};

// A rigid box standing on the floor (the obstacle on the line).
struct Box {
  std::string name;
  Vec2 center_m;
  double size_x_m = 0.0;  // along the box's own x (before yaw)
  double size_y_m = 0.0;
  double yaw_rad = 0.0;
  double height_m = 0.0;
};

// A rigid wall: a thick segment standing on the floor.
struct Wall {
  std::string name;
  Vec2 from_m;
  Vec2 to_m;
  double thickness_m = 0.0;
  double height_m = 0.0;
};

enum class Side { north, east, south, west };

struct PlatformLevel {
  std::string name;        // L1, L2, L3
  double size_m = 0.0;     // square edge
  double height_m = 0.0;   // top surface above the floor
};

// Concentric square levels, axis-aligned with the world frame.
struct Platform {
  Vec2 center_m;
  std::vector<PlatformLevel> levels;  // bottom to top
  Side climb_side = Side::north;
  Side descend_side = Side::west;

  double top_height_m() const { return levels.back().height_m; }
  double top_half_size_m() const { return levels.back().size_m / 2.0; }
  // Terrain height at a point: the highest level containing it, or 0 (floor).
  double height_at(Vec2 p) const;
  // Index of the level containing p, or -1 for the floor.
  int level_at(Vec2 p) const;
};

// The encounters a route expects, in order; the chain is data (Section 7.5, future work ii).
enum class RouteStep { obstacle, corridor, stair, line_end };

struct StartPose {
  Pose2 pose;
  double jitter_lateral_m = 0.0;    // seed-drawn approach offset, uniform +-
  double jitter_heading_rad = 0.0;  // seed-drawn heading skew, uniform +-
};

struct Course {
  std::string name;         // e2e, line, corridor, stair
  std::string source_file;  // where it was loaded from
  Floor floor;
  std::optional<Track> track;
  std::vector<Box> obstacles;
  std::vector<Wall> walls;
  std::optional<Platform> platform;
  StartPose start;
  std::vector<RouteStep> route;
};

const char* to_string(RouteStep s);
const char* to_string(Side s);

// Loads course `name` (e2e | line | corridor | stair) from a course file; throws ConfigError naming the
// file, the element and the problem.
Course load_course(const std::string& path, const std::string& name);
// The names of the courses a file defines.
std::vector<std::string> course_names(const std::string& path);

// Path of the shipped assets folder (compiled in; overridable with S2D_ASSETS).
std::string assets_dir();
std::string default_course_file();

}  // namespace s2d
