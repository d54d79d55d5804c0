#include "shared/analysis/feasibility/sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace s2d::feasibility {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<Vec2, 4> body_corners(const Footprint& f) {
  const double a = f.half_l(), b = f.half_w();
  // front-left, rear-left, rear-right, front-right (CCW in the body frame)
  return {Vec2{a, b}, Vec2{-a, b}, Vec2{-a, -b}, Vec2{a, -b}};
}

void finish_piece(Piece& p) {
  p.max_x = -kInf;
  p.min_y = kInf;
  for (int i = 0; i < p.n; ++i) {
    p.max_x = std::max(p.max_x, p.v[i].rel.x);
    p.min_y = std::min(p.min_y, p.v[i].rel.y);
  }
}

void add_pose(Sweep& s, Vec2 centre, double yaw_rad, double t) {
  Piece p;
  p.n = 4;
  const auto c = body_corners(s.footprint);
  for (int i = 0; i < 4; ++i) p.v[i] = {centre + rotate(c[i], yaw_rad), c[i], t};
  finish_piece(p);
  s.pieces.push_back(p);
}

void add_point(Sweep& s, Vec2 rel, Vec2 body, double t) {
  Piece p;
  p.n = 1;
  p.v[0] = {rel, body, t};
  finish_piece(p);
  s.pieces.push_back(p);
}

// Rotation about the body point `pivot` from yaw0 to yaw1 (degrees), starting with the body centre
// at centre0; maneuver parameter runs t0 -> t1. Returns the body centre at the end.
Vec2 add_rotation(Sweep& s, Vec2 centre0, double yaw0_deg, double yaw1_deg, Vec2 pivot, double t0,
                  double t1) {
  const double span = std::abs(yaw1_deg - yaw0_deg);
  const int n = std::max(1, static_cast<int>(std::ceil(span / s.yaw_step_deg - 1e-9)));
  const Vec2 pivot_w = centre0 + rotate(pivot, deg_to_rad(yaw0_deg));
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    const double yaw = deg_to_rad(yaw0_deg + (yaw1_deg - yaw0_deg) * f);
    add_pose(s, pivot_w - rotate(pivot, yaw), yaw, t0 + (t1 - t0) * f);
  }
  // Exact extremes of every corner's arc in the four axis directions, so the walls' extreme
  // contacts do not depend on the yaw sampling.
  const double lo = std::min(yaw0_deg, yaw1_deg), hi = std::max(yaw0_deg, yaw1_deg);
  for (const Vec2 c : body_corners(s.footprint)) {
    const Vec2 arm = c - pivot;  // body frame, from the pivot
    const double r = norm(arm);
    if (r == 0.0) continue;
    const double a_body = rad_to_deg(std::atan2(arm.y, arm.x));
    for (int dir = 0; dir < 4; ++dir) {
      const double beta = 90.0 * dir;
      // world angle = a_body + yaw; find yaw in [lo, hi] with a_body + yaw = beta (mod 360)
      double yaw = beta - a_body;
      yaw -= 360.0 * std::floor((yaw - lo) / 360.0);
      if (yaw > hi) continue;
      const double f = (yaw - yaw0_deg) / (yaw1_deg - yaw0_deg);
      add_point(s, pivot_w + r * unit_from_yaw(deg_to_rad(beta)), c, t0 + (t1 - t0) * f);
    }
  }
  return pivot_w - rotate(pivot, deg_to_rad(yaw1_deg));
}

// Straight push of the body at constant yaw from centre0 to centre1: each corner's path (the union
// of the translates is the hull of the two end poses, whose extra edges are these paths).
void add_push(Sweep& s, Vec2 centre0, Vec2 centre1, double yaw_rad, double t0, double t1) {
  for (const Vec2 c : body_corners(s.footprint)) {
    Piece p;
    p.n = 2;
    p.v[0] = {centre0 + rotate(c, yaw_rad), c, t0};
    p.v[1] = {centre1 + rotate(c, yaw_rad), c, t1};
    finish_piece(p);
    s.pieces.push_back(p);
  }
}

void finish_sweep(Sweep& s) {
  std::vector<SweptVertex> all;
  s.min_x = kInf;
  s.max_y = -kInf;
  for (const Piece& p : s.pieces) {
    for (int i = 0; i < p.n; ++i) {
      all.push_back(p.v[i]);
      s.min_x = std::min(s.min_x, p.v[i].rel.x);
      s.max_y = std::max(s.max_y, p.v[i].rel.y);
    }
  }
  // Andrew's monotone chain.
  std::sort(all.begin(), all.end(), [](const SweptVertex& a, const SweptVertex& b) {
    return a.rel.x < b.rel.x || (a.rel.x == b.rel.x && a.rel.y < b.rel.y);
  });
  std::vector<SweptVertex> h(2 * all.size());
  size_t k = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    while (k >= 2 && cross(h[k - 1].rel - h[k - 2].rel, all[i].rel - h[k - 2].rel) <= 0) --k;
    h[k++] = all[i];
  }
  for (size_t i = all.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 1].rel - h[k - 2].rel, all[i].rel - h[k - 2].rel) <= 0) --k;
    h[k++] = all[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  s.hull = std::move(h);
}

void check_footprint(const Footprint& f) {
  if (!(f.length_m > 0.0) || !(f.width_m > 0.0) || !std::isfinite(f.length_m) || !std::isfinite(f.width_m))
    throw std::invalid_argument("footprint length and width must be positive and finite");
}

void check_step(double yaw_step_deg) {
  if (!(yaw_step_deg > 0.0) || yaw_step_deg > 5.0)
    throw std::invalid_argument("yaw step must be in (0, 5] degrees");
}

// Outer-wall depth of a world point (distance to the closed quadrant x >= 0, y <= 0).
inline double outer_depth(Vec2 p, Wall* w) {
  if (p.x < 0.0) {
    if (p.y > 0.0) {
      *w = Wall::kOuterCorner;
      return std::hypot(p.x, p.y);
    }
    *w = Wall::kOuterLeg1;
    return -p.x;
  }
  if (p.y > 0.0) {
    *w = Wall::kOuterLeg2;
    return p.y;
  }
  return 0.0;
}

// Inner depth g = min(x - C, -C - y) (positive inside the inner block).
inline double inner_g(Vec2 p, double c, Wall* w) {
  const double dx = p.x - c, dy = -c - p.y;
  *w = dx < dy ? Wall::kInnerLeg1 : Wall::kInnerLeg2;
  return std::min(dx, dy);
}

// Deepest point of one piece; `outer` selects whether the outer walls are considered here (they
// are handled through the hull in the fast path).
Contact piece_depth(const Piece& p, Vec2 stop, double c, bool outer) {
  Contact best;
  Wall w = Wall::kNone;
  if (outer) {
    for (int i = 0; i < p.n; ++i) {
      const Vec2 q = stop + p.v[i].rel;
      const double d = outer_depth(q, &w);
      if (d > best.depth_m) best = {d, w, q, p.v[i].body, p.v[i].t};
    }
  }
  if (p.max_x + stop.x <= c || p.min_y + stop.y >= -c) return best;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 q = stop + p.v[i].rel;
    const double g = inner_g(q, c, &w);
    if (g > best.depth_m) best = {g, w, q, p.v[i].body, p.v[i].t};
  }
  const int edges = p.n == 4 ? 4 : (p.n == 2 ? 1 : 0);
  for (int i = 0; i < edges; ++i) {
    const SweptVertex& a = p.v[i];
    const SweptVertex& b = p.v[(i + 1) % p.n];
    const Vec2 qa = stop + a.rel, qb = stop + b.rel;
    const double sa = qa.x + qa.y, sb = qb.x + qb.y;  // breakline x + y = 0
    if ((sa > 0.0) == (sb > 0.0) || sa == sb) continue;
    const double lam = sa / (sa - sb);
    const Vec2 q = qa + lam * (qb - qa);
    const double g = q.x - c;
    if (g > best.depth_m)
      best = {g, Wall::kInnerCorner, q, a.body + lam * (b.body - a.body), a.t + lam * (b.t - a.t)};
  }
  return best;
}

}  // namespace

const char* wall_name(Wall w) {
  switch (w) {
    case Wall::kNone:
      return "none";
    case Wall::kOuterLeg1:
      return "outer wall of leg 1";
    case Wall::kOuterLeg2:
      return "outer wall of leg 2";
    case Wall::kOuterCorner:
      return "outer corner";
    case Wall::kInnerLeg1:
      return "inner wall of leg 1";
    case Wall::kInnerLeg2:
      return "inner wall of leg 2";
    case Wall::kInnerCorner:
      return "inner corner";
  }
  return "none";
}

Sweep inplace_sweep(const Footprint& f, double yaw_step_deg) {
  check_footprint(f);
  check_step(yaw_step_deg);
  Sweep s;
  s.kind = ManeuverKind::kInPlace;
  s.footprint = f;
  s.yaw_step_deg = yaw_step_deg;
  s.end_offset = add_rotation(s, {0.0, 0.0}, 90.0, 0.0, {0.0, 0.0}, 0.0, 1.0);
  finish_sweep(s);
  return s;
}

Sweep split_sweep(const Footprint& f, double push_m, double pivot_offset_m, double yaw_step_deg) {
  check_footprint(f);
  check_step(yaw_step_deg);
  if (!(push_m >= 0.0) || !std::isfinite(push_m)) throw std::invalid_argument("push must be >= 0 and finite");
  if (!std::isfinite(pivot_offset_m)) throw std::invalid_argument("pivot offset must be finite");
  Sweep s;
  s.kind = ManeuverKind::kSplit;
  s.footprint = f;
  s.push_m = push_m;
  s.pivot_offset_m = pivot_offset_m;
  s.yaw_step_deg = yaw_step_deg;
  const Vec2 pivot{pivot_offset_m, 0.0};
  const Vec2 c1 = add_rotation(s, {0.0, 0.0}, 90.0, 45.0, pivot, 0.0, 1.0);
  const Vec2 c2 = c1 + push_m * unit_from_yaw(deg_to_rad(45.0));
  add_push(s, c1, c2, deg_to_rad(45.0), 1.0, 2.0);
  s.end_offset = add_rotation(s, c2, 45.0, 0.0, pivot, 2.0, 3.0);
  finish_sweep(s);
  return s;
}

Sweep pose_sweep(const Footprint& f, double yaw_rad) {
  check_footprint(f);
  Sweep s;
  s.kind = ManeuverKind::kPose;
  s.footprint = f;
  add_pose(s, {0.0, 0.0}, yaw_rad, 0.0);
  finish_sweep(s);
  return s;
}

double point_depth(Vec2 p, double corridor_m, Wall* wall) {
  Wall w = Wall::kNone;
  double d = outer_depth(p, &w);
  if (d <= 0.0) {
    const double g = inner_g(p, corridor_m, &w);
    d = g > 0.0 ? g : 0.0;
    if (d == 0.0) w = Wall::kNone;
  }
  if (wall) *wall = w;
  return d;
}

Contact max_depth(const Sweep& s, Vec2 stop, double corridor_m, std::vector<Contact>* contacts) {
  Contact best;
  if (contacts) {
    for (const Piece& p : s.pieces) {
      const Contact c = piece_depth(p, stop, corridor_m, true);
      if (c.depth_m > 0.0) contacts->push_back(c);
      if (c.depth_m > best.depth_m) best = c;
    }
    return best;
  }
  Wall w = Wall::kNone;
  for (const SweptVertex& v : s.hull) {
    const Vec2 q = stop + v.rel;
    const double d = outer_depth(q, &w);
    if (d > best.depth_m) best = {d, w, q, v.body, v.t};
  }
  for (const Piece& p : s.pieces) {
    const Contact c = piece_depth(p, stop, corridor_m, false);
    if (c.depth_m > best.depth_m) best = c;
  }
  return best;
}

PhasePose phase_pose(const Sweep& s, double t) {
  switch (s.kind) {
    case ManeuverKind::kInPlace:
      return {"inplace_yaw", 90.0 * t, 0.0};
    case ManeuverKind::kPose:
      return {"pose", 0.0, 0.0};
    case ManeuverKind::kSplit:
      if (t <= 1.0) return {"first_yaw", 45.0 * t, 0.0};
      if (t <= 2.0) return {"push", 45.0, (t - 1.0) * s.push_m};
      return {"second_yaw", 45.0 + 45.0 * (t - 2.0), s.push_m};
  }
  return {"pose", 0.0, 0.0};
}

std::string body_feature(const Footprint& f, Vec2 body) {
  const double a = f.half_l(), b = f.half_w();
  const double tol = 1e-9 * std::max(1.0, f.length_m);
  const bool on_x = std::abs(std::abs(body.x) - a) <= tol;
  const bool on_y = std::abs(std::abs(body.y) - b) <= tol;
  const std::string fr = body.x > 0.0 ? "front" : "rear";
  const std::string lr = body.y > 0.0 ? "left" : "right";
  if (on_x && on_y) return fr + "-" + lr + " corner";
  if (on_y) return lr + " side";
  if (on_x) return fr + " edge";
  return "interior";
}

}  // namespace s2d::feasibility
