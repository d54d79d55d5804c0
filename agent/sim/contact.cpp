// Footprint contact with the walls and the obstacle. The footprint is the standing body's
// 0.75 x 0.35 m rectangle with rounded corners (Table 3; the head and rump taper inside it).
//
// Quasi-static and rigid: the locomotion controller moves the body as a velocity servo, and the
// walls take away the part of that motion they do not admit. Each step, every penetration is
// removed by displacing the body along the contact normal, shared between translation and yaw as
// the legs' resistance shares it (weighted by the radius of gyration); the body's slip along a wall
// is then held back by Coulomb friction, at most mu times the normal push. What touches matters:
// the footprint's flanks and corners are the splayed legs, its ends the shell; the shell and a
// stance leg grip the wall (wall_friction), a leg in swing is being carried and slides along it
// (swing_leg_friction). One wall deflects the body: a yaw whose rear swings into it shoves the
// body off and keeps turning, slower. Two contacts on opposite sides of the body can lock it, as a
// drawer pushed off its axis jams: the yaw stalls while the touching legs are planted and gives a
// little at each of their swings, so a wedge either works loose (the paper's baseline that touches
// a wall and still gets through) or holds. The gait keeps stepping against a body that does not
// turn; when the walls have held the commanded yaw stalled for jam_time_s a foot is caught and the
// robot falls (the paper's baseline failures, Section 6.3). Which happens follows from the stop
// pose and the gait phase when the body is pressed, nothing is drawn. The body's velocity is set to the
// motion it actually made, so the gyro and leg odometry see the wall stop it.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "agent/sim/sim.hpp"
#include "shared/math/geometry.hpp"

namespace s2d::sim {
namespace {

constexpr int kMaxPasses = 24;          // Gauss-Seidel passes over the contacts per step
constexpr double kTolerance_m = 1e-6;   // penetration treated as none
constexpr double kReleaseGap_m = 5e-4;  // a touching body is clear once this far from every wall

struct Edge {
  Vec2 a, b;
  double half_thickness_m;
  const std::string* name;
};

// One edge's contact during this step.
struct Touch {
  bool active = false;
  Vec2 normal;                 // world, from the wall towards the body
  Vec2 point_body_m;           // the touching point of the footprint, body frame
  double pushed_m = 0.0;       // normal displacement the wall imposed this step
  double first_depth_m = 0.0;  // penetration found before anything was removed
};

// Displaces the body by `d` (m) at the body point `p_world` along the unit direction `u`, in the
// legs' metric (translation against yaw weighted by the radius of gyration).
void displace(SimState& s, double rg, Vec2 p_world, Vec2 u, double d) {
  const double k = cross(p_world - s.pose.position_m, u) / rg;
  const double lambda = d / (1.0 + k * k);
  s.pose.position_m = s.pose.position_m + lambda * u;
  s.pose.yaw_rad += lambda * k / rg;
}

// Removes the penetration of one edge; returns the penetration it found (negative: the gap).
double resolve(const SimModel& m, SimState& s, const Edge& e, Touch* t) {
  const BodyModel& b = m.robot.body;
  const double r = b.footprint_corner_radius_m;
  const OrientedRect core{s.pose.position_m, s.pose.yaw_rad, b.footprint_length_m / 2 - r,
                          b.footprint_width_m / 2 - r};
  const ClosestPair cp = rect_segment(core, e.a, e.b);
  const double pen = r + e.half_thickness_m - cp.distance_m;
  if (pen <= kTolerance_m || t == nullptr) return pen;
  Vec2 n = cp.on_a - cp.on_b;
  double len = norm(n);
  if (len < 1e-9) {  // the core itself overlaps the wall: push towards the body centre
    n = s.pose.position_m - cp.on_b;
    len = norm(n);
  }
  if (len < 1e-9) return pen;
  n = (1.0 / len) * n;
  const Vec2 p = cp.on_a - r * n;
  if (!t->active) {
    t->active = true;
    t->first_depth_m = pen;
  }
  t->normal = n;
  t->point_body_m = world_to_body(s.pose, p);
  t->pushed_m += pen;
  displace(s, m.robot.contact.rotational_radius_m, p, n, pen);
  return pen;
}

double normal_passes(const SimModel& m, SimState& s, const std::vector<Edge>& edges,
                     std::vector<Touch>& touch) {
  double worst = 0.0;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    worst = 0.0;
    for (std::size_t i = 0; i < edges.size(); ++i)
      worst = std::max(worst, resolve(m, s, edges[i], &touch[i]));
    if (worst <= kTolerance_m) break;
  }
  return worst;
}

// The pose the body had before the locomotion controller moved it this step (base_motion.cpp
// moved it by its velocity over dt, turning it about the yaw pivot).
Pose2 pose_before_step(const SimModel& m, const SimState& s, double dt) {
  Pose2 p = s.pose;
  const SportModel& sp = m.robot.sport;
  const double pivot_m =
      sp.yaw_pivot_ahead_m * std::max(0.0, 1.0 - std::abs(s.ground_speed_mps) / sp.yaw_pivot_fade_speed_mps);
  const double vy_body = s.vy_mps * s.stall_fraction - pivot_m * s.vyaw_rps;
  p.position_m = p.position_m - dt * rotate({s.ground_speed_mps, vy_body}, s.pose.yaw_rad);
  p.yaw_rad -= s.vyaw_rps * dt;
  return p;
}

// The Coulomb coefficient at a touching point of the footprint (body frame). The footprint's flanks and
// corners are the legs (the shell is much narrower than the splayed stance): a leg in swing brushes the
// wall while it is being lifted and carried, and slides along it; a stance leg and the shell grip.
double friction_at(const SimModel& m, const SimState& s, Vec2 point_body_m) {
  const ContactModel& cm = m.robot.contact;
  if (std::abs(point_body_m.y) <= cm.shell_half_width_m || !s.stepping) return cm.wall_friction;
  const int leg = (point_body_m.x >= 0 ? 0 : 2) + (point_body_m.y >= 0 ? 1 : 0);  // FR, FL, RR, RL
  return s.feet[leg].in_stance ? cm.wall_friction : cm.swing_leg_friction;
}

// The course's walls and the obstacle's four sides, as edges the footprint can touch.
std::vector<Edge> course_edges(const Course& course) {
  std::vector<Edge> edges;
  edges.reserve(course.walls.size() + 4 * course.obstacles.size());
  for (const auto& w : course.walls) edges.push_back({w.from_m, w.to_m, w.thickness_m / 2, &w.name});
  for (const auto& o : course.obstacles) {
    const auto c = OrientedRect{o.center_m, o.yaw_rad, o.size_x_m / 2, o.size_y_m / 2}.corners();
    for (int i = 0; i < 4; ++i) edges.push_back({c[i], c[(i + 1) % 4], 0.0, &o.name});
  }
  return edges;
}

// The motion the locomotion controller asks for this step (none while it is not walking).
struct AskedMotion {
  Vec2 v_mps;    // world frame
  double w_rps;  // yaw rate, after the in-place gait's efficiency
};

AskedMotion asked_motion(const SimModel& m, const SimState& s) {
  const bool walking = s.mode == SportMode::locomotion && s.t_s >= s.gait_pause_until_s;
  const double yaw_eff = s.inplace_gait ? m.robot.sport.inplace_yaw_efficiency : 1.0;
  const Vec2 v_asked = walking ? rotate({s.target_vx_mps, s.target_vy_mps}, s.pose.yaw_rad) : Vec2{0, 0};
  const double w_asked = walking ? s.target_vyaw_rps * yaw_eff : 0.0;
  return {v_asked, w_asked};
}

// Coulomb friction. Quasi-statically the legs drive the body as a velocity servo, so the force
// at a contact is the impulse that cancels the motion the controller asks for there: its normal
// part pushes into the wall, its tangential part drags along it. Within the friction cone
// (|tangential| <= wall_friction x normal) the touching point sticks: its slip this step is taken
// back; outside it the point slides, held back only by wall_friction x the normal impulse.
// Returns whether any edge was touched.
bool hold_back_slip(const SimModel& m, SimState& s, const std::vector<Touch>& touch, const Pose2& start,
                    const AskedMotion& asked, double dt) {
  const Vec2 v_asked = asked.v_mps;
  const double w_asked = asked.w_rps;
  const double rg = m.robot.contact.rotational_radius_m;
  bool any = false;
  for (std::size_t i = 0; i < touch.size(); ++i) {
    const Touch& t = touch[i];
    if (!t.active) continue;
    any = true;
    const double mu = friction_at(m, s, t.point_body_m);
    if (mu <= 0.0) continue;
    const Vec2 now = body_to_world(s.pose, t.point_body_m);
    const Vec2 lever = now - s.pose.position_m;
    const Vec2 n = t.normal;
    const Vec2 tangent{-n.y, n.x};
    const Vec2 asked_at_point = dt * (v_asked + w_asked * Vec2{-lever.y, lever.x});
    const double drive_n = std::max(t.pushed_m, -dot(asked_at_point, n));  // into the wall, m
    const double drive_t = dot(asked_at_point, tangent);                   // along it, m
    // The contact point's response to unit impulses along n and t (the legs' metric).
    const double kn = cross(lever, n) / rg, kt = cross(lever, tangent) / rg;
    const double ann = 1.0 + kn * kn, att = 1.0 + kt * kt, ant = kn * kt;
    const double det = ann * att - ant * ant;
    const double lambda_n = (att * drive_n + ant * drive_t) / det;  // impulse that cancels both
    const double lambda_t = (-ant * drive_n - ann * drive_t) / det;
    const Vec2 slip = now - body_to_world(start, t.point_body_m);
    const double along = dot(slip, tangent);
    const bool sticks = lambda_n > 0.0 && std::abs(lambda_t) <= mu * lambda_n;
    const double held =
        sticks ? std::abs(along) : std::min(std::abs(along), att * mu * std::max(0.0, lambda_n));
    if (held > 0.0) displace(s, rg, now, tangent, along > 0 ? -held : held);
  }
  return any;
}

// What the step's contacts came to: the deepest first penetration and whose edge it was.
struct TouchSummary {
  double deepest_m = 0.0;
  const std::string* with = nullptr;  // the deepest edge's name (none: no edge touched)
  int touching_edges = 0;
};

TouchSummary summarise(const std::vector<Edge>& edges, const std::vector<Touch>& touch) {
  TouchSummary r;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!touch[i].active) continue;
    ++r.touching_edges;
    if (touch[i].first_depth_m >= r.deepest_m) {
      r.deepest_m = touch[i].first_depth_m;
      r.with = edges[i].name;
    }
  }
  return r;
}

// The walls took part of the step's motion: the body's velocity becomes the motion it actually made,
// and the time the commanded yaw has stalled against them accumulates (or resets).
void take_motion_made(const ContactModel& cm, SimState& s, const Pose2& moved, double w_asked, bool pushed,
                      bool touching, double dt) {
  if (pushed && dt > 0.0) {
    // The walls took this much of the step's motion: the body moves as it actually did.
    const Vec2 shift_body = rotate(s.pose.position_m - moved.position_m, -s.pose.yaw_rad);
    const double yaw_made = s.vyaw_rps + (s.pose.yaw_rad - moved.yaw_rad) / dt;
    s.vx_mps += shift_body.x / dt;
    s.vy_mps += shift_body.y / dt;
    // Stalled: the controller asks for a yaw the walls do not let the body make.
    const double asked = w_asked;
    const bool stalled =
        std::abs(asked) > cm.jam_min_yaw_rps && yaw_made * asked < cm.jam_stall_fraction * asked * asked;
    s.vyaw_rps = yaw_made;
    s.yaw_jam_s = stalled ? s.yaw_jam_s + dt : 0.0;
  } else if (!touching) {
    s.yaw_jam_s = 0.0;
  }
}

// Contact begins or ends; a leg jammed deep into a wall, or a yaw held stalled too long, is a fall.
void report_contact(const ContactModel& cm, SimState& s, const TouchSummary& t, bool touching) {
  const double deepest = t.deepest_m;
  const std::string* with = t.with;
  s.penetration_m = deepest;
  s.max_penetration_m = std::max(s.max_penetration_m, deepest);
  if (touching && !s.in_contact) {
    s.events.push_back(
        {s.t_s, EventKind::contact_begin, "footprint touches " + (with ? *with : std::string("a wall"))});
  } else if (!touching && s.in_contact) {
    s.events.push_back({s.t_s, EventKind::contact_end, "footprint clear"});
  }
  s.in_contact = touching;
  if (s.fallen) return;
  const std::string name = with ? *with : std::string("a wall");
  const bool deep = deepest > cm.jam_depth_m;
  if (deep || s.yaw_jam_s > cm.jam_time_s) {
    s.fallen = true;
    s.fall_direction = 0;
    s.mode = SportMode::fallen;
    s.stepping = false;
    s.events.push_back(
        {s.t_s, EventKind::fall,
         deep ? "a leg jammed against " + name + " (penetration " + std::to_string(deepest) + " m)"
              : "wedged against " + name + ": the walls held the commanded yaw stalled for " +
                    std::to_string(s.yaw_jam_s) + " s and a foot was caught"});
  }
}

}  // namespace

void contact_update(const SimModel& m, SimState& s, double dt) {
  if (m.course.walls.empty() && m.course.obstacles.empty()) return;
  const std::vector<Edge> edges = course_edges(m.course);
  const Pose2 start = pose_before_step(m, s, dt);
  const Pose2 moved = s.pose;
  std::vector<Touch> touch(edges.size());
  normal_passes(m, s, edges, touch);
  const AskedMotion asked = asked_motion(m, s);
  if (hold_back_slip(m, s, touch, start, asked, dt)) normal_passes(m, s, edges, touch);

  const TouchSummary summary = summarise(edges, touch);
  // Resting against a wall with no push this step is still touching it (no contact flicker).
  double nearest_gap_m = 1e9;
  if (summary.touching_edges == 0 && s.in_contact)
    for (const auto& e : edges) nearest_gap_m = std::min(nearest_gap_m, -resolve(m, s, e, nullptr));
  const bool touching = summary.touching_edges > 0 || nearest_gap_m < kReleaseGap_m;

  take_motion_made(m.robot.contact, s, moved, asked.w_rps, summary.touching_edges > 0, touching, dt);
  report_contact(m.robot.contact, s, summary, touching);
}

}  // namespace s2d::sim
