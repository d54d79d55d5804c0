// Corridor-corner feasibility of the paper's corner turn (Section 4.3, Figure 5): a rectangular
// footprint L x W at an L-shaped right-angle corner whose two legs have the same width C.
//
// Maneuver model (sweep.hpp has the frame). The robot arrives aligned in leg 1, driving along the
// leg's axis at a lateral offset it chooses, stops with its body centre at the stop position, turns,
// and leaves aligned in leg 2 along that leg's axis. Arrival and departure are contact-free by
// requirement: the stop position's lateral offset keeps the aligned footprint inside leg 1, and
// the end pose's lateral offset keeps it inside leg 2 (both boxes are empty when C < W; then the
// body is centred in the legs and everything else is measured from there). Along the legs the
// robot translates freely, so the stop position is optimised along the leg axis and laterally.
//   in-place turn: 90 deg yaw about the body centre;
//   split turn:    45 deg yaw about the pivot (the body centre unless a pivot offset is given),
//                  push D along the new heading, 45 deg yaw about the pivot.
//
// Every boundary is the smallest C for which a contact-free maneuver exists. Because the outer
// walls push the stop position south-east and the inner corner pushes it north-west, the best stop
// position for feasibility is the north-west-most one the outer walls allow; the residual at a
// given C is a minimax found by bisection on the penetration level over that same family.
#pragma once
#include <string>
#include <vector>

#include "shared/analysis/feasibility/sweep.hpp"

namespace s2d::feasibility {

constexpr double kContactTolerance_m = 1e-9;  // depths below this count as contact-free

// --- closed forms -------------------------------------------------------------------------------
double swept_diameter(const Footprint& f);          // sqrt(L^2 + W^2)
double disc_ratio();                                // 2 (2 - sqrt 2) ~ 1.1716: disc diameter / C
double disc_bound(const Footprint& f);              // sqrt(L^2 + W^2) / (2 (2 - sqrt 2))
double inplace_closed_form(const Footprint& f);     // (sqrt(L^2 + W^2) + W) / 2  (derived in README)
double any_motion_closed_form(const Footprint& f);  // (L + 2 W) / (2 sqrt 2)
// Split boundary from the outer walls and the arrival/departure lanes alone (pivot at the body
// centre): W/2 + max((L + W)/(2 sqrt 2), sqrt(L^2+W^2)/2 - D/sqrt 2). The true boundary is this or
// larger (the inner corner can bind for short bodies).
double split_outer_closed_form(const Footprint& f, double push_m);

// --- numerical building blocks ------------------------------------------------------------------
// Largest disc inside the L-shaped free space of a corner of width C (diameter, m).
double inscribed_disc_diameter(double corridor_m);

// Stop positions (body centre at the start of the maneuver) allowed by contact-free arrival and
// departure. `forced` when C < W and the body is centred in both legs.
struct StopBox {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  bool forced = false;
};
StopBox stop_box(const Sweep& s, double corridor_m);

// Contact-free maneuver at C for some stop position?
bool feasible(const Sweep& s, double corridor_m);

// Smallest C with a contact-free maneuver, and the stop position that achieves it.
double boundary(const Sweep& s, Vec2* stop = nullptr);

// The minimum over stop positions of the maximum penetration during the maneuver, at C.
struct Residual {
  double depth_m = 0.0;
  Vec2 stop;                      // the optimal stop position (corner frame)
  Contact worst;                  // the deepest point at that stop position
  std::vector<Contact> contacts;  // one per (wall, body feature) within 0.1 mm of the worst
};
Residual residual(const Sweep& s, double corridor_m);

// Smallest C through which the footprint passes the corner by any planar rigid motion: the
// maximum over yaw of the smallest C that admits the footprint at that yaw (the NW-most
// placement), along the better of the two rotation senses.
struct AnyMotion {
  double bound_m = 0.0;
  double critical_yaw_deg = 0.0;  // yaw of the tightest slice (90 = aligned with leg 1)
  double other_sense_bound_m = 0.0;
};
double slice_bound(const Footprint& f, double yaw_deg);  // smallest C admitting yaw_deg
AnyMotion any_motion(const Footprint& f);

// --- the whole analysis -------------------------------------------------------------------------
struct Options {
  double yaw_step_deg = 0.05;
  bool optimise_pivot = true;  // also report the split boundary with the pivot optimised
  int pivot_samples = 41;
};

struct Analysis {
  Footprint footprint;
  double corridor_m = 0, push_m = 0;
  double swept_diameter_m = 0;
  double disc_bound_m = 0;
  double inscribed_disc_diameter_m = 0;  // at C
  double inscribed_disc_ratio = 0;       // numeric diameter / C
  double inplace_exact_bound_m = 0;
  double inplace_closed_form_m = 0;
  Vec2 inplace_bound_centre;
  Residual inplace_residual;
  double split_boundary_m = 0;
  double split_outer_closed_form_m = 0;
  Vec2 split_boundary_stop;
  Residual split_residual;
  Sweep split;  // kept for phase and body reporting
  Sweep inplace;
  double split_best_pivot_boundary_m = 0;
  double split_best_pivot_offset_m = 0;
  AnyMotion any_motion;
  double any_motion_closed_form_m = 0;
};
Analysis analyse(const Footprint& f, double corridor_m, double push_m, const Options& o = {});

// --- Figure 5 ----------------------------------------------------------------------------------
enum class Region { kInPlaceFeasible, kSplitOnly, kNeither };
const char* region_name(Region r);

struct GridSpec {
  double length_min_m = 0.40, length_max_m = 1.00;
  int length_steps = 61;
  double corridor_min_m = 0.30, corridor_max_m = 0.90;
  int corridor_steps = 61;
  bool disc_inplace = false;  // classify in-place feasibility by the paper's disc bound
};
struct GridPoint {
  double length_m = 0, corridor_m = 0;
  Region region = Region::kNeither;
};
// Each grid point is evaluated directly (not read off the boundaries).
std::vector<GridPoint> feasibility_grid(double width_m, double push_m, const GridSpec& g,
                                        const Options& o = {});

}  // namespace s2d::feasibility
