// Corridor-corner feasibility: closed forms derived by hand (derivations in
// shared/analysis/feasibility/README.md), limits, monotonicity and the paper's operating point.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/analysis/feasibility/feasibility.hpp"

namespace s2d::feasibility {
namespace {

const double kS2 = std::sqrt(2.0);
const Footprint kGo2{0.75, 0.35};
constexpr double kPaperC = 0.55;
constexpr double kPaperD = 0.10;
constexpr double kStep = 0.05;  // yaw sampling, deg

double inplace_bound(const Footprint& f) {
  return boundary(inplace_sweep(f, kStep));
}
double split_bound(const Footprint& f, double d) {
  return boundary(split_sweep(f, d, 0.0, kStep));
}

// ---- depth primitives ----------------------------------------------------------------------------

TEST(Depth, PointDepthInEveryWall) {
  const double c = 0.5;
  Wall w;
  EXPECT_DOUBLE_EQ(point_depth({0.2, -0.2}, c, &w), 0.0);
  EXPECT_EQ(w, Wall::kNone);
  EXPECT_DOUBLE_EQ(point_depth({-0.03, -1.0}, c, &w), 0.03);
  EXPECT_EQ(w, Wall::kOuterLeg1);
  EXPECT_DOUBLE_EQ(point_depth({2.0, 0.04}, c, &w), 0.04);
  EXPECT_EQ(w, Wall::kOuterLeg2);
  EXPECT_DOUBLE_EQ(point_depth({-0.03, 0.04}, c, &w), 0.05);
  EXPECT_EQ(w, Wall::kOuterCorner);
  EXPECT_NEAR(point_depth({c + 0.01, -c - 0.5}, c, &w), 0.01, 1e-15);
  EXPECT_EQ(w, Wall::kInnerLeg1);
  EXPECT_NEAR(point_depth({c + 0.5, -c - 0.02}, c, &w), 0.02, 1e-15);
  EXPECT_EQ(w, Wall::kInnerLeg2);
  // Inside leg 1 below the junction, and inside leg 2 right of it: free.
  EXPECT_DOUBLE_EQ(point_depth({c - 0.01, -5.0}, c), 0.0);
  EXPECT_DOUBLE_EQ(point_depth({5.0, -c + 0.01}, c), 0.0);
}

TEST(Depth, AlignedPoseIntoAWall) {
  // Heading north, body centre 0.1 m from leg 1's outer wall with half-width 0.15: 5 cm in.
  const Sweep s = pose_sweep({0.6, 0.3}, deg_to_rad(90.0));
  const Contact k = max_depth(s, {0.10, -1.0}, 0.6);
  EXPECT_NEAR(k.depth_m, 0.05, 1e-12);
  EXPECT_EQ(k.wall, Wall::kOuterLeg1);
  EXPECT_NE(body_feature(s.footprint, k.body).find("left"), std::string::npos);
}

TEST(Depth, InnerCornerPokingIntoTheSide) {
  // Body at yaw 45 deg (heading north-east) on the diagonal through the inner corner, its centre
  // h = 0.06 m north-west of the corner, half-width b = 0.10: the corner pokes b - h into the right
  // side; the deepest body point lies on the diagonal, (b - h)/sqrt 2 from both inner walls.
  const double c = 0.5, b = 0.10, h = 0.06;
  const Sweep s = pose_sweep({0.6, 2 * b}, deg_to_rad(45.0));
  const Vec2 centre = Vec2{c, -c} + (h / kS2) * Vec2{-1.0, 1.0};
  const Contact k = max_depth(s, centre, c);
  EXPECT_NEAR(k.depth_m, (b - h) / kS2, 1e-12);
  EXPECT_EQ(k.wall, Wall::kInnerCorner);
  EXPECT_EQ(body_feature(s.footprint, k.body), "right side");
}

TEST(Depth, BodyFeatureAndPhaseNames) {
  const Footprint f{0.8, 0.4};
  EXPECT_EQ(body_feature(f, {-0.4, 0.2}), "rear-left corner");
  EXPECT_EQ(body_feature(f, {0.4, -0.2}), "front-right corner");
  EXPECT_EQ(body_feature(f, {0.1, 0.2}), "left side");
  EXPECT_EQ(body_feature(f, {0.4, 0.0}), "front edge");
  const Sweep s = split_sweep(f, 0.1, 0.0, 1.0);
  EXPECT_EQ(phase_pose(s, 0.5).phase, "first_yaw");
  EXPECT_DOUBLE_EQ(phase_pose(s, 0.5).turned_deg, 22.5);
  EXPECT_EQ(phase_pose(s, 1.5).phase, "push");
  EXPECT_DOUBLE_EQ(phase_pose(s, 1.5).pushed_m, 0.05);
  EXPECT_EQ(phase_pose(s, 2.5).phase, "second_yaw");
  EXPECT_DOUBLE_EQ(phase_pose(s, 2.5).turned_deg, 67.5);
}

TEST(Sweep, EndsAlignedInLeg2) {
  const Sweep s = split_sweep(kGo2, kPaperD, 0.0, kStep);
  // Yaw 90 -> 45 about the centre, push D at 45 deg, 45 -> 0: the centre moves D/sqrt2 east and north.
  EXPECT_NEAR(s.end_offset.x, kPaperD / kS2, 1e-12);
  EXPECT_NEAR(s.end_offset.y, kPaperD / kS2, 1e-12);
  // The extremes the walls see: west (L+W)/(2 sqrt2) at the 45 deg pose, north the same plus D/sqrt2.
  EXPECT_NEAR(-s.min_x, (0.75 + 0.35) / (2 * kS2), 1e-12);
  EXPECT_NEAR(s.max_y, (0.75 + 0.35 + 2 * kPaperD) / (2 * kS2), 1e-12);
  const Sweep in = inplace_sweep(kGo2, kStep);
  EXPECT_NEAR(-in.min_x, std::hypot(0.75, 0.35) / 2, 1e-12);  // exact arc extremes
  EXPECT_NEAR(in.max_y, std::hypot(0.75, 0.35) / 2, 1e-12);
}

TEST(Sweep, RejectsBadInput) {
  EXPECT_THROW(inplace_sweep({0.0, 0.3}, kStep), std::invalid_argument);
  EXPECT_THROW(inplace_sweep({0.5, -0.3}, kStep), std::invalid_argument);
  EXPECT_THROW(inplace_sweep({0.5, 0.3}, 0.0), std::invalid_argument);
  EXPECT_THROW(split_sweep({0.5, 0.3}, std::nan(""), 0.0, kStep), std::invalid_argument);
  EXPECT_THROW(inscribed_disc_diameter(-1.0), std::invalid_argument);
}

// ---- closed forms --------------------------------------------------------------------------------

TEST(ClosedForm, SweptDiameterAndDiscBound) {
  EXPECT_NEAR(swept_diameter(kGo2), 0.82765, 1e-5);  // paper: 0.83 m
  EXPECT_DOUBLE_EQ(swept_diameter({0.3, 0.4}), 0.5);
  EXPECT_NEAR(disc_ratio(), 1.171573, 1e-6);        // paper: 2(2 - sqrt 2) ~ 1.17
  EXPECT_NEAR(1.0 / disc_ratio(), 0.853553, 1e-6);  // paper: ~0.85
  EXPECT_NEAR(disc_bound(kGo2), 0.70644, 1e-5);     // paper: 0.71 m
}

TEST(ClosedForm, InscribedDiscIs2Times2MinusSqrt2C) {
  for (double c : {0.3, 0.55, 1.0, 3.0})
    EXPECT_NEAR(inscribed_disc_diameter(c), 2 * (2 - kS2) * c, 1e-12 * c);
  // Independent brute force over disc centres anywhere in the L (not only on the diagonal).
  const double c = 0.55;
  double best = 0.0;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const Vec2 p{-0.2 + 1.2 * i / 400.0, 0.2 - 1.2 * j / 400.0};
      if (point_depth(p, c) > 0.0) continue;
      // distance to the walls: outer walls and the inner block
      const double r = std::min({p.x, -p.y, std::hypot(std::max(0.0, c - p.x), std::max(0.0, p.y + c))});
      best = std::max(best, r);
    }
  }
  EXPECT_NEAR(2 * best, 2 * (2 - kS2) * c, 4e-3);
  EXPECT_LE(2 * best, 2 * (2 - kS2) * c + 1e-12);
}

TEST(ClosedForm, InPlaceExactBound) {
  // Both outer walls keep the centre sqrt(L^2+W^2)/2 away (a corner's arc passes due west and due
  // north); arrival along leg 1 and departure along leg 2 add W/2; the inner corner never binds.
  for (const Footprint f :
       {kGo2, Footprint{0.5, 0.5}, Footprint{1.0, 0.2}, Footprint{0.4, 0.35}, Footprint{2.0, 1.5}}) {
    EXPECT_NEAR(inplace_bound(f), inplace_closed_form(f), 1e-9) << f.length_m << " x " << f.width_m;
    EXPECT_NEAR(inplace_closed_form(f), 0.5 * (std::hypot(f.length_m, f.width_m) + f.width_m), 1e-15);
  }
  EXPECT_NEAR(inplace_bound(kGo2), 0.58882, 1e-5);
  // A square of side s: (1 + sqrt 2) s / 2.
  EXPECT_NEAR(inplace_bound({0.5, 0.5}), (1 + kS2) * 0.25, 1e-9);
  // Zero-width limit: a segment of length L rotating about its centre needs L/2.
  EXPECT_NEAR(inplace_bound({0.75, 1e-9}), 0.375, 1e-8);
}

TEST(ClosedForm, InPlaceBoundIsSharp) {
  const Sweep s = inplace_sweep(kGo2, kStep);
  const double c = boundary(s);
  EXPECT_TRUE(feasible(s, c));
  EXPECT_FALSE(feasible(s, c - 1e-4));
  EXPECT_EQ(residual(s, c + 1e-6).depth_m, 0.0);
  EXPECT_NEAR(residual(s, c - 0.01).depth_m, 0.01, 1e-6);
}

TEST(ClosedForm, AnyRigidMotion) {
  // At yaw 45 pushed into the outer corner the body's inner long side must clear the inner corner:
  // (L/2 + W)/sqrt2 <= C, i.e. C >= (L + 2W)/(2 sqrt 2); 45 deg is the tightest yaw.
  for (const Footprint f : {kGo2, Footprint{0.5, 0.5}, Footprint{1.0, 0.2}, Footprint{0.4, 0.35}}) {
    const AnyMotion a = any_motion(f);
    EXPECT_NEAR(a.bound_m, any_motion_closed_form(f), 1e-8) << f.length_m << " x " << f.width_m;
    EXPECT_NEAR(a.critical_yaw_deg, 45.0, 1e-3);
    EXPECT_GE(a.other_sense_bound_m, a.bound_m - 1e-12);  // turning the long way round: never better
  }
  EXPECT_GT(any_motion(kGo2).other_sense_bound_m, any_motion(kGo2).bound_m + 0.1);  // equal only for a square
  EXPECT_NEAR(any_motion(kGo2).bound_m, 0.51265, 1e-5);
  // Ladder limit W -> 0: the classical (a^(2/3) + b^(2/3))^(3/2) = L with a = b = C gives C = L/(2 sqrt 2).
  EXPECT_NEAR(any_motion({0.75, 1e-9}).bound_m, 0.75 / (2 * kS2), 1e-8);
  // The slice at yaw 45 alone reproduces the closed form; aligned slices need only C = W.
  EXPECT_NEAR(slice_bound(kGo2, 45.0), any_motion_closed_form(kGo2), 1e-9);
  EXPECT_NEAR(slice_bound(kGo2, 90.0), 0.35, 1e-9);
}

TEST(ClosedForm, SplitBoundaryGo2) {
  // At the 45 deg pose the trailing corner sits (L+W)/(2 sqrt2) west of the centre, and the centre
  // can be no further east than C - W/2 (arrival along leg 1): C >= W/2 + (L+W)/(2 sqrt2). The
  // departure gives the same by symmetry; the inner corner does not bind for D = 0.10.
  const double expected = 0.5 * 0.35 + (0.75 + 0.35) / (2 * kS2);
  EXPECT_NEAR(split_bound(kGo2, kPaperD), expected, 1e-9);
  EXPECT_NEAR(split_bound(kGo2, kPaperD), 0.56391, 1e-5);
  EXPECT_NEAR(split_outer_closed_form(kGo2, kPaperD), expected, 1e-15);
  // Push too short: the first yaw's leading corner passes due north at sqrt(L^2+W^2)/2.
  EXPECT_NEAR(split_bound(kGo2, 0.02), 0.175 + std::hypot(0.75, 0.35) / 2 - 0.02 / kS2, 1e-9);
  // No push at all: the in-place bound.
  EXPECT_NEAR(split_bound(kGo2, 0.0), inplace_closed_form(kGo2), 1e-9);
  // Push too long: at the 45 deg pose the right side meets the inner corner, C >= (L + 2W + D)/(2 sqrt 2).
  EXPECT_NEAR(split_bound(kGo2, 0.20), (0.75 + 0.70 + 0.20) / (2 * kS2), 1e-9);
}

TEST(ClosedForm, SplitZeroWidthLimit) {
  // A segment of length L: west/north extremes give x0 >= A = max(L/(2 sqrt2), L/2 - D/sqrt2); the
  // upper half sweeping the first yaw's wedge clears the inner corner iff C - x0 >= -C - y0, i.e.
  // C >= A + D/(2 sqrt 2).
  for (double d : {0.05, 0.10, 0.30}) {
    const double l = 0.75;
    const double a = std::max(l / (2 * kS2), l / 2 - d / kS2);
    EXPECT_NEAR(split_bound({l, 1e-9}, d), a + d / (2 * kS2), 1e-8) << d;
  }
}

TEST(ClosedForm, SquareSplitEqualsInPlace) {
  // For a square (L + W)/(2 sqrt 2) = sqrt(L^2+W^2)/2: the 45 deg pose is as wide as the disc, so
  // splitting the turn buys nothing.
  for (double s : {0.3, 0.35, 0.6}) EXPECT_NEAR(split_bound({s, s}, kPaperD), (1 + kS2) * s / 2, 1e-9) << s;
}

TEST(ClosedForm, PivotOffsetDoesNotHelp) {
  const double centre = split_bound(kGo2, kPaperD);
  for (double e : {-0.2, -0.05, 0.05, 0.2})
    EXPECT_GT(boundary(split_sweep(kGo2, kPaperD, e, kStep)), centre) << e;
}

TEST(ClosedForm, YawSamplingDoesNotMoveTheBounds) {
  EXPECT_NEAR(boundary(split_sweep(kGo2, kPaperD, 0.0, 1.0)), split_bound(kGo2, kPaperD), 1e-6);
  EXPECT_NEAR(boundary(inplace_sweep(kGo2, 1.0)), inplace_bound(kGo2), 1e-6);
}

// ---- orderings and monotonicity -----------------------------------------------------------------

TEST(Ordering, Go2SplitBelowInPlace) {
  const double any = any_motion(kGo2).bound_m, split = split_bound(kGo2, kPaperD);
  const double inplace = inplace_bound(kGo2), disc = disc_bound(kGo2);
  EXPECT_LT(split, inplace);
  EXPECT_LT(any, split);
  EXPECT_LT(inplace, disc);
  EXPECT_NEAR(inplace - split, 0.0249, 1e-4);  // not the paper's 0.14 m
}

TEST(Ordering, BoundsIncreaseWithLength) {
  double prev[4] = {0, 0, 0, 0};
  for (double l = 0.35; l <= 1.2001; l += 0.05) {
    const Footprint f{l, 0.35};
    const double now[4] = {disc_bound(f), inplace_bound(f), split_bound(f, kPaperD), any_motion(f).bound_m};
    for (int k = 0; k < 4; ++k) {
      EXPECT_GT(now[k], prev[k]) << "bound " << k << " at L = " << l;
      prev[k] = now[k];
    }
    EXPECT_LE(now[3], now[2] + 1e-12);  // any motion is never harder than the split turn
    EXPECT_LE(now[2], now[1] + 1e-9);   // for D = 0.10 the split never loses to the in-place turn here
  }
}

TEST(Ordering, BoundsIncreaseWithWidth) {
  double prev[3] = {0, 0, 0};
  for (double w = 0.05; w <= 0.7501; w += 0.05) {
    const Footprint f{0.75, w};
    const double now[3] = {inplace_bound(f), split_bound(f, kPaperD), any_motion(f).bound_m};
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(now[k], prev[k]) << "bound " << k << " at W = " << w;
      prev[k] = now[k];
    }
  }
}

// ---- residual interference ------------------------------------------------------------------------

TEST(Residual, PaperOperatingPoint) {
  const Sweep s = split_sweep(kGo2, kPaperD, 0.0, kStep);
  const Residual r = residual(s, kPaperC);
  // Both binding constraints have unit slope in C, so the residual is the boundary's excess.
  EXPECT_NEAR(r.depth_m, split_bound(kGo2, kPaperD) - kPaperC, 1e-8);
  EXPECT_NEAR(r.depth_m, 0.01391, 1e-5);  // paper: ~1.6 cm
  // Best stop: the arrival lane's east edge, x0 = C - W/2.
  EXPECT_NEAR(r.stop.x, kPaperC - 0.175, 1e-8);
  // Where: the trailing (rear-left) corner against leg 1's outer wall in the 45 deg pose.
  EXPECT_EQ(body_feature(s.footprint, r.worst.body), "rear-left corner");
  EXPECT_EQ(r.worst.wall, Wall::kOuterLeg1);
  EXPECT_EQ(phase_pose(s, r.worst.t).phase, "first_yaw");
  EXPECT_NEAR(phase_pose(s, r.worst.t).turned_deg, 45.0, 1e-9);
  // ...and, equally deep by the maneuver's symmetry, the leading corner against leg 2's outer wall
  // at the end of the push.
  ASSERT_EQ(r.contacts.size(), 2u);
  EXPECT_EQ(body_feature(s.footprint, r.contacts[1].body), "front-left corner");
  EXPECT_EQ(r.contacts[1].wall, Wall::kOuterLeg2);
  EXPECT_NEAR(r.contacts[1].depth_m, r.depth_m, 1e-9);
  // The exact in-place turn at 0.55 m is short by 3.9 cm, not the disc argument's 16 cm.
  EXPECT_NEAR(residual(inplace_sweep(kGo2, kStep), kPaperC).depth_m, inplace_closed_form(kGo2) - kPaperC,
              1e-8);
}

TEST(Residual, ZeroForATinyBody) {
  for (const Footprint f : {Footprint{0.01, 0.01}, Footprint{0.05, 0.02}, Footprint{0.2, 0.1}}) {
    EXPECT_EQ(residual(split_sweep(f, kPaperD, 0.0, kStep), kPaperC).depth_m, 0.0) << f.length_m;
    EXPECT_EQ(residual(inplace_sweep(f, kStep), kPaperC).depth_m, 0.0) << f.length_m;
  }
}

TEST(Residual, ConsistentWithTheBoundary) {
  for (const Footprint f : {kGo2, Footprint{0.45, 0.35}, Footprint{1.0, 0.35}}) {
    const Sweep s = split_sweep(f, kPaperD, 0.0, kStep);
    const double c = boundary(s);
    EXPECT_EQ(residual(s, c + 1e-7).depth_m, 0.0);
    EXPECT_GT(residual(s, c - 1e-3).depth_m, 0.0);
    EXPECT_TRUE(feasible(s, c + 1e-7));
    EXPECT_FALSE(feasible(s, c - 1e-4));
  }
}

TEST(Residual, CorridorNarrowerThanTheBody) {
  // C < W: the body cannot even be aligned in the leg; it is centred and sticks (W - C)/2 into
  // each wall at least.
  const Residual r = residual(split_sweep(kGo2, kPaperD, 0.0, kStep), 0.30);
  EXPECT_GE(r.depth_m, 0.025 - 1e-12);
  EXPECT_FALSE(feasible(split_sweep(kGo2, kPaperD, 0.0, kStep), 0.30));
}

// ---- the whole analysis and Figure 5 ----------------------------------------------------------------

TEST(Analysis, PaperValues) {
  const Analysis a = analyse(kGo2, kPaperC, kPaperD);
  EXPECT_NEAR(a.swept_diameter_m, 0.8276, 1e-4);
  EXPECT_NEAR(a.disc_bound_m, 0.7064, 1e-4);
  EXPECT_NEAR(a.inscribed_disc_ratio, 1.1716, 1e-4);
  EXPECT_NEAR(a.inplace_exact_bound_m, 0.5888, 1e-4);
  EXPECT_NEAR(a.split_boundary_m, 0.5639, 1e-4);
  EXPECT_NEAR(a.split_residual.depth_m, 0.0139, 1e-4);
  EXPECT_NEAR(a.any_motion.bound_m, 0.5127, 1e-4);
  EXPECT_NEAR(a.split_best_pivot_boundary_m, a.split_boundary_m, 1e-9);
}

TEST(Grid, RegionsMatchTheBoundaries) {
  GridSpec g;
  g.length_steps = 25;
  g.corridor_steps = 31;
  const auto pts = feasibility_grid(0.35, kPaperD, g);
  ASSERT_EQ(pts.size(), 25u * 31u);
  int counts[3] = {0, 0, 0};
  for (const GridPoint& p : pts) {
    const Footprint f{p.length_m, 0.35};
    const double in = inplace_bound(f), sp = split_bound(f, kPaperD);
    if (std::abs(p.corridor_m - in) < 1e-7 || std::abs(p.corridor_m - sp) < 1e-7) continue;
    const Region want = p.corridor_m >= in ? Region::kInPlaceFeasible
                                           : (p.corridor_m >= sp ? Region::kSplitOnly : Region::kNeither);
    EXPECT_EQ(p.region, want) << p.length_m << " x " << p.corridor_m;
    ++counts[static_cast<int>(p.region)];
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(counts[k], 0) << region_name(static_cast<Region>(k));
}

TEST(Grid, DiscCriterionShrinksTheInPlaceRegion) {
  GridSpec g;
  g.length_min_m = 0.75, g.length_max_m = 0.80, g.length_steps = 2;
  g.corridor_min_m = 0.60, g.corridor_max_m = 0.65, g.corridor_steps = 2;
  const auto exact = feasibility_grid(0.35, kPaperD, g);
  g.disc_inplace = true;
  const auto disc = feasibility_grid(0.35, kPaperD, g);
  EXPECT_EQ(exact[0].region, Region::kInPlaceFeasible);  // 0.75 x 0.60: 0.60 >= 0.589
  EXPECT_EQ(disc[0].region, Region::kSplitOnly);         // the disc bound says 0.706
  g.length_steps = 1;
  EXPECT_THROW(feasibility_grid(0.35, kPaperD, g), std::invalid_argument);
}

}  // namespace
}  // namespace s2d::feasibility
