// The paper's figures drawn with the plot engine, one function per figure, from FigureSet only.
#include "console/figures/figure_draw.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "shared/math/vec2.hpp"

namespace s2d::figures {
namespace {

using plot::rgb;
using plot::XY;

constexpr float kCaptionHeight = 34;     // two lines of text under the plots
constexpr double kArmOffset_hz = 0.45;   // Figure 7: the arms side by side at each rate
constexpr double kSettleDoseOffset = 0.006;  // Figure 8: the same, as a share of the x range
constexpr float kLeftMargin = 52, kRightMargin = 8, kTitleRow = 16, kBottomRow = 32;  // plot.cpp's, x_label set

std::span<const double> span(const std::vector<double>& v) { return {v.data(), v.size()}; }
std::span<const float> span(const std::vector<float>& v) { return {v.data(), v.size()}; }

void fig7(const Fig7& f, float h, PlotTransforms* out) {
  plot::PlotSpec spec;
  spec.id = "fig7";
  spec.title = "Figure 7: summit-arrival overshoot rate (trace criterion) vs control-loop rate; Wilson 95%";
  spec.x_label = "control-loop rate f, Hz";
  spec.height_px = h;
  double lo = 1e9, hi = -1e9;
  for (const auto& c : f.cells) lo = std::min(lo, c.rate_hz), hi = std::max(hi, c.rate_hz);
  spec.x = {lo - 5, hi + 5};
  spec.y_auto = false;
  spec.y = {-0.05, 1.22};  // room for the legend above 100%
  if (!plot::BeginPlot(spec)) return;
  for (const char* arm : {"continuous", "settle"}) {
    const bool cont = std::string(arm) == "continuous";
    const plot::Color col = cont ? kContinuousColor : kSettleColor;
    const double dx = cont ? -kArmOffset_hz : kArmOffset_hz;
    std::vector<double> x, l, u;
    std::vector<XY> pts, matrix_pts, sens_pts;
    for (const auto& c : f.cells) {
      if (c.cadence != arm || c.n == 0) continue;
      x.push_back(c.rate_hz + dx), l.push_back(c.wilson95.lo), u.push_back(c.wilson95.hi);
      (c.role == "matrix" ? matrix_pts : sens_pts).push_back({c.rate_hz + dx, c.rate});
      plot::PlotText(c.rate_hz + dx, c.rate, fmt::format("{}/{}", c.overshoot, c.n), col, cont ? -34.0f : 6.0f,
                     -16.0f);
    }
    std::sort(matrix_pts.begin(), matrix_pts.end(), [](XY a, XY b) { return a.x < b.x; });
    plot::PlotPath(matrix_pts, (col & 0x00FFFFFFu) | 0x90000000u, 1.5f);
    plot::PlotErrorBars(x, l, u, col);
    plot::PlotScatter(matrix_pts, col, cont ? plot::Marker::circle : plot::Marker::square, 4.0f);
    plot::PlotScatter(sens_pts, col, plot::Marker::open_circle, 5.0f);
    plot::PlotNote(cont ? "continuous climbing (circles)" : "climb-settle cadence (squares)", col);
  }
  plot::PlotNote("open markers: sensitivity cells (0.35 m/s); numbers: overshoot/n", rgb(200, 200, 200));
  const plot::PlotInput in = plot::EndPlot();
  if (out) (*out)["fig7"] = in.transform;
}

void dashed(const std::vector<CurvePoint>& c, plot::Color col) {
  for (std::size_t i = 0; i + 1 < c.size(); i += 8) {
    std::vector<XY> seg;
    for (std::size_t k = i; k < std::min(c.size(), i + 5); ++k) seg.push_back({c[k].dose_m, c[k].p});
    plot::PlotPath(seg, col, 1.5f);
  }
}

void fig8(const Fig8& f, float h, PlotTransforms* out) {
  plot::PlotSpec spec;
  spec.id = "fig8";
  spec.title = "Figure 8: overshoot vs per-period advance x = v/f; logistic fit (continuous arm), x* marked";
  spec.x_label = "x = v / f, m per control period";
  spec.height_px = h;
  spec.x = {f.dose_min_m, f.dose_max_m};
  spec.y_auto = false;
  spec.y = {-0.1, 1.1};
  if (!plot::BeginPlot(spec)) return;
  // every trial at its dose: overshoot at the top, safe at the bottom, arms a little apart
  std::vector<XY> rug_c, rug_s;
  for (const auto& t : f.trials) {
    const bool cont = t.cadence == "continuous";
    (cont ? rug_c : rug_s).push_back({t.dose_m, t.overshoot ? (cont ? 1.06 : 1.03) : (cont ? -0.06 : -0.03)});
  }
  plot::PlotScatter(rug_c, (kContinuousColor & 0x00FFFFFFu) | 0x80000000u, plot::Marker::circle, 2.0f);
  plot::PlotScatter(rug_s, (kSettleColor & 0x00FFFFFFu) | 0x80000000u, plot::Marker::square, 1.5f);
  std::vector<XY> curve;
  for (const auto& p : f.curve) curve.push_back({p.dose_m, p.p});
  plot::PlotPath(curve, kFitColor, 2.0f);
  dashed(f.curve_with_legacy, kLegacyColor);
  for (const char* arm : {"continuous", "settle"}) {
    const bool cont = std::string(arm) == "continuous";
    std::vector<double> x, l, u;
    std::vector<XY> fit_pts, legacy_pts;
    for (const auto& c : f.cells) {
      if (c.cadence != arm) continue;
      x.push_back(c.dose_m), l.push_back(c.wilson95.lo), u.push_back(c.wilson95.hi);
      (c.role == "legacy" ? legacy_pts : fit_pts).push_back({c.dose_m, c.rate});
    }
    const plot::Color col = cont ? kContinuousColor : kSettleColor;
    if (!cont) {  // drawn a little right of the continuous cell at the same dose, so both show
      const double dx = kSettleDoseOffset * (f.dose_max_m - f.dose_min_m);
      for (auto& v : x) v += dx;
      for (auto& p : fit_pts) p.x += dx;
      for (auto& p : legacy_pts) p.x += dx;
    }
    plot::PlotErrorBars(x, l, u, col);
    plot::PlotScatter(fit_pts, col, cont ? plot::Marker::circle : plot::Marker::square, 4.0f);
    plot::PlotScatter(legacy_pts, col, plot::Marker::open_circle, 5.0f);
  }
  if (f.fit) {
    plot::PlotVLine(f.fit->x_star(), kFitColor, fmt::format("x* = {:.4f} m", f.fit->x_star()).c_str());
    plot::PlotNote(fmt::format("logistic fit, continuous matrix + sensitivity cells (solid): alpha {:.3f}, beta {:.1f}, "
                               "n {}; x* {:.4f} m = {:.1f} Hz at 0.30 m/s",
                               f.fit->alpha, f.fit->beta, f.fit->n_trials, f.fit->x_star(),
                               f.fit->critical_rate_hz(0.30)),
                   kFitColor);
  } else {
    plot::PlotNote("no logistic fit: " + f.fit_error, kFitColor);
  }
  if (f.fit_with_legacy)
    plot::PlotNote(fmt::format("with the legacy ~50 Hz batch (dashed, open markers): x* {:.4f} m",
                               f.fit_with_legacy->x_star()),
                   kLegacyColor);
  plot::PlotNote("circles: continuous cells; squares: climb-settle (drawn just right of its dose); dots: trials "
                 "(top overshoot, bottom safe)",
                 rgb(200, 200, 200));
  const plot::PlotInput in = plot::EndPlot();
  if (out) (*out)["fig8"] = in.transform;
}

plot::Range time_range(const TrialSeries& a, const TrialSeries* b = nullptr) {
  double lo = a.t_s.empty() ? 0 : a.t_s.front(), hi = a.t_s.empty() ? 1 : a.t_s.back();
  if (b && !b->t_s.empty()) lo = std::min(lo, b->t_s.front()), hi = std::max(hi, b->t_s.back());
  return {lo, hi > lo ? hi : lo + 1};
}

// A fixed y range over the series with a quarter of it free at the top, where the legend sits.
plot::Range with_headroom(std::initializer_list<const std::vector<float>*> series, double also) {
  double lo = also, hi = also;
  for (const auto* v : series)
    for (float x : *v)
      if (std::isfinite(x)) lo = std::min<double>(lo, x), hi = std::max<double>(hi, x);
  const double span = hi - lo > 1e-9 ? hi - lo : 1.0;
  return {lo - 0.05 * span, hi + 0.35 * span};
}

std::string who(const TrialSeries& s) {
  return fmt::format("{} (trial {}, seed {}, {})", s.cadence == "settle" ? "climb-settle" : "continuous", s.trial_id,
                     s.seed, s.outcome);
}

void fig9(const FigPair& f, float h, PlotTransforms* out) {
  const plot::Range x = time_range(f.continuous, &f.settle);
  plot::PlotSpec a;
  a.id = "fig9/pitch";
  a.title = "Figure 9 (a): body pitch (IMU), deg, + nose down";
  a.height_px = h / 2;
  a.x = x;
  a.y_auto = false;
  a.y = with_headroom({&f.continuous.pitch_deg, &f.settle.pitch_deg}, f.continuous.nose_down_deg);
  if (plot::BeginPlot(a)) {
    for (const TrialSeries* s : {&f.continuous, &f.settle}) {
      const plot::Color col = s->cadence == "settle" ? kSettleColor : kContinuousColor;
      plot::PlotLine(who(*s).c_str(), span(s->t_s), span(s->pitch_deg), col, {}, 2.0f);
      if (s->arrival_t_s >= 0) plot::PlotVLine(s->arrival_t_s, (col & 0x00FFFFFFu) | 0x90000000u, "arrival");
    }
    plot::DragLineY("nose_down", f.continuous.nose_down_deg, rgb(255, 80, 80),
                    fmt::format("+{:g} deg nose-down", f.continuous.nose_down_deg).c_str());
    const plot::PlotInput in = plot::EndPlot();
    if (out) (*out)["fig9/pitch"] = in.transform;
  }
  plot::PlotSpec b;
  b.id = "fig9/forward";
  b.title = "Figure 9 (b): forward displacement (odometry along the start heading), m";
  b.x_label = "trial time, s";
  b.height_px = h / 2;
  b.x = x;
  b.y_auto = false;
  b.y = with_headroom({&f.continuous.forward_m, &f.settle.forward_m}, 0.0);
  if (plot::BeginPlot(b)) {
    for (const TrialSeries* s : {&f.continuous, &f.settle})
      plot::PlotLine(who(*s).c_str(), span(s->t_s), span(s->forward_m),
                     s->cadence == "settle" ? kSettleColor : kContinuousColor, {}, 2.0f);
    const plot::PlotInput in = plot::EndPlot();
    if (out) (*out)["fig9/forward"] = in.transform;
  }
}

void feet(const TrialSeries& s, const char* id, const char* title, float h, bool x_label, PlotTransforms* out) {
  plot::PlotSpec spec;
  spec.id = id;
  spec.title = title;
  spec.height_px = h;
  spec.x = time_range(s);
  spec.y_auto = false;
  spec.y = with_headroom({&s.foot_force[0], &s.foot_force[1], &s.foot_force[2], &s.foot_force[3]}, s.contact_threshold);
  if (x_label) spec.x_label = "trial time, s";
  if (!plot::BeginPlot(spec)) return;
  std::vector<plot::Interval> iv;
  for (const auto& i : s.all_four) iv.push_back({i.t0_s, i.t1_s});
  plot::PlotShaded("all four above the threshold", iv, rgb(90, 200, 90, 45));
  if (s.dwell) {
    const plot::Interval dw{s.dwell->t0_s, s.dwell->t1_s};
    plot::PlotShaded("the dwell", std::span<const plot::Interval>(&dw, 1), rgb(90, 230, 90, 90));
  }
  for (int k = 0; k < 4; ++k)
    plot::PlotLine(fmt::format("foot_force[{}]", k).c_str(), span(s.t_s), span(s.foot_force[k]), plot::palette(k + 4),
                   {}, 1.0f);
  plot::DragLineY("contact", s.contact_threshold, rgb(255, 80, 80),
                  fmt::format("contact threshold {:g}", s.contact_threshold).c_str());
  plot::PlotNote(fmt::format("{}: longest all-four dwell (trace criterion) {:.2f} s", who(s), s.four_foot_dwell_s),
                 rgb(120, 230, 120));
  const plot::PlotInput in = plot::EndPlot();
  if (out) (*out)[id] = in.transform;
}

void fig10(const FigPair& f, float h, PlotTransforms* out) {
  feet(f.settle, "fig10/settle", "Figure 10 (a): climb-settle, foot forces (sensor units); shaded: all four above",
       h / 2, false, out);
  feet(f.continuous, "fig10/continuous", "Figure 10 (b): continuous, foot forces (sensor units); shaded: all four above",
       h / 2, true, out);
}

void fig5(const Fig5& f, float h, PlotTransforms* out) {
  plot::PlotSpec spec;
  spec.id = "fig5";
  spec.title = "Figure 5: corner-turn feasibility over body length L x corridor width C (W fixed)";
  spec.x_label = "body length L, m";
  spec.height_px = h;
  const double dl = f.length_m.size() > 1 ? f.length_m[1] - f.length_m[0] : 0.01;
  const double dc = f.corridor_m.size() > 1 ? f.corridor_m[1] - f.corridor_m[0] : 0.01;
  spec.x = {f.length_m.front() - dl / 2, f.length_m.back() + dl / 2};
  spec.y_auto = false;
  spec.y = {f.corridor_m.front() - dc / 2, f.corridor_m.back() + dc / 2};
  if (!plot::BeginPlot(spec)) return;
  std::vector<plot::Box> boxes;
  for (std::size_t i = 0; i < f.length_m.size(); ++i)
    for (std::size_t j = 0; j < f.corridor_m.size(); ++j)
      boxes.push_back({f.length_m[i] - dl / 2, f.length_m[i] + dl / 2, f.corridor_m[j] - dc / 2,
                       f.corridor_m[j] + dc / 2, kRegionColors[f.region[i][j]]});
  plot::PlotBoxes(boxes);
  std::vector<XY> disc;
  for (const auto& p : f.disc_bound) disc.push_back({p.dose_m, p.p});
  plot::PlotPath(disc, rgb(240, 240, 240), 2.0f);
  const XY op{f.operating_length_m, f.operating_corridor_m};
  plot::PlotScatter(std::span<const XY>(&op, 1), rgb(255, 220, 0), plot::Marker::star, 9.0f);
  plot::PlotText(op.x, op.y, fmt::format("this course: L {:g} m, C {:g} m", op.x, op.y), rgb(255, 220, 0), 10, 4);
  plot::PlotNote("in-place feasible", plot::rgb(120, 220, 130));
  plot::PlotNote("split turn (45-push-45) only", plot::rgb(230, 210, 110));
  plot::PlotNote("neither (pass-through only)", plot::rgb(230, 120, 120));
  plot::PlotNote(fmt::format("white: disc bound C = sqrt(L^2+W^2) / (2 (2 - sqrt 2)); W {:g} m, push {:g} m", f.width_m,
                             f.push_m),
                 rgb(240, 240, 240));
  const plot::PlotInput in = plot::EndPlot();
  if (out) (*out)["fig5"] = in.transform;
}

std::vector<XY> box_corners(Vec2 c, double sx, double sy, double yaw) {
  std::vector<XY> out;
  for (const auto& [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    const Vec2 p = c + rotate(Vec2{a * sx / 2, b * sy / 2}, yaw);
    out.push_back({p.x, p.y});
  }
  return out;
}

void fig1(const Fig1& f, float h, PlotTransforms* out) {
  const Course& c = f.course;
  plot::PlotSpec spec;
  spec.id = "fig1";
  spec.title = "Figure 1: course plan (world frame, m) with an end-to-end trial's true and odometry paths";
  spec.x_label = "x (east), m";
  spec.height_px = h;
  // equal scale on both axes: the y range follows the plotting area's shape (plot.cpp's margins)
  const double area_w = ImGui::GetContentRegionAvail().x - kLeftMargin - kRightMargin;
  const double area_h = h - kTitleRow - kBottomRow;
  const double sx = c.floor.size_x_m, sy = c.floor.size_y_m;
  const double scale = std::min(area_w / sx, area_h / sy);  // px per m
  const double span_x = area_w / scale, span_y = area_h / scale;
  spec.x = {sx / 2 - span_x / 2, sx / 2 + span_x / 2};
  spec.y_auto = false;
  spec.y = {sy / 2 - span_y / 2, sy / 2 + span_y / 2};
  if (!plot::BeginPlot(spec)) return;
  const plot::Box floor{0, sx, 0, sy, rgb(48, 48, 52)};
  plot::PlotBoxes(std::span<const plot::Box>(&floor, 1));
  if (c.platform)
    for (std::size_t i = 0; i < c.platform->levels.size(); ++i) {
      const double e = c.platform->levels[i].size_m / 2;
      const unsigned g = 70 + 30 * static_cast<unsigned>(i);
      const plot::Box b{c.platform->center_m.x - e, c.platform->center_m.x + e, c.platform->center_m.y - e,
                        c.platform->center_m.y + e, rgb(g, g, g + 10)};
      plot::PlotBoxes(std::span<const plot::Box>(&b, 1));
    }
  if (c.track) {  // the laid tape as filled quads, one per stretch, each reaching half a width past its ends
    const double hw = c.track->width_m / 2, step = 0.05;
    for (double a = c.track->begin_m; a < c.track->end_m; a += step) {
      const double b = std::min(a + step, c.track->end_m);
      const Vec2 p = c.track->point_at(a), q = c.track->point_at(b);
      const double len = norm(q - p);
      if (len < 1e-9) continue;
      const Vec2 u = (1.0 / len) * (q - p), n{-u.y, u.x};
      const Vec2 p0 = p - hw * u, q0 = q + hw * u;
      const std::vector<XY> quad{{(p0 + hw * n).x, (p0 + hw * n).y}, {(q0 + hw * n).x, (q0 + hw * n).y},
                                 {(q0 - hw * n).x, (q0 - hw * n).y}, {(p0 - hw * n).x, (p0 - hw * n).y}};
      plot::PlotPath(quad, 0, 1.0f, true, rgb(15, 15, 15));
    }
  }
  for (const auto& w : c.walls) {
    const XY seg[2] = {{w.from_m.x, w.from_m.y}, {w.to_m.x, w.to_m.y}};
    plot::PlotPath(seg, rgb(230, 200, 120), std::max(2.0f, static_cast<float>(w.thickness_m * scale)));
  }
  for (const auto& o : c.obstacles)
    plot::PlotPath(box_corners(o.center_m, o.size_x_m, o.size_y_m, o.yaw_rad), rgb(230, 160, 100), 1.0f, true,
                   rgb(150, 90, 60));
  std::vector<XY> odom, truth;
  for (std::size_t i = 0; i < f.odom_x_m.size(); ++i) odom.push_back({f.odom_x_m[i], f.odom_y_m[i]});
  for (std::size_t i = 0; i < f.true_x_m.size(); ++i) truth.push_back({f.true_x_m[i], f.true_y_m[i]});
  plot::PlotPath(odom, kOdomPathColor, 2.0f);
  plot::PlotPath(truth, kTruePathColor, 2.0f);
  if (!truth.empty()) {
    plot::PlotScatter(std::span<const XY>(&truth.front(), 1), rgb(90, 220, 90), plot::Marker::circle, 5.0f);
    plot::PlotScatter(std::span<const XY>(&truth.back(), 1), rgb(255, 80, 80), plot::Marker::square, 5.0f);
  }
  plot::PlotNote(fmt::format("white: true path (ground truth); blue: odometry from the first true pose; trial {} "
                             "(seed {}, {})",
                             f.trial_id, f.seed, f.outcome),
                 rgb(230, 230, 230));
  plot::PlotNote("green dot: start; red square: end; black: tape; yellow: corridor walls; brown: obstacle",
                 rgb(200, 200, 200));
  const plot::PlotInput in = plot::EndPlot();
  if (out) (*out)["fig1"] = in.transform;
}

}  // namespace

std::string figure_caption(const FigureSet& s, const std::string& name) {
  const std::string from = fmt::format("{}{}", s.db_path, s.campaign ? ", campaign " + *s.campaign : std::string());
  if (name == "fig7" && s.fig7) {
    std::int64_t n = 0;
    for (const auto& c : s.fig7->cells) n += c.n;
    return fmt::format("{} Table 8 cells, {} scorable stair trials (trace criterion: +12 deg nose-down and an all-four "
                       "dwell under 1.0 s). From {}.",
                       s.fig7->cells.size(), n, from);
  }
  if (name == "fig8" && s.fig8)
    return fmt::format("{} cells, {} scorable trials; the fit is the report's (continuous matrix + sensitivity). From {}.",
                       s.fig8->cells.size(), s.fig8->trials.size(), from);
  if ((name == "fig9" || name == "fig10") && s.pair)
    return fmt::format("Representative {:g} Hz pair: per arm the trace criterion's majority outcome, lowest seed "
                       "(continuous: {}; climb-settle: {}). From {}.",
                       s.pair->rate_hz, s.pair->continuous.majority_of, s.pair->settle.majority_of, from);
  if (name == "fig5" && s.fig5)
    return fmt::format("`s2d feasibility`'s model, {} x {} grid, each point evaluated; in-place by {}; operating point "
                       "from {}.",
                       s.fig5->length_m.size(), s.fig5->corridor_m.size(),
                       s.fig5->disc_inplace ? "the disc bound (the paper's)" : "the exact sweep", s.fig5->operating_from);
  if (name == "fig1" && s.fig1)
    return fmt::format("Trial {}: {}. From {}.", s.fig1->trial_id, s.fig1->chosen_as, from);
  const auto k = s.skipped.find(name);
  return k == s.skipped.end() ? std::string() : "skipped: " + k->second;
}

bool draw_figure(const FigureSet& s, const std::string& name, float width_px, float height_px,
                 PlotTransforms* transforms) {
  const bool has = (name == "fig7" && s.fig7) || (name == "fig8" && s.fig8) ||
                   ((name == "fig9" || name == "fig10") && s.pair) || (name == "fig5" && s.fig5) ||
                   (name == "fig1" && s.fig1);
  if (!has) return false;
  ImGui::BeginChild(name.c_str(), ImVec2(width_px, height_px), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const float h = std::max(80.0f, ImGui::GetContentRegionAvail().y - kCaptionHeight);
  if (name == "fig7") fig7(*s.fig7, h, transforms);
  if (name == "fig8") fig8(*s.fig8, h, transforms);
  if (name == "fig9") fig9(*s.pair, h, transforms);
  if (name == "fig10") fig10(*s.pair, h, transforms);
  if (name == "fig5") fig5(*s.fig5, h, transforms);
  if (name == "fig1") fig1(*s.fig1, h, transforms);
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(170, 170, 170, 255));
  ImGui::TextWrapped("%s", figure_caption(s, name).c_str());
  ImGui::PopStyleColor();
  ImGui::EndChild();
  return true;
}

}  // namespace s2d::figures
