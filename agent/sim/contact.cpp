// Footprint contact with walls and the obstacle. The footprint is the standing body's
// 0.75 x 0.35 m rectangle with rounded corners (Table 3; the head and rump taper). The legs are
// compliant: a contact pushes the body back along the contact normal within compliance_time_s, and a
// contact off the centre turns it — which is why the paper's in-place yaw often survives touching
// the walls (Section 6.3). A penetration deeper than jam_depth_m traps a leg: the robot falls.
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"
#include "shared/math/geometry.hpp"

namespace s2d::sim {
namespace {

struct Push {
  Vec2 shift_m;
  double yaw_rad = 0.0;
  double deepest_m = 0.0;
  std::string with;
};

void accumulate(const SimModel& m, const SimState& s, const OrientedRect& core, double radius_m, Vec2 a, Vec2 b,
                double half_thickness_m, const std::string& name, double gain, Push& p) {
  const ClosestPair cp = rect_segment(core, a, b);
  const double pen = radius_m + half_thickness_m - cp.distance_m;
  if (pen <= 0.0) return;
  Vec2 n = cp.on_a - cp.on_b;  // from the obstacle towards the body
  double len = norm(n);
  if (len < 1e-9) {
    n = s.pose.position_m - cp.on_b;
    len = norm(n);
  }
  if (len < 1e-9) return;
  n = (1.0 / len) * n;
  const double push = gain * pen;
  p.shift_m = p.shift_m + push * n;
  const Vec2 r = cp.on_a - s.pose.position_m;
  const double rg = m.robot.contact.rotational_radius_m;
  p.yaw_rad += gain * cross(r, pen * n) / (rg * rg);
  if (pen > p.deepest_m) {
    p.deepest_m = pen;
    p.with = name;
  }
}

}  // namespace

void contact_update(const SimModel& m, SimState& s, double dt) {
  if (m.course.walls.empty() && m.course.obstacles.empty()) return;
  const BodyModel& b = m.robot.body;
  const double r = b.footprint_corner_radius_m;
  const OrientedRect core{s.pose.position_m, s.pose.yaw_rad, b.footprint_length_m / 2 - r, b.footprint_width_m / 2 - r};
  const double gain = std::min(1.0, dt / m.robot.contact.compliance_time_s);
  Push p;
  for (const auto& w : m.course.walls)
    accumulate(m, s, core, r, w.from_m, w.to_m, w.thickness_m / 2, w.name, gain, p);
  for (const auto& o : m.course.obstacles) {
    const auto c = OrientedRect{o.center_m, o.yaw_rad, o.size_x_m / 2, o.size_y_m / 2}.corners();
    for (int i = 0; i < 4; ++i) accumulate(m, s, core, r, c[i], c[(i + 1) % 4], 0.0, o.name, gain, p);
  }
  s.pose.position_m = s.pose.position_m + p.shift_m;
  s.pose.yaw_rad += p.yaw_rad;
  s.penetration_m = p.deepest_m;
  s.max_penetration_m = std::max(s.max_penetration_m, p.deepest_m);
  const bool touching = p.deepest_m > 0.0;
  if (touching && !s.in_contact) {
    s.events.push_back({s.t_s, "contact_begin", "footprint touches " + p.with});
  } else if (!touching && s.in_contact) {
    s.events.push_back({s.t_s, "contact_end", "footprint clear"});
  }
  s.in_contact = touching;
  if (!s.fallen && p.deepest_m > m.robot.contact.jam_depth_m) {
    s.fallen = true;
    s.fall_direction = 0;
    s.mode = SportMode::fallen;
    s.stepping = false;
    s.events.push_back({s.t_s, "fall", "a leg jammed against " + p.with + " (penetration " +
                                           std::to_string(p.deepest_m) + " m)"});
  }
}

}  // namespace s2d::sim
