// `s2d feasibility`: the corridor-corner feasibility analysis of the paper's Section 4.3 / Figure 5
// (shared/analysis/feasibility/README.md explains the model and every number).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "console/cli/command_registry.hpp"
#include "shared/analysis/feasibility/feasibility.hpp"

namespace s2d::cli {
namespace {

namespace fz = s2d::feasibility;

constexpr double kMaxLength_m = 10.0;
constexpr double kMaxCorridor_m = 20.0;
constexpr double kMaxPush_m = 10.0;
constexpr int kMaxGridSteps = 401;

// A finite number in (0, hi], parsed whole; one-line error naming the option otherwise.
double positive(const std::string& option, const std::string& text, double hi, const char* unit = "m") {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto r = std::from_chars(b, e, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) {
    throw UsageError(fmt::format("{} must be a finite number, got '{}'", option, text));
  }
  if (!(v > 0.0) || v > hi) {
    throw UsageError(fmt::format("{} must be in (0, {}] {}, got {}", option, hi, unit, text));
  }
  return v;
}

int steps(const std::string& option, const std::string& text) {
  int v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto r = std::from_chars(b, e, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != e) {
    throw UsageError(fmt::format("{} must be a whole number, got '{}'", option, text));
  }
  if (v < 2 || v > kMaxGridSteps) {
    throw UsageError(
        fmt::format("{} must be between 2 and {} grid points, got {}", option, kMaxGridSteps, v));
  }
  return v;
}

struct Args {
  std::string length, width, corridor, push;
  bool json = false;
  std::string grid;
  std::string l_min = "0.40", l_max = "1.00", l_steps = "61";
  std::string c_min = "0.30", c_max = "0.90", c_steps = "61";
  std::string grid_inplace = "exact";
  std::string yaw_step = "0.05";
};

nlohmann::json xy(Vec2 p) {
  return nlohmann::json::array({p.x, p.y});
}

nlohmann::json contact_json(const fz::Sweep& s, const fz::Contact& k) {
  const fz::PhasePose pp = fz::phase_pose(s, k.t);
  return {{"depth_m", k.depth_m},
          {"wall", fz::wall_name(k.wall)},
          {"body_point", fz::body_feature(s.footprint, k.body)},
          {"phase", pp.phase},
          {"turned_deg", pp.turned_deg},
          {"pushed_m", pp.pushed_m},
          {"world_xy_m", xy(k.world)},
          {"body_xy_m", xy(k.body)}};
}

nlohmann::json stop_json(Vec2 stop) {
  // Body centre where the maneuver starts: lateral offset from leg 1's outer wall, and distance
  // short of leg 2's outer wall (the line the robot is driving towards).
  return {{"from_leg1_outer_wall_m", stop.x}, {"short_of_leg2_outer_wall_m", -stop.y}};
}

std::string where(const fz::Sweep& s, const fz::Contact& k) {
  const fz::PhasePose pp = fz::phase_pose(s, k.t);
  std::string pose = fmt::format("{} at {:.1f} deg turned", pp.phase, pp.turned_deg);
  if (pp.phase == "push") pose += fmt::format(", {:.3f} m pushed", pp.pushed_m);
  return fmt::format("{} against the {} ({})", fz::body_feature(s.footprint, k.body), fz::wall_name(k.wall),
                     pose);
}

void write_grid(const std::string& path, const std::vector<fz::GridPoint>& pts) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw UsageError(fmt::format("--grid {}: cannot open for writing", path));
    out << "length_m,corridor_m,region\n";
    for (const auto& p : pts) {
      out << fmt::format("{:.6f},{:.6f},{}\n", p.length_m, p.corridor_m, fz::region_name(p.region));
    }
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw UsageError(fmt::format("--grid {}: write failed", path));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw UsageError(fmt::format("--grid {}: cannot write ({})", path, why));
  }
}

// The validated command line.
struct Inputs {
  double length_m = 0, width_m = 0, corridor_m = 0, push_m = 0;
  fz::Options opt;
  fz::GridSpec grid;  // read only when --grid is given
};

fz::GridSpec validate_grid(const Args& a, double width) {
  fz::GridSpec g;
  g.length_min_m = positive("--grid-length-min", a.l_min, kMaxLength_m);
  g.length_max_m = positive("--grid-length-max", a.l_max, kMaxLength_m);
  g.corridor_min_m = positive("--grid-corridor-min", a.c_min, kMaxCorridor_m);
  g.corridor_max_m = positive("--grid-corridor-max", a.c_max, kMaxCorridor_m);
  g.length_steps = steps("--grid-length-steps", a.l_steps);
  g.corridor_steps = steps("--grid-corridor-steps", a.c_steps);
  if (g.length_min_m >= g.length_max_m) {
    throw UsageError(
        fmt::format("--grid-length-min {} must be below --grid-length-max {}", a.l_min, a.l_max));
  }
  if (g.corridor_min_m >= g.corridor_max_m) {
    throw UsageError(
        fmt::format("--grid-corridor-min {} must be below --grid-corridor-max {}", a.c_min, a.c_max));
  }
  if (g.length_min_m < width) {
    throw UsageError(
        fmt::format("--grid-length-min {} must be at least --width {} (W <= L)", a.l_min, a.width));
  }
  if (a.grid_inplace != "exact" && a.grid_inplace != "disc") {
    throw UsageError(fmt::format("--grid-inplace must be 'exact' or 'disc', got '{}'", a.grid_inplace));
  }
  g.disc_inplace = a.grid_inplace == "disc";
  const auto parent = std::filesystem::path(a.grid).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw UsageError(fmt::format("--grid {}: folder {} does not exist", a.grid, parent.string()));
  }
  if (std::filesystem::is_directory(a.grid, ec)) {
    throw UsageError(fmt::format("--grid {}: is a folder, expected a CSV file name", a.grid));
  }
  return g;
}

Inputs validate(const Args& a) {
  Inputs in;
  in.length_m = positive("--length", a.length, kMaxLength_m);
  in.width_m = positive("--width", a.width, kMaxLength_m);
  in.corridor_m = positive("--corridor", a.corridor, kMaxCorridor_m);
  in.push_m = positive("--push", a.push, kMaxPush_m);
  if (in.width_m > in.length_m) {
    throw UsageError(fmt::format("--width {} must not exceed --length {} (length is along the heading)",
                                 a.width, a.length));
  }
  in.opt.yaw_step_deg = positive("--yaw-step", a.yaw_step, 1.0, "deg");
  if (in.opt.yaw_step_deg < 0.005) {
    throw UsageError(fmt::format("--yaw-step must be at least 0.005 deg, got {}", a.yaw_step));
  }
  if (!a.grid.empty()) in.grid = validate_grid(a, in.width_m);
  return in;
}

// The analysis at the given corridor, and the grid when asked for, with the time each took.
struct Outcome {
  fz::Analysis r;
  double analysis_s = 0.0;
  double grid_s = 0.0;
  size_t grid_points = 0;
  bool inplace_ok = false, split_ok = false, any_ok = false;  // feasible at the corridor width
};

Outcome compute(const Args& a, const Inputs& in) {
  Outcome o;
  const auto t0 = std::chrono::steady_clock::now();
  const fz::Footprint fp{in.length_m, in.width_m};
  o.r = fz::analyse(fp, in.corridor_m, in.push_m, in.opt);
  o.analysis_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.grid.empty()) {
    const auto t1 = std::chrono::steady_clock::now();
    const auto pts = fz::feasibility_grid(in.width_m, in.push_m, in.grid, in.opt);
    write_grid(a.grid, pts);
    o.grid_points = pts.size();
    o.grid_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  o.inplace_ok = o.r.inplace_residual.depth_m == 0.0;
  o.split_ok = o.r.split_residual.depth_m == 0.0;
  o.any_ok = in.corridor_m >= o.r.any_motion.bound_m;
  return o;
}

nlohmann::json outcome_json(const Args& a, const Inputs& in, const Outcome& o) {
  const fz::Analysis& r = o.r;
  nlohmann::json j;
  j["length_m"] = in.length_m;
  j["width_m"] = in.width_m;
  j["corridor_m"] = in.corridor_m;
  j["push_m"] = in.push_m;
  j["swept_diameter_m"] = r.swept_diameter_m;
  j["disc_bound_m"] = r.disc_bound_m;
  j["inplace_exact_bound_m"] = r.inplace_exact_bound_m;
  j["split_boundary_m"] = r.split_boundary_m;
  j["residual_at_corridor_m"] = r.split_residual.depth_m;
  j["any_motion_bound_m"] = r.any_motion.bound_m;
  j["residual_location"] =
      o.split_ok ? nlohmann::json(nullptr) : contact_json(r.split, r.split_residual.worst);
  j["residual_contacts"] = nlohmann::json::array();
  for (const auto& k : r.split_residual.contacts) {
    j["residual_contacts"].push_back(contact_json(r.split, k));
  }
  j["residual_stop_position"] = stop_json(r.split_residual.stop);
  j["disc_bound_factor"] = 1.0 / fz::disc_ratio();
  j["inscribed_disc"] = {{"diameter_m", r.inscribed_disc_diameter_m},
                         {"ratio_to_corridor", r.inscribed_disc_ratio},
                         {"closed_form_ratio", fz::disc_ratio()}};
  j["inplace_closed_form_m"] = r.inplace_closed_form_m;
  j["inplace_rotation_centre_at_bound"] = stop_json(r.inplace_bound_centre);
  j["inplace_residual_at_corridor_m"] = r.inplace_residual.depth_m;
  j["inplace_residual_location"] =
      o.inplace_ok ? nlohmann::json(nullptr) : contact_json(r.inplace, r.inplace_residual.worst);
  j["split_outer_closed_form_m"] = r.split_outer_closed_form_m;
  j["split_stop_position_at_bound"] = stop_json(r.split_boundary_stop);
  j["split_boundary_best_pivot_m"] = r.split_best_pivot_boundary_m;
  j["split_best_pivot_offset_m"] = r.split_best_pivot_offset_m;
  j["any_motion_closed_form_m"] = r.any_motion_closed_form_m;
  j["any_motion_critical_yaw_deg"] = r.any_motion.critical_yaw_deg;
  j["feasible_at_corridor"] = {{"inplace_by_disc_criterion", in.corridor_m >= r.disc_bound_m},
                               {"inplace", o.inplace_ok},
                               {"split", o.split_ok},
                               {"any_motion", o.any_ok}};
  j["model"] = {
      {"corner", "right-angle L, both legs of width C, right turn (robot's left faces the outer walls)"},
      {"arrival", "aligned along leg 1's axis, contact-free"},
      {"departure", "aligned along leg 2's axis, contact-free"},
      {"penetration", "largest Euclidean distance of a footprint point into the walls"},
      {"yaw_step_deg", in.opt.yaw_step_deg},
      {"contact_tolerance_m", fz::kContactTolerance_m}};
  if (!a.grid.empty()) {
    j["grid"] = {{"file", a.grid}, {"points", o.grid_points}, {"inplace_criterion", a.grid_inplace}};
  }
  return j;
}

std::string outcome_text(const Args& a, const Inputs& in, const Outcome& o) {
  const fz::Analysis& r = o.r;
  std::string out;
  out +=
      fmt::format("corridor corner: L = {} m, W = {} m, C = {} m, push D = {} m (right angle, equal legs)\n",
                  in.length_m, in.width_m, in.corridor_m, in.push_m);
  out += fmt::format("  swept diameter sqrt(L^2+W^2)               {:.4f} m\n", r.swept_diameter_m);
  out +=
      fmt::format("  largest disc in the junction               {:.4f} m = {:.4f} C (2(2-sqrt2) = {:.4f})\n",
                  r.inscribed_disc_diameter_m, r.inscribed_disc_ratio, fz::disc_ratio());
  out += fmt::format("  disc bound for the in-place turn           {:.4f} m = {:.4f} sqrt(L^2+W^2)\n",
                     r.disc_bound_m, 1.0 / fz::disc_ratio());
  out += fmt::format("  exact in-place 90 deg bound (swept set)    {:.4f} m (closed form {:.4f})\n",
                     r.inplace_exact_bound_m, r.inplace_closed_form_m);
  out += fmt::format(
      "  45-push-45 boundary (stop optimised)       {:.4f} m (best pivot {:.4f} m at offset {:.3f} m)\n",
      r.split_boundary_m, r.split_best_pivot_boundary_m, r.split_best_pivot_offset_m);
  out += fmt::format(
      "  any rigid motion bound                     {:.4f} m (closed form {:.4f}, tightest at yaw {:.1f} "
      "deg)\n",
      r.any_motion.bound_m, r.any_motion_closed_form_m, r.any_motion.critical_yaw_deg);
  out += fmt::format("at C = {} m:\n", in.corridor_m);
  if (o.inplace_ok) {
    out += "  in-place turn: contact-free\n";
  } else {
    out += fmt::format("  in-place turn: blocked, residual {:.2f} cm: {}\n",
                       100.0 * r.inplace_residual.depth_m, where(r.inplace, r.inplace_residual.worst));
  }
  if (o.split_ok) {
    out += "  split turn: contact-free\n";
  } else {
    out += fmt::format(
        "  split turn: blocked, residual {:.2f} cm at the best stop position ({:.4f} m from leg 1's outer "
        "wall, "
        "{:.4f} m short of leg 2's)\n",
        100.0 * r.split_residual.depth_m, r.split_residual.stop.x, -r.split_residual.stop.y);
    for (const auto& k : r.split_residual.contacts) {
      out += fmt::format("    {:.2f} cm: {}\n", 100.0 * k.depth_m, where(r.split, k));
    }
  }
  out += fmt::format("  any rigid motion: {}\n", o.any_ok ? "passes" : "cannot pass");
  out += fmt::format("computed in {:.3f} s", o.analysis_s);
  if (!a.grid.empty()) {
    out += fmt::format("; grid of {} points written to {} in {:.3f} s", o.grid_points, a.grid, o.grid_s);
  }
  out += "\n";
  return out;
}

void run(const Args& a) {
  const Inputs in = validate(a);
  const Outcome o = compute(a, in);
  if (a.json) {
    std::puts(outcome_json(a, in, o).dump(2).c_str());
  } else {
    std::fputs(outcome_text(a, in, o).c_str(), stdout);
  }
}

const CommandRegistration kFeasibility(70, [](CLI::App& app, CommandResult&) {
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "feasibility",
      "Corridor-corner feasibility of in-place and 45-push-45 turns (paper Section 4.3, Figure 5)");
  c->add_option("--length", args->length, "footprint length L along the heading, m")->required();
  c->add_option("--width", args->width, "footprint width W (W <= L), m")->required();
  c->add_option("--corridor", args->corridor, "width C of both corridor legs, m")->required();
  c->add_option("--push", args->push, "push D between the two 45 deg yaws, m")->required();
  c->add_flag("--json", args->json, "print JSON");
  CLI::Option* grid =
      c->add_option("--grid", args->grid, "write Figure 5's regions over (L, C) to this CSV file");
  c->add_option("--grid-length-min", args->l_min, "grid: smallest L, m (default 0.40)")->needs(grid);
  c->add_option("--grid-length-max", args->l_max, "grid: largest L, m (default 1.00)")->needs(grid);
  c->add_option("--grid-length-steps", args->l_steps, "grid: number of L values, 2..401 (default 61)")
      ->needs(grid);
  c->add_option("--grid-corridor-min", args->c_min, "grid: smallest C, m (default 0.30)")->needs(grid);
  c->add_option("--grid-corridor-max", args->c_max, "grid: largest C, m (default 0.90)")->needs(grid);
  c->add_option("--grid-corridor-steps", args->c_steps, "grid: number of C values, 2..401 (default 61)")
      ->needs(grid);
  c->add_option("--grid-inplace", args->grid_inplace,
                "grid: in-place criterion, exact (default) or disc (the paper's)")
      ->needs(grid);
  c->add_option("--yaw-step", args->yaw_step, "yaw sampling of the rotations, deg (default 0.05)");
  c->callback([args] { run(*args); });
});

}  // namespace
}  // namespace s2d::cli
