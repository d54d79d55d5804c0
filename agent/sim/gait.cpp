// The trot: diagonal pairs (FR+RL, FL+RR) alternate; each swing foot touches down ahead of its
// nominal stance position (Raibert: half a stance of travel) and takes the height of the terrain
// under the touchdown point. A foot placed past an edge lands on the lower level; a riser higher
// than the swing clearance stops the foot in front of it; a foot with too little tread under it
// slides off the edge. When the robot stands still it squares its stance (each foot stepped back
// under its hip) and then stops stepping with all four feet down.
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {
namespace {

// Pair A (FR, RL) is in stance for phase in [0, duty); pair B (FL, RR) half a cycle later.
bool stance_at(int foot, double phase, double duty) {
  const double p = (foot == kFR || foot == kRL) ? phase : std::fmod(phase + 0.5, 1.0);
  return p < duty;
}

// Outward direction of the nearest edge of the level containing p (axis-aligned squares).
Vec2 edge_normal(const Platform& pf, Vec2 p, int level) {
  const Vec2 d = p - pf.center_m;
  const double half = pf.levels[level].size_m / 2.0;
  if (half - std::abs(d.x) < half - std::abs(d.y)) return {d.x >= 0 ? 1.0 : -1.0, 0.0};
  return {0.0, d.y >= 0 ? 1.0 : -1.0};
}

// Where a swing foot aimed at `target` actually lands, from `from` at height `from_h`.
Vec2 resolve_touchdown(const SimModel& m, Vec2 from, double from_h, Vec2 target) {
  const GaitModel& g = m.robot.gait;
  const double r = m.robot.body.foot_radius_m;
  if (!m.course.platform) return target;
  // A riser taller than the swing clearance stops the foot just in front of it.
  if (terrain_at(m, target).height_m - from_h > g.swing_clearance_m) {
    const Vec2 d = target - from;
    const double len = norm(d);
    const int n = std::max(1, static_cast<int>(len / 0.005));
    Vec2 last_ok = from;
    for (int i = 1; i <= n; ++i) {
      const Vec2 p = from + (static_cast<double>(i) / n) * d;
      if (terrain_at(m, p).height_m - from_h > g.swing_clearance_m) break;
      last_ok = p;
    }
    target = len > 0 ? last_ok - (r / len) * d : last_ok;
  }
  // Too little tread under the foot: it slides off over the edge onto the level below.
  const TerrainPoint tp = terrain_at(m, target);
  if (tp.level >= 0 && tp.edge_distance_m < g.min_tread_purchase_m) {
    const Vec2 out = edge_normal(*m.course.platform, target, tp.level);
    target = target + (tp.edge_distance_m + r) * out;
  }
  return target;
}

void touchdown(const SimModel& m, SimState& s, int i, bool squaring) {
  const RobotModel& rm = m.robot;
  const auto nominal = rm.nominal_feet_body_m();
  const double stance_s = rm.gait.stance_duty / rm.gait.trot_frequency_hz;
  // Raibert placement: half a stance of travel ahead, rotated by half a stance of yaw.
  // Stopping, the controller squares its stance: each foot goes back under its hip.
  const Vec2 n = squaring ? Vec2{nominal[i][0], nominal[i][1]}
                          : rotate({nominal[i][0], nominal[i][1]}, s.vyaw_rps * stance_s / 2);
  const Vec2 ahead = squaring ? Vec2{0.0, 0.0}
                              : Vec2{s.ground_speed_mps * stance_s / 2, s.vy_mps * s.stall_fraction * stance_s / 2};
  Vec2 target = body_to_world(s.pose, n + ahead);
  FootState& f = s.feet[i];
  const double zone = rm.gait.stairs_zone_m;
  const bool near_stairs = m.course.platform && (terrain_at(m, target).level >= 0 ||
                                                 m.course.platform->level_at(target + Vec2{zone, zone}) >= 0 ||
                                                 m.course.platform->level_at(target - Vec2{zone, zone}) >= 0);
  const double sigma = near_stairs ? rm.gait.edge_slip_sigma_m : rm.gait.touchdown_sigma_m;
  target = target + Vec2{s.rng_gait.normal(sigma), s.rng_gait.normal(sigma)};
  target = resolve_touchdown(m, f.position_m, f.liftoff_height_m, target);
  const TerrainPoint tp = terrain_at(m, target);

  const double drop = f.liftoff_height_m - tp.height_m;
  if ((i == kFR || i == kFL) && drop > rm.attitude.blind_drop_tolerance_m && !s.fallen &&
      (s.ground_speed_mps > rm.attitude.stumble_speed_mps ||
       (s.vx_mps > 0.0 && -s.ax_mps2 > rm.attitude.stumble_braking_mps2)) &&
      s.pitch_rad > deg_to_rad(-rm.attitude.stumble_max_nose_up_deg)) {
    // A blind step down at walking speed, or while braking (the brake dives the nose onto the front
    // legs and the one that finds no ground cannot hold the dive): the trot trips and the body pitches
    // into the step. The deliberate descent walks down at a slow constant speed and does not.
    s.pitch_rate_rps += deg_to_rad(rm.attitude.stumble_pitch_rate_dps);
    s.events.push_back({s.t_s, EventKind::stumble, std::string(kFootNames[i]) + " foot stepped down " +
                                              std::to_string(drop) + " m at " + std::to_string(s.ground_speed_mps) +
                                              " m/s, braking " + std::to_string(std::max(0.0, -s.ax_mps2)) + " m/s^2"});
  }
  if (drop < -rm.gait.step_up_min_m) {
    ++s.step_ups;
    // Each step up a riser slips a little; the odometry keeps the error (Section 4.5: +-0.1 m).
    const double slip = s.odom_stair_slip_m + s.rng_odom.normal(rm.odometry.stair_slip_m_per_step / 3.0);
    s.odom_m = s.odom_m + slip * unit_from_yaw(s.est_yaw_rad);
  }
  f.position_m = target;
  f.height_m = tp.height_m;
  f.level = tp.level;
  f.edge_distance_m = tp.edge_distance_m;
  f.in_stance = true;
  f.touchdown_t_s = s.t_s;
}

}  // namespace

void gait_update(const SimModel& m, SimState& s, double dt) {
  const GaitModel& g = m.robot.gait;
  if (s.mode == SportMode::fallen || s.mode == SportMode::damping) {
    s.stepping = false;
    return;
  }
  const bool commanded = s.mode == SportMode::locomotion &&
                         (std::abs(s.target_vx_mps) > 1e-3 || std::abs(s.target_vy_mps) > 1e-3 ||
                          std::abs(s.target_vyaw_rps) > 1e-3);
  const bool moving = std::abs(s.vx_mps) > g.stand_speed_mps || std::abs(s.vy_mps) > g.stand_speed_mps ||
                      std::abs(s.vyaw_rps) > g.stand_yaw_rps;
  if (!s.stepping) {
    if (commanded || moving) s.stepping = true;
    else return;
  }
  if (commanded) s.squared_up = {false, false, false, false};
  s.gait_phase = std::fmod(s.gait_phase + g.trot_frequency_hz * dt, 1.0);
  bool all_down = true;
  for (int i = 0; i < 4; ++i) {
    FootState& f = s.feet[i];
    const bool stance = stance_at(i, s.gait_phase, g.stance_duty);
    if (f.in_stance && !stance) {
      f.in_stance = false;
      f.liftoff_height_m = f.height_m;
    } else if (!f.in_stance && stance) {
      const bool squaring = !commanded && !moving;
      touchdown(m, s, i, squaring);
      if (squaring) s.squared_up[i] = true;
    }
    all_down = all_down && f.in_stance;
  }
  // Standing still: stop stepping at the next moment all four feet are down.
  const bool squared = std::all_of(s.squared_up.begin(), s.squared_up.end(), [](bool b) { return b; });
  if (!commanded && !moving && all_down && squared) s.stepping = false;
}

}  // namespace s2d::sim
