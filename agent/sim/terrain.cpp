// Terrain under a point: the floor or the highest platform level containing it, and how far the
// point is from that level's drop edge (a foot too close to an edge slides off; Section 5.2's
// 10 cm treads make this matter).
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {

TerrainPoint terrain_at(const SimModel& m, Vec2 p) {
  TerrainPoint t{0.0, -1, 1e9};
  if (!m.course.platform) return t;
  const Platform& pf = *m.course.platform;
  const int i = pf.level_at(p);
  if (i < 0) return t;
  const Vec2 d = p - pf.center_m;
  const double half = pf.levels[i].size_m / 2.0;
  t.height_m = pf.levels[i].height_m;
  t.level = i;
  t.edge_distance_m = std::min(half - std::abs(d.x), half - std::abs(d.y));
  return t;
}

}  // namespace s2d::sim
