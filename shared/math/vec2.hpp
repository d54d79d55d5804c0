// Planar vectors and poses in the course's world frame (x east, y north, metres, yaw CCW from +x).
#pragma once
#include <cmath>

namespace s2d {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline Vec2 rotate(Vec2 a, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
inline Vec2 unit_from_yaw(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

// A planar pose: position of the body origin and heading.
struct Pose2 {
  Vec2 position_m;
  double yaw_rad = 0.0;
};

inline Vec2 body_to_world(const Pose2& p, Vec2 body) { return p.position_m + rotate(body, p.yaw_rad); }
inline Vec2 world_to_body(const Pose2& p, Vec2 world) { return rotate(world - p.position_m, -p.yaw_rad); }

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double d) { return d * kPi / 180.0; }
constexpr double rad_to_deg(double r) { return r * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Distance from p to segment [a, b] and the parameter t in [0, 1] of the closest point.
inline double segment_distance(Vec2 p, Vec2 a, Vec2 b, double* t_out = nullptr) {
  Vec2 ab = b - a;
  double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  if (t_out) *t_out = t;
  return norm(p - (a + t * ab));
}

}  // namespace s2d
