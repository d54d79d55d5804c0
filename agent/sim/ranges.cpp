// The three 1-D ranges of rt/utlidar/range_info: distances from the L1 lidar in the head (ranges.origin_x_m
// ahead of the body origin, on the centre line) to the first wall, obstacle face or riser face along the
// body's front, left and right directions. The side beams therefore measure the head's clearance, not the
// body centre's: a head swung next to a wall reads a few cm (the paper's in-place baseline, 0.057 m). A
// beam is tilted with the body, so a riser lower than the beam at that distance is not seen (and a
// nose-up climb points the front beam over the platform).
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"
#include "shared/math/geometry.hpp"

namespace s2d::sim {
namespace {

struct Face {
  Vec2 a, b;
  double bottom_m, top_m;
  double half_thickness_m;
};

double cast(const SimModel& m, Vec2 origin, double z0, Vec2 dir, double tan_elev) {
  double best = m.robot.ranges.max_range_m;
  auto hit = [&](Vec2 a, Vec2 b, double bottom, double top, double half_t) {
    const double d = ray_segment(origin, dir, a, b);
    if (d < 0) return;
    const double dd = std::max(0.0, d - half_t);
    const double z = z0 + dd * tan_elev;
    if (z >= bottom && z <= top) best = std::min(best, dd);
  };
  for (const auto& w : m.course.walls) hit(w.from_m, w.to_m, 0.0, w.height_m, w.thickness_m / 2);
  for (const auto& o : m.course.obstacles) {
    const auto c = OrientedRect{o.center_m, o.yaw_rad, o.size_x_m / 2, o.size_y_m / 2}.corners();
    for (int i = 0; i < 4; ++i) hit(c[i], c[(i + 1) % 4], 0.0, o.height_m, 0.0);
  }
  if (m.course.platform) {
    const Platform& p = *m.course.platform;
    for (std::size_t i = 0; i < p.levels.size(); ++i) {
      const double h = p.levels[i].size_m / 2;
      const double bottom = i == 0 ? 0.0 : p.levels[i - 1].height_m;
      const Vec2 c = p.center_m;
      const Vec2 k[4] = {c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}};
      for (int j = 0; j < 4; ++j) hit(k[j], k[(j + 1) % 4], bottom, p.levels[i].height_m, 0.0);
    }
  }
  if (tan_elev < -1e-6) best = std::min(best, z0 / -tan_elev);  // the beam reaches the floor
  return best;
}

}  // namespace

std::array<double, 3> cast_ranges(const SimModel& m, const SimState& s) {
  const RangeModel& rm = m.robot.ranges;
  const double y = s.pose.yaw_rad;
  // The head is origin_x_m ahead along the pitched body: a nose-up pitch raises it.
  const Vec2 o = s.pose.position_m + (rm.origin_x_m * std::cos(s.pitch_rad)) * unit_from_yaw(y);
  const double z0 = s.z_m + rm.sensor_height_m - rm.origin_x_m * std::sin(s.pitch_rad);
  // Beam elevations: the front beam rises with nose-up (negative) pitch; the left beam with +roll.
  return {cast(m, o, z0, unit_from_yaw(y), std::tan(-s.pitch_rad)),
          cast(m, o, z0, unit_from_yaw(y + kPi / 2), std::tan(s.roll_rad)),
          cast(m, o, z0, unit_from_yaw(y - kPi / 2), std::tan(-s.roll_rad))};
}

}  // namespace s2d::sim
