#include "shared/analysis/feasibility/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace s2d::feasibility {
namespace {

const double kSqrt2 = std::sqrt(2.0);

double depth_at(const Sweep& s, Vec2 stop, double c) {
  return max_depth(s, stop, c).depth_m;
}

// The north-west-most stop position the outer walls and the arrival/departure lanes allow. It does
// not depend on C: arrival needs x0 >= W/2, the outer walls x0 >= -min_x and y0 <= -max_y,
// departure y0 + ey <= -W/2.
Vec2 nw_stop(const Sweep& s) {
  const double b = s.footprint.half_w();
  return {std::max(b, -s.min_x), std::min(-b - s.end_offset.y, -s.max_y)};
}

// Smallest C >= lo for which `contact_free(C)` holds, given that it is monotone in C.
template <class F>
double smallest_corridor(double lo, F contact_free) {
  if (contact_free(lo)) return lo;
  double hi = std::max(lo, 1e-3) * 2.0;
  for (int i = 0; i < 80 && !contact_free(hi); ++i) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (contact_free(mid) ? hi : lo) = mid;
  }
  return hi;
}

Vec2 clamp_to(const StopBox& b, Vec2 p) {
  return {std::clamp(p.x, b.x_lo, b.x_hi), std::clamp(p.y, b.y_lo, b.y_hi)};
}

// Maximum over a 1-D interval of a function that is unimodal near its sampled maximum.
template <class F>
std::pair<double, double> maximise(double lo, double hi, int samples, F f) {
  double best_x = lo, best_f = f(lo);
  const double h = (hi - lo) / (samples - 1);
  for (int i = 1; i < samples; ++i) {
    const double x = lo + h * i;
    const double v = f(x);
    if (v > best_f) best_f = v, best_x = x;
  }
  double a = std::max(lo, best_x - h), b = std::min(hi, best_x + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 60; ++i) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
    }
  }
  for (const auto& [x, v] : {std::pair{x1, f1}, std::pair{x2, f2}}) {
    if (v > best_f) best_f = v, best_x = x;
  }
  return {best_x, best_f};
}

template <class F>
std::pair<double, double> minimise(double lo, double hi, int samples, F f) {
  auto r = maximise(lo, hi, samples, [&](double x) { return -f(x); });
  return {r.first, -r.second};
}

}  // namespace

double swept_diameter(const Footprint& f) {
  return std::hypot(f.length_m, f.width_m);
}
double disc_ratio() {
  return 2.0 * (2.0 - kSqrt2);
}
double disc_bound(const Footprint& f) {
  return swept_diameter(f) / disc_ratio();
}
double inplace_closed_form(const Footprint& f) {
  return 0.5 * (swept_diameter(f) + f.width_m);
}
double any_motion_closed_form(const Footprint& f) {
  return (f.length_m + 2.0 * f.width_m) / (2.0 * kSqrt2);
}
double split_outer_closed_form(const Footprint& f, double push_m) {
  return f.half_w() +
         std::max((f.length_m + f.width_m) / (2.0 * kSqrt2), 0.5 * swept_diameter(f) - push_m / kSqrt2);
}

double inscribed_disc_diameter(double c) {
  if (!(c > 0.0) || !std::isfinite(c)) throw std::invalid_argument("corridor width must be positive");
  // A disc of radius r sits best in the junction tangent to both outer walls, centre (r, -r)
  // (any other centre is closer to the inner block); it fits while its distance to the inner
  // block {x > C, y < -C} is at least r.
  auto fits = [c](double r) {
    const Vec2 p{r, -r};
    return std::hypot(std::max(0.0, c - p.x), std::max(0.0, p.y + c)) >= r;
  };
  double lo = 0.0, hi = c;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return 2.0 * lo;
}

StopBox stop_box(const Sweep& s, double c) {
  const double b = s.footprint.half_w();
  const double ey = s.end_offset.y;
  StopBox box;
  if (c >= s.footprint.width_m) {
    box.x_lo = b;
    box.x_hi = c - b;
    box.y_lo = -c + b - ey;
    box.y_hi = -b - ey;
  } else {
    box.forced = true;
    box.x_lo = box.x_hi = 0.5 * c;
    box.y_lo = box.y_hi = -0.5 * c - ey;
  }
  return box;
}

bool feasible(const Sweep& s, double c) {
  if (!(c >= s.footprint.width_m)) return false;
  const StopBox box = stop_box(s, c);
  const Vec2 p = nw_stop(s);
  const double slack = 1e-12 * std::max(1.0, c);
  if (p.x > box.x_hi + slack || p.y < box.y_lo - slack) return false;
  return depth_at(s, p, c) <= kContactTolerance_m;
}

double boundary(const Sweep& s, Vec2* stop) {
  const Vec2 p = nw_stop(s);
  const double b = s.footprint.half_w();
  // Arrival x0 <= C - b, departure y0 + ey >= -C + b, and C >= W for the legs themselves.
  const double lo = std::max({s.footprint.width_m, p.x + b, b - s.end_offset.y - p.y});
  if (stop) *stop = p;
  return smallest_corridor(lo, [&](double c) { return depth_at(s, p, c) <= kContactTolerance_m; });
}

Residual residual(const Sweep& s, double c) {
  const StopBox box = stop_box(s, c);
  // Level tau is reachable when the NW-most stop position whose outer-wall depth is at most tau
  // has total depth at most tau (moving north-west only lowers the inner-corner depth).
  auto point = [&](double tau) { return clamp_to(box, {-s.min_x - tau, -s.max_y + tau}); };
  auto ok = [&](double tau) { return depth_at(s, point(tau), c) <= tau + kContactTolerance_m; };
  double tau = 0.0;
  if (!ok(0.0)) {
    double lo = 0.0, hi = 1e-3;
    for (int i = 0; i < 80 && !ok(hi); ++i) lo = hi, hi *= 2.0;
    for (int i = 0; i < 100 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? hi : lo) = mid;
    }
    tau = hi;
  }
  Vec2 best = point(tau);
  double best_d = depth_at(s, best, c);
  // Polish by a compass search over the box (guards the bisection's one approximation: a point
  // deep in both outer walls at once, which the half-plane levels do not see).
  if (best_d > kContactTolerance_m && !box.forced) {
    const double dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    for (double step = 0.01 * std::max(1.0, c); step > 1e-10;) {
      bool improved = false;
      for (const auto& d : dirs) {
        const Vec2 q = clamp_to(box, {best.x + step * d[0], best.y + step * d[1]});
        const double v = depth_at(s, q, c);
        if (v < best_d - 1e-13) best = q, best_d = v, improved = true;
      }
      if (!improved) step *= 0.5;
    }
  }
  Residual r;
  r.stop = best;
  std::vector<Contact> all;
  r.worst = max_depth(s, best, c, &all);
  r.depth_m = r.worst.depth_m;
  if (r.depth_m <= kContactTolerance_m) {
    r.depth_m = 0.0;
    return r;
  }
  // One contact per (wall, body feature): its deepest depth, located at the earliest moment it
  // comes within 1 nm of that depth. Keep those within 0.1 mm of the worst, in time order.
  std::map<std::pair<int, std::string>, Contact> groups;
  for (const Contact& k : all) {
    const auto key = std::make_pair(static_cast<int>(k.wall), body_feature(s.footprint, k.body));
    auto it = groups.find(key);
    if (it == groups.end()) {
      groups.emplace(key, k);
    } else if (k.depth_m > it->second.depth_m + 1e-9 ||
               (k.depth_m > it->second.depth_m - 1e-9 && k.t < it->second.t)) {
      it->second = k;
    }
  }
  for (const auto& [key, k] : groups) {
    if (k.depth_m >= r.depth_m - 1e-4) r.contacts.push_back(k);
  }
  std::sort(r.contacts.begin(), r.contacts.end(),
            [](const Contact& a, const Contact& b) { return a.t < b.t; });
  // The reported location: the deepest, and among near-ties (1 um) the earliest.
  for (const Contact& k : r.contacts) {
    if (k.depth_m >= r.depth_m - 1e-6) {
      r.worst = k;
      break;
    }
  }
  return r;
}

double slice_bound(const Footprint& f, double yaw_deg) {
  const Sweep s = pose_sweep(f, deg_to_rad(yaw_deg));
  const Vec2 p{-s.min_x, -s.max_y};  // pushed against both outer walls
  return smallest_corridor(f.width_m, [&](double c) { return depth_at(s, p, c) <= kContactTolerance_m; });
}

AnyMotion any_motion(const Footprint& f) {
  // The footprint's yaw must run from 90 (aligned in leg 1) to 0 or 180 (aligned in leg 2). At each
  // yaw the placements in the corner form a connected set whose NW-most member moves
  // continuously, so a motion exists iff every yaw on the way admits a placement.
  auto slice = [&](double yaw) { return slice_bound(f, yaw); };
  const auto cw = maximise(0.0, 90.0, 91, slice);
  const auto ccw = maximise(90.0, 180.0, 91, slice);
  AnyMotion a;
  if (cw.second <= ccw.second) {
    a.bound_m = cw.second, a.critical_yaw_deg = cw.first, a.other_sense_bound_m = ccw.second;
  } else {
    a.bound_m = ccw.second, a.critical_yaw_deg = ccw.first, a.other_sense_bound_m = cw.second;
  }
  return a;
}

Analysis analyse(const Footprint& f, double c, double d, const Options& o) {
  if (!(c > 0.0) || !std::isfinite(c)) throw std::invalid_argument("corridor width must be positive");
  Analysis a;
  a.footprint = f;
  a.corridor_m = c;
  a.push_m = d;
  a.swept_diameter_m = swept_diameter(f);
  a.disc_bound_m = disc_bound(f);
  a.inscribed_disc_diameter_m = inscribed_disc_diameter(c);
  a.inscribed_disc_ratio = a.inscribed_disc_diameter_m / c;

  a.inplace = inplace_sweep(f, o.yaw_step_deg);
  a.inplace_exact_bound_m = boundary(a.inplace, &a.inplace_bound_centre);
  a.inplace_closed_form_m = inplace_closed_form(f);
  a.inplace_residual = residual(a.inplace, c);

  a.split = split_sweep(f, d, 0.0, o.yaw_step_deg);
  a.split_boundary_m = boundary(a.split, &a.split_boundary_stop);
  a.split_outer_closed_form_m = split_outer_closed_form(f, d);
  a.split_residual = residual(a.split, c);

  a.split_best_pivot_boundary_m = a.split_boundary_m;
  a.split_best_pivot_offset_m = 0.0;
  if (o.optimise_pivot && o.pivot_samples >= 3) {
    const double half = f.half_l();
    const double coarse = std::max(o.yaw_step_deg, 0.1);
    const auto best = minimise(-half, half, o.pivot_samples,
                               [&](double e) { return boundary(split_sweep(f, d, e, coarse)); });
    const double at_best = boundary(split_sweep(f, d, best.first, o.yaw_step_deg));
    if (at_best < a.split_best_pivot_boundary_m - 1e-9) {
      a.split_best_pivot_boundary_m = at_best;
      a.split_best_pivot_offset_m = best.first;
    }
  }

  a.any_motion = any_motion(f);
  a.any_motion_closed_form_m = any_motion_closed_form(f);
  return a;
}

const char* region_name(Region r) {
  switch (r) {
    case Region::kInPlaceFeasible:
      return "inplace_feasible";
    case Region::kSplitOnly:
      return "split_only";
    case Region::kNeither:
      return "neither";
  }
  return "neither";
}

std::vector<GridPoint> feasibility_grid(double w, double d, const GridSpec& g, const Options& o) {
  if (g.length_steps < 2 || g.corridor_steps < 2)
    throw std::invalid_argument("grid needs at least 2 steps per axis");
  std::vector<GridPoint> out;
  out.reserve(static_cast<size_t>(g.length_steps) * g.corridor_steps);
  for (int i = 0; i < g.length_steps; ++i) {
    const double l = g.length_min_m + (g.length_max_m - g.length_min_m) * i / (g.length_steps - 1);
    const Footprint f{l, w};
    const Sweep in = inplace_sweep(f, o.yaw_step_deg);
    const Sweep sp = split_sweep(f, d, 0.0, o.yaw_step_deg);
    const double disc = disc_bound(f);
    for (int j = 0; j < g.corridor_steps; ++j) {
      const double c = g.corridor_min_m + (g.corridor_max_m - g.corridor_min_m) * j / (g.corridor_steps - 1);
      const bool inplace_ok = g.disc_inplace ? c >= disc : feasible(in, c);
      Region r = Region::kNeither;
      if (inplace_ok) {
        r = Region::kInPlaceFeasible;
      } else if (feasible(sp, c)) {
        r = Region::kSplitOnly;
      }
      out.push_back({l, c, r});
    }
  }
  return out;
}

}  // namespace s2d::feasibility
