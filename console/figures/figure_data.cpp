#include "console/figures/figure_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "agent/trial/trial_options.hpp"
#include "console/model/trial_context.hpp"
#include "console/report/report_detail.hpp"
#include "shared/analysis/feasibility/feasibility.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/core/error.hpp"
#include "shared/math/vec2.hpp"

namespace s2d::figures {
namespace {

using campaign::CellRole;
using campaign::StudyTrial;

stats::Interval wilson(std::int64_t k, std::int64_t n) {
  if (n == 0) return {std::nan(""), std::nan("")};
  return stats::wilson_interval(k, n);
}

Fig7 overshoot_figure(const campaign::AblationReport& a) {
  Fig7 f;
  for (const auto& c : a.cells) {
    if (!c.cell.rate_hz || !c.cell.speed_mps || !c.cell.cadence) continue;
    OvershootCell o;
    o.cell_key = c.cell.key();
    o.role = campaign::to_string(c.cell.role);
    o.cadence = *c.cell.cadence;
    o.rate_hz = *c.cell.rate_hz;
    o.speed_mps = *c.cell.speed_mps;
    o.overshoot = c.overshoot;
    o.n = c.n;
    o.excluded = c.excluded;
    o.rate = c.n > 0 ? static_cast<double>(c.overshoot) / static_cast<double>(c.n) : std::nan("");
    o.wilson95 = wilson(c.overshoot, c.n);
    f.cells.push_back(o);
  }
  return f;
}

std::vector<CurvePoint> sample_curve(const stats::LogisticFit& fit, double lo, double hi) {
  std::vector<CurvePoint> out;
  constexpr int kSamples = 200;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = lo + (hi - lo) * i / kSamples;
    out.push_back({x, fit.predict(x)});
  }
  return out;
}

Fig8 dose_figure(const campaign::Study& s, const campaign::AblationReport& a) {
  Fig8 f;
  for (const auto* v : {&a.cells, &a.legacy})
    for (const auto& c : *v) {
      if (!c.cell.rate_hz || !c.cell.speed_mps || !c.cell.cadence || c.n == 0) continue;
      f.cells.push_back({c.cell.key(), campaign::to_string(c.cell.role), *c.cell.cadence, c.cell.dose_m(), c.overshoot,
                         c.n, static_cast<double>(c.overshoot) / static_cast<double>(c.n), wilson(c.overshoot, c.n)});
    }
  for (const StudyTrial& t : s.trials) {
    const auto& c = t.cell;
    if (c.kind != TrialKind::stair || !c.rate_hz || !c.speed_mps || !c.cadence) continue;
    const auto o = t.outcome.find("trace_criterion");
    if (o == t.outcome.end() || (o->second != "overshoot" && o->second != "safe")) continue;
    f.trials.push_back({t.info.id, t.info.seed, c.key(), campaign::to_string(c.role), *c.cadence, c.dose_m(),
                        o->second == "overshoot" ? 1 : 0});
  }
  if (a.trace && a.trace->logistic.fit)
    f.fit = a.trace->logistic.fit;
  else
    f.fit_error = a.trace ? a.trace->logistic.error : a.trace_error;
  f.fit_with_legacy = a.with_legacy_fit;
  f.fit_with_legacy_error = a.with_legacy_error;
  double lo = 1e9, hi = -1e9;
  for (const auto& c : f.cells) lo = std::min(lo, c.dose_m), hi = std::max(hi, c.dose_m);
  if (f.fit && std::isfinite(f.fit->x_star())) lo = std::min(lo, f.fit->x_star()), hi = std::max(hi, f.fit->x_star());
  const double pad = 0.08 * (hi - lo > 0 ? hi - lo : 0.01);
  f.dose_min_m = std::max(0.0, lo - pad);
  f.dose_max_m = hi + pad;
  if (f.fit) f.curve = sample_curve(*f.fit, f.dose_min_m, f.dose_max_m);
  if (f.fit_with_legacy) f.curve_with_legacy = sample_curve(*f.fit_with_legacy, f.dose_min_m, f.dose_max_m);
  return f;
}

// The arm's representative trial (the rule in the header), or the reason there is none.
std::optional<TrialSeries> representative(const db::TrialStore& store, const campaign::Study& s,
                                          const std::string& cadence, double rate_hz, std::string& why) {
  std::vector<const StudyTrial*> cell;
  for (const StudyTrial& t : s.trials)
    if (t.cell.kind == TrialKind::stair && t.cell.role == CellRole::matrix && t.cell.cadence == cadence &&
        t.cell.rate_hz && std::fabs(*t.cell.rate_hz - rate_hz) < 1e-9)
      cell.push_back(&t);
  if (cell.empty()) {
    why = fmt::format("no finished {} stair trial at {:g} Hz (matrix cells) in the store", cadence, rate_hz);
    return std::nullopt;
  }
  std::int64_t over = 0, safe = 0;
  for (const auto* t : cell) {
    const auto o = t->outcome.find("trace_criterion");
    if (o == t->outcome.end()) continue;
    over += o->second == "overshoot";
    safe += o->second == "safe";
  }
  if (over + safe == 0) {
    why = fmt::format("no {} stair trial at {:g} Hz has a scorable trace-criterion label", cadence, rate_hz);
    return std::nullopt;
  }
  const std::string majority = over >= safe ? "overshoot" : "safe";
  const StudyTrial* pick = nullptr;
  for (const auto* t : cell) {
    const auto o = t->outcome.find("trace_criterion");
    if (o == t->outcome.end() || o->second != majority) continue;
    if (!pick || t->info.seed < pick->info.seed || (t->info.seed == pick->info.seed && t->info.id < pick->info.id))
      pick = t;
  }
  TrialSeries r;
  r.trial_id = pick->info.id;
  r.seed = pick->info.seed;
  r.cell_key = pick->cell.key();
  r.cadence = cadence;
  r.outcome = majority;
  r.majority_of = fmt::format("{} in {} of {} scorable", majority, majority == "overshoot" ? over : safe, over + safe);
  const auto tel = store.telemetry(r.trial_id);
  const console::TrialContext ctx = console::trial_context(pick->info);
  r.contact_threshold = ctx.contact_threshold;
  StairCriterion crit;
  crit.contact_threshold = ctx.contact_threshold;
  r.nose_down_deg = crit.nose_down_deg;
  const StairTraceLabel label = stair_trace_label(tel, crit);
  r.four_foot_dwell_s = label.four_foot_dwell_s;
  r.arrival_t_s = label.arrival_t_s;
  if (tel.empty()) {
    why = fmt::format("trial {} ({}) has no telemetry", r.trial_id, cadence);
    return std::nullopt;
  }
  const double yaw0 = deg_to_rad(tel.front().imu_yaw_deg);
  const Vec2 heading{std::cos(yaw0), std::sin(yaw0)};
  const Vec2 p0{tel.front().odom_x_m, tel.front().odom_y_m};
  std::optional<double> run_start;
  for (const auto& x : tel) {
    r.t_s.push_back(x.t_s);
    r.pitch_deg.push_back(x.imu_pitch_deg);
    r.forward_m.push_back(static_cast<float>(dot(Vec2{x.odom_x_m, x.odom_y_m} - p0, heading)));
    bool all = true;
    for (int k = 0; k < 4; ++k) {
      r.foot_force[k].push_back(x.foot_force[static_cast<std::size_t>(k)]);
      all = all && x.foot_force[static_cast<std::size_t>(k)] > r.contact_threshold;
    }
    if (all && !run_start) run_start = x.t_s;
    if (!all && run_start) r.all_four.push_back({*run_start, x.t_s}), run_start.reset();
  }
  if (run_start) r.all_four.push_back({*run_start, tel.back().t_s});
  // the criterion reads the dwell up to the summit turn: the stretch is cut there
  if (r.four_foot_dwell_s > 0 && r.arrival_t_s >= 0)
    for (const auto& iv : r.all_four) {
      const TrialSeries::Interval cut{iv.t0_s, label.summit_end_t_s >= 0 ? std::min(iv.t1_s, label.summit_end_t_s) : iv.t1_s};
      if (cut.t1_s > r.arrival_t_s && (!r.dwell || cut.t1_s - cut.t0_s > r.dwell->t1_s - r.dwell->t0_s)) r.dwell = cut;
    }
  return r;
}

std::optional<Fig1> course_figure(const db::TrialStore& store, const campaign::Study& s, std::string& why) {
  const auto e2e = campaign::trials_with_role(s, CellRole::e2e);
  if (e2e.empty()) {
    why = "no finished end-to-end trial in the store";
    return std::nullopt;
  }
  // The lowest-seed trial the ground truth calls a success, else the lowest-seed trial.
  const StudyTrial* pick = nullptr;
  bool success = false;
  for (const auto* t : e2e) {
    const auto g = t->outcome.find("ground_truth");
    const bool ok = g != t->outcome.end() && g->second == "success";
    if (!pick || (ok && !success) || (ok == success && t->info.seed < pick->info.seed)) pick = t, success = ok;
  }
  Fig1 f;
  f.trial_id = pick->info.id;
  f.seed = pick->info.seed;
  const auto g = pick->outcome.find("ground_truth");
  f.outcome = g == pick->outcome.end() ? "unlabelled" : g->second;
  f.chosen_as = success ? "the lowest-seed end-to-end trial the ground truth calls a success"
                        : "the lowest-seed end-to-end trial (none is a ground-truth success)";
  const console::TrialContext ctx = console::trial_context(pick->info);
  if (!ctx.course) {
    why = fmt::format("trial {}: no course map ({})", f.trial_id, ctx.notes.empty() ? "" : ctx.notes.back());
    return std::nullopt;
  }
  f.course = *ctx.course;
  f.footprint_length_m = ctx.footprint_length_m;
  f.footprint_width_m = ctx.footprint_width_m;
  const auto truth = store.truth(f.trial_id);
  const auto tel = store.telemetry(f.trial_id);
  for (const auto& x : truth) f.truth_t_s.push_back(x.t_s), f.true_x_m.push_back(x.x_m), f.true_y_m.push_back(x.y_m);
  // the odometry frame starts at the robot's own start pose (as the console's map panel anchors it)
  Pose2 start = f.course.start.pose;
  if (!truth.empty()) start = Pose2{{truth.front().x_m, truth.front().y_m}, deg_to_rad(truth.front().yaw_deg)};
  for (const auto& x : tel) {
    const Vec2 w = body_to_world(start, Vec2{x.odom_x_m, x.odom_y_m});
    f.odom_t_s.push_back(x.t_s);
    f.odom_x_m.push_back(static_cast<float>(w.x));
    f.odom_y_m.push_back(static_cast<float>(w.y));
  }
  if (f.true_x_m.empty() && f.odom_x_m.empty()) {
    why = fmt::format("end-to-end trial {} has neither ground truth nor telemetry", f.trial_id);
    return std::nullopt;
  }
  return f;
}

}  // namespace

const char* region_name(int region) {
  return region == 0 ? "inplace_feasible" : region == 1 ? "split_only" : "neither";
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> n{"fig1", "fig5", "fig7", "fig8", "fig9", "fig10"};
  return n;
}

Fig5 feasibility_figure(double length_m, double width_m, double corridor_m, double push_m, const std::string& from,
                        int length_steps, int corridor_steps, bool disc_inplace) {
  Fig5 f;
  f.disc_inplace = disc_inplace;
  f.width_m = width_m;
  f.push_m = push_m;
  f.operating_length_m = length_m;
  f.operating_corridor_m = corridor_m;
  f.operating_from = from;
  feasibility::GridSpec g;  // the paper's axes: L 0.40-1.00 m, C 0.30-0.90 m
  g.length_steps = length_steps;
  g.corridor_steps = corridor_steps;
  g.disc_inplace = disc_inplace;
  if (g.length_min_m < width_m) g.length_min_m = width_m;
  const auto pts = feasibility::feasibility_grid(width_m, push_m, g);
  for (int i = 0; i < length_steps; ++i)
    f.length_m.push_back(g.length_min_m + (g.length_max_m - g.length_min_m) * i / (length_steps - 1));
  for (int j = 0; j < corridor_steps; ++j)
    f.corridor_m.push_back(g.corridor_min_m + (g.corridor_max_m - g.corridor_min_m) * j / (corridor_steps - 1));
  f.region.assign(static_cast<std::size_t>(length_steps), std::vector<int>(static_cast<std::size_t>(corridor_steps), 2));
  // place each grid point by its own coordinates (the grid's order is the library's business)
  const auto nearest = [](const std::vector<double>& axis, double v) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < axis.size(); ++k)
      if (std::fabs(axis[k] - v) < std::fabs(axis[best] - v)) best = k;
    return best;
  };
  for (const auto& p : pts)
    f.region[nearest(f.length_m, p.length_m)][nearest(f.corridor_m, p.corridor_m)] =
        p.region == feasibility::Region::kInPlaceFeasible ? 0 : p.region == feasibility::Region::kSplitOnly ? 1 : 2;
  for (double L : f.length_m)
    f.disc_bound.push_back({L, feasibility::disc_bound(feasibility::Footprint{L, width_m})});
  return f;
}

FigureSet compute_figures(const db::TrialStore& store, const FigureOptions& o, bool with_fig5) {
  FigureSet out;
  out.db_path = store.path();
  out.campaign = o.campaign;
  const campaign::Study study = campaign::load_study(store, o.campaign);
  out.trials_read = static_cast<std::int64_t>(study.trials.size());
  const campaign::AblationReport a = campaign::detail::ablation_report(study);

  Fig7 f7 = overshoot_figure(a);
  if (f7.cells.empty())
    out.skipped["fig7"] = "no stair trial in a Table 8 cell (matrix or sensitivity) in the store";
  else
    out.fig7 = std::move(f7);
  Fig8 f8 = dose_figure(study, a);
  if (f8.cells.empty())
    out.skipped["fig8"] = "no scorable stair trial at a dose (rate and speed) in the store";
  else
    out.fig8 = std::move(f8);

  std::string why_c, why_s;
  auto c = representative(store, study, "continuous", o.pair_rate_hz, why_c);
  auto s = representative(store, study, "settle", o.pair_rate_hz, why_s);
  if (c && s) {
    out.pair = FigPair{o.pair_rate_hz, std::move(*c), std::move(*s)};
  } else {
    const std::string why = !c ? why_c : why_s;
    out.skipped["fig9"] = why;
    out.skipped["fig10"] = why;
  }

  std::string why1;
  if (auto f1 = course_figure(store, study, why1))
    out.fig1 = std::move(*f1);
  else
    out.skipped["fig1"] = why1;

  if (with_fig5) {
    // The operating point: the store's first corridor (or end-to-end) trial as it ran, else the
    // shipped parameters and course.
    const campaign::StudyTrial* ran = nullptr;
    for (const auto& t : study.trials)
      if (t.cell.kind == TrialKind::corridor || t.cell.kind == TrialKind::e2e) {
        ran = &t;
        break;
      }
    trial::TrialOptions opt;
    opt.kind = TrialKind::corridor;
    const nav::NavParams p = trial::resolve_params(opt);
    double L = p.avoidance.footprint_length_m, W = p.avoidance.footprint_width_m, C = 0;
    std::string from = "the shipped parameters and course";
    console::TrialContext ctx;
    if (ran) {
      ctx = console::trial_context(ran->info);
      L = ctx.footprint_length_m, W = ctx.footprint_width_m;
      from = fmt::format("trial {} (its parameters and course)", ran->info.id);
    } else {
      db::TrialInfo info;
      info.kind = "corridor";
      ctx = console::trial_context(info);
    }
    if (!ctx.corridor_half_width_m) {
      out.skipped["fig5"] = "the course has no corridor (two parallel walls) to mark the operating point";
    } else {
      C = 2 * *ctx.corridor_half_width_m;
      out.fig5 = feasibility_figure(L, W, C, p.corridor.push_m, from, o.grid_length_steps, o.grid_corridor_steps,
                                    o.disc_inplace);
    }
  }
  return out;
}

}  // namespace s2d::figures
