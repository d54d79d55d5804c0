#include "console/plot/plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "console/plot/readout.hpp"

namespace s2d::plot {
namespace {

constexpr float kLeftMargin = 52;   // y tick labels
constexpr float kBottomMargin = 16; // x tick labels
constexpr float kTitleHeight = 16;

struct LineItem {
  std::string label;
  Decimated d;
  Color color;
  float thickness;
  std::optional<double> at_a, at_b;  // hold values at the cursors
};
struct HLineItem {
  std::string id, label;
  double y;
  Color color;
  bool fit, drag;
};
struct ShadeItem {
  std::string label;
  std::vector<Interval> intervals;
  Color color;
};
struct LaneItem {
  std::string label;
  std::vector<Run> runs;
  int lane, lanes;
  std::vector<std::string> names;
  std::vector<Color> colors;
};

struct Context {
  bool open = false;
  PlotSpec spec;
  Rect frame, area;
  bool hovered = false, active = false, activated = false;
  ImGuiID id = 0;
  std::vector<LineItem> lines;
  std::vector<HLineItem> hlines;
  std::vector<ShadeItem> shades;
  std::vector<LaneItem> lanes;
  std::vector<EventMark> events;
  std::vector<BandMark> bands;
  std::vector<std::pair<std::string, Color>> notes;
  std::vector<detail::Deferred> deferred;  // plot_items.cpp's primitives, drawn in declaration order
};
Context g;

ImVec2 v2(float x, float y) { return ImVec2(x, y); }

double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return mag * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
}

// Enough decimals to tell ticks `step` apart (0.005 -> 3).
int decimals(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

void fmt_value(char* buf, std::size_t n, double v) {
  const double a = std::fabs(v);
  if (a != 0 && (a < 0.01 || a >= 1e5))
    std::snprintf(buf, n, "%.3g", v);
  else
    std::snprintf(buf, n, "%.3f", v);
}

void draw_ticks(ImDrawList* dl, const Transform& T, bool y_ticks, bool x_ticks) {
  const Color grid = rgb(255, 255, 255, 22), text = rgb(190, 190, 190);
  const Rect& r = T.rect;
  char buf[32];
  if (x_ticks) {
    const double step = nice_step(T.x.span(), std::max(2, static_cast<int>(r.w / 90)));
    for (double t = std::ceil(T.x.min / step) * step; t <= T.x.max; t += step) {
      const float px = std::floor(T.x_to_px(t)) + 0.5f;
      dl->AddLine(v2(px, r.y), v2(px, r.y + r.h), grid);
      std::snprintf(buf, sizeof buf, "%.*f", step < 0.01 ? decimals(step) : step < 1 ? 2 : 0, t);
      dl->AddText(v2(px - 10, r.y + r.h + 1), text, buf);
    }
  }
  if (y_ticks) {
    const double step = nice_step(T.y.span(), std::max(2, static_cast<int>(r.h / 28)));
    for (double v = std::ceil(T.y.min / step) * step; v <= T.y.max; v += step) {
      const float py = std::floor(T.y_to_px(v)) + 0.5f;
      dl->AddLine(v2(r.x, py), v2(r.x + r.w, py), grid);
      std::snprintf(buf, sizeof buf, "%.*f", step < 0.01 ? decimals(step) : step < 0.1 ? 2 : step < 1 ? 1 : 0,
                    std::fabs(v) < 1e-12 ? 0.0 : v);
      const float w = ImGui::CalcTextSize(buf).x;
      dl->AddText(v2(r.x - w - 4, py - 7), text, buf);
    }
  }
}

// Dense data (several samples per pixel column) is drawn as one vertical span per column, from the
// column's min to its max, stretched to the previous column's last value so the trace stays
// connected: two triangles a column, whatever the sample count. A software rasterizer pays per
// triangle, and an anti-aliased polyline through first/min/max/last costs ~10 times more. Sparse
// data (zoomed in) is an anti-aliased polyline through the samples.
void draw_line(ImDrawList* dl, const Transform& T, const LineItem& l) {
  const auto& cols = l.d.columns;
  const bool dense = l.d.visible_samples > 2 * cols.size() && cols.size() > 1;
  if (dense) {
    const float w = std::max(1.0f, std::round(l.thickness));
    // neighbouring columns that cover the same pixel rows merge into one rectangle (flat stretches
    // of a signal cost two triangles, not two per column)
    struct Span {
      float x0, x1, y0, y1;
    };
    std::vector<Span> spans;
    spans.reserve(cols.size());
    std::vector<std::pair<ImVec2, ImVec2>> joins;  // sloped joins across empty columns and the edges
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const Column& c = cols[i];
      float lo = c.min, hi = c.max;
      if (i > 0 && cols[i - 1].px == c.px - 1) {
        lo = std::min(lo, cols[i - 1].last);
        hi = std::max(hi, cols[i - 1].last);
      } else if (i > 0) {
        joins.push_back({v2(T.rect.x + cols[i - 1].px + 0.5f, T.y_to_px(cols[i - 1].last)),
                         v2(T.rect.x + c.px + 0.5f, T.y_to_px(c.first))});
      }
      const float x = T.rect.x + c.px;
      const float y0 = std::floor(T.y_to_px(hi)), y1 = std::floor(T.y_to_px(lo)) + 1;
      if (!spans.empty() && spans.back().y0 == y0 && spans.back().y1 == y1 && spans.back().x1 >= x)
        spans.back().x1 = x + w;
      else
        spans.push_back({x, x + w, y0, y1});
    }
    dl->PrimReserve(static_cast<int>(spans.size()) * 6, static_cast<int>(spans.size()) * 4);
    for (const Span& sp : spans) dl->PrimRect(v2(sp.x0, sp.y0), v2(sp.x1, sp.y1), l.color);
    if (l.d.has_before)
      joins.push_back({v2(T.x_to_px(l.d.t_before), T.y_to_px(l.d.v_before)),
                       v2(T.rect.x + cols.front().px + 0.5f, T.y_to_px(cols.front().first))});
    if (l.d.has_after)
      joins.push_back({v2(T.rect.x + cols.back().px + 0.5f, T.y_to_px(cols.back().last)),
                       v2(T.x_to_px(l.d.t_after), T.y_to_px(l.d.v_after))});
    for (const auto& [a, b] : joins) dl->AddLine(a, b, l.color, l.thickness);
    return;
  }
  std::vector<ImVec2> pts;
  pts.reserve(cols.size() * 4 + 2);
  if (l.d.has_before) pts.push_back(v2(T.x_to_px(l.d.t_before), T.y_to_px(l.d.v_before)));
  for (const auto& c : cols) {
    const float x = T.rect.x + c.px + 0.5f;
    pts.push_back(v2(x, T.y_to_px(c.first)));
    if (c.count > 1) {
      // first -> extreme -> other extreme -> last keeps the whole [min, max] stroke in the column
      const bool up = c.first <= c.last;
      pts.push_back(v2(x, T.y_to_px(up ? c.min : c.max)));
      pts.push_back(v2(x, T.y_to_px(up ? c.max : c.min)));
      pts.push_back(v2(x, T.y_to_px(c.last)));
    }
  }
  if (l.d.has_after) pts.push_back(v2(T.x_to_px(l.d.t_after), T.y_to_px(l.d.v_after)));
  if (pts.size() == 1) dl->AddRectFilled(pts[0], v2(pts[0].x + 2, pts[0].y + 2), l.color);
  if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), l.color, ImDrawFlags_None, l.thickness);
}

}  // namespace

Color palette(int i) {
  static constexpr Color p[] = {rgb(80, 160, 255), rgb(255, 140, 40), rgb(90, 200, 90),  rgb(230, 80, 200),
                                rgb(180, 180, 90), rgb(140, 110, 255), rgb(60, 210, 200), rgb(240, 240, 240)};
  return p[static_cast<std::size_t>(i) % (sizeof p / sizeof p[0])];
}

bool BeginPlot(const PlotSpec& spec) {
  g = Context{};
  g.spec = spec;
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  const float w = std::max(60.0f, ImGui::GetContentRegionAvail().x);
  const float h = std::max(40.0f, spec.height_px);
  g.id = ImGui::GetID(spec.id);  // the id the button below gets
  ImGui::InvisibleButton(spec.id, v2(w, h), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  g.hovered = ImGui::IsItemHovered();
  g.active = ImGui::IsItemActive();
  g.activated = ImGui::IsItemActivated();
  if (!ImGui::IsItemVisible() || !spec.x.valid()) return false;
  g.frame = Rect{pos.x, pos.y, w, h};
  const float left = spec.lanes ? 110.0f : kLeftMargin;
  const float bottom = (spec.show_x_ticks ? kBottomMargin : 2) + (spec.x_label[0] ? kTitleHeight : 0);
  g.area = Rect{std::floor(pos.x + left), std::floor(pos.y + kTitleHeight), std::floor(w - left - 8),
                std::floor(h - kTitleHeight - bottom)};
  if (g.area.w < 10 || g.area.h < 10) return false;
  g.open = true;
  return true;
}

template <class V>
static void add_line(const char* label, std::span<const double> t, std::span<const V> v, Color color, ValueMap map,
                     float thickness, const MinMaxIndex* index) {
  if (!g.open) return;
  Decimated d;
  if constexpr (std::is_same_v<V, float>)
    d = decimate(t, v, g.spec.x, static_cast<int>(g.area.w), map, index);
  else
    d = decimate(t, v, g.spec.x, static_cast<int>(g.area.w), map);
  LineItem l{label, std::move(d), color, thickness, {}, {}};
  if (g.spec.cursor_t)
    if (auto a = hold_value(t, v, *g.spec.cursor_t)) l.at_a = map(*a);
  if (g.spec.cursor2_t)
    if (auto b = hold_value(t, v, *g.spec.cursor2_t)) l.at_b = map(*b);
  g.lines.push_back(std::move(l));
}

void PlotLine(const char* label, std::span<const double> t, std::span<const float> v, Color color, ValueMap map,
              float thickness, const MinMaxIndex* index) {
  add_line(label, t, v, color, map, thickness, index);
}
void PlotLine(const char* label, std::span<const double> t, std::span<const std::int16_t> v, Color color,
              ValueMap map, float thickness) {
  add_line(label, t, v, color, map, thickness, nullptr);
}

void DragLineY(const char* id, double y, Color color, const char* label, bool fit, bool draggable) {
  if (g.open && std::isfinite(y)) g.hlines.push_back({id, label, y, color, fit, draggable});
}

void PlotShaded(const char* label, std::span<const Interval> intervals, Color color) {
  if (!g.open) return;
  ShadeItem s{label, {}, color};
  for (const auto& i : intervals)
    if (i.t1_s >= g.spec.x.min && i.t0_s <= g.spec.x.max) s.intervals.push_back(i);
  g.shades.push_back(std::move(s));
}

void PlotDigital(const char* label, std::span<const Run> runs, int lane, int lane_count,
                 const std::vector<std::string>& names, const std::vector<Color>& colors) {
  if (g.open) g.lanes.push_back({label, {runs.begin(), runs.end()}, lane, lane_count, names, colors});
}

void PlotEvents(std::span<const EventMark> events) {
  if (!g.open) return;
  for (const auto& e : events)
    if (e.t_s >= g.spec.x.min && e.t_s <= g.spec.x.max) g.events.push_back(e);
}

void PlotBands(std::span<const BandMark> bands) {
  if (!g.open) return;
  for (const auto& b : bands)
    if (b.t1_s >= g.spec.x.min && b.t0_s <= g.spec.x.max) g.bands.push_back(b);
}

void PlotNote(const std::string& text, Color color) {
  if (g.open) g.notes.emplace_back(text, color);
}

namespace detail {
bool plot_open() { return g.open; }
void defer(Deferred d) {
  if (g.open) g.deferred.push_back(std::move(d));
}
}  // namespace detail

PlotInput EndPlot() {
  PlotInput in;
  if (!g.open) return in;
  g.open = false;
  const PlotSpec& s = g.spec;
  // y range: the caller's, or fitted over what was declared
  Range y = s.y;
  if (s.lanes) {
    int lanes = 1;
    for (const auto& l : g.lanes) lanes = std::max(lanes, l.lanes);
    y = Range{0, static_cast<double>(lanes)};
  } else if (s.y_auto) {
    double lo = 0, hi = 0;
    bool any = false;
    for (const auto& l : g.lines) {
      double a, b;
      if (value_range(l.d, a, b)) lo = any ? std::min(lo, a) : a, hi = any ? std::max(hi, b) : b, any = true;
    }
    for (const auto& h : g.hlines)
      if (h.fit) lo = any ? std::min(lo, h.y) : h.y, hi = any ? std::max(hi, h.y) : h.y, any = true;
    if (!any) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 1, hi += 1;
    const double pad = 0.06 * (hi - lo);
    y = Range{lo - pad, hi + pad};
  }
  if (!y.valid()) y = Range{0, 1};
  const Transform T{g.area, s.x, y};
  in.transform = T;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const Rect& r = g.area;
  const ImVec2 a0 = v2(r.x, r.y), a1 = v2(r.x + r.w, r.y + r.h);
  // no filled plot background (the window's clear colour shows through: one full-screen layer less
  // for a software rasterizer), just the frame
  dl->AddRect(v2(a0.x - 1, a0.y - 1), v2(a1.x + 1, a1.y + 1), rgb(60, 64, 72));
  dl->AddText(v2(g.frame.x + 4, g.frame.y + 1), rgb(230, 230, 230), s.title);
  if (s.cursor_t && s.cursor2_t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "B-A = %.3f s", *s.cursor2_t - *s.cursor_t);
    dl->AddText(v2(r.x + r.w - ImGui::CalcTextSize(buf).x - 4, g.frame.y + 1), kCursor2Color, buf);
  }
  draw_ticks(dl, T, !s.lanes, s.show_x_ticks);
  if (s.x_label[0]) {
    const ImVec2 ts = ImGui::CalcTextSize(s.x_label);
    dl->AddText(v2(r.x + r.w - ts.x, r.y + r.h + kBottomMargin), rgb(210, 210, 210), s.x_label);
  }
  dl->PushClipRect(a0, a1, true);
  for (const auto& sh : g.shades) {
    // intervals closer than a pixel merge into one rectangle (one blended pass per pixel)
    float x0 = 0, x1 = -1;
    const auto flush = [&] {
      if (x1 > x0) dl->AddRectFilled(v2(x0, r.y), v2(x1, r.y + r.h), sh.color);
    };
    for (const auto& i : sh.intervals) {
      const float a = std::floor(std::max(r.x, T.x_to_px(i.t0_s)));
      const float b = std::max(a + 1, std::ceil(std::min(r.x + r.w, T.x_to_px(i.t1_s))));
      if (a <= x1) {
        x1 = std::max(x1, b);
        continue;
      }
      flush();
      x0 = a, x1 = b;
    }
    flush();
  }
  for (const auto& l : g.lanes) {
    const float lane_h = r.h / static_cast<float>(l.lanes);
    const float y0 = r.y + lane_h * l.lane + 1, y1 = r.y + lane_h * (l.lane + 1) - 1;
    for (const auto& run : l.runs) {
      const float x0 = std::max(r.x, T.x_to_px(run.t0_s));
      const float x1 = std::max(x0 + 1, std::min(r.x + r.w, T.x_to_px(run.t1_s)));
      const auto vi = static_cast<std::size_t>(run.value);
      const Color c = vi < l.colors.size() ? l.colors[vi] : palette(run.value);
      dl->AddRectFilled(v2(x0, y0), v2(x1, y1), c);
      const char* name = vi < l.names.size() ? l.names[vi].c_str() : nullptr;
      char num[16];
      if (!name) std::snprintf(num, sizeof num, "%d", run.value), name = num;
      const ImVec2 ts = ImGui::CalcTextSize(name);
      if (x1 - x0 > 24) {  // the name, clipped to its run
        dl->PushClipRect(v2(x0, y0), v2(x1 - 2, y1), true);
        dl->AddText(v2(x0 + 3, (y0 + y1 - ts.y) / 2), rgb(10, 10, 10), name);
        dl->PopClipRect();
      }
    }
    const ImVec2 ts = ImGui::CalcTextSize(l.label.c_str());
    dl->PopClipRect();
    dl->AddText(v2(g.frame.x + 4, r.y + lane_h * (l.lane + 0.5f) - ts.y / 2), rgb(210, 210, 210), l.label.c_str());
    dl->PushClipRect(a0, a1, true);
  }
  // annotations: the band from the column of t0 to that of t1 (a point: its column), edges opaque
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const BandMark* hovered_band = nullptr;
  for (const auto& b : g.bands) {
    const float x0 = static_cast<float>(T.x_col(b.t0_s)), x1 = static_cast<float>(T.x_col(b.t1_s));
    if (x1 > x0) dl->AddRectFilled(v2(x0, r.y), v2(x1 + 1, r.y + r.h), (b.color & 0x00FFFFFFu) | (kBandAlpha << 24));
    if (g.hovered && mouse.x >= x0 - 2 && mouse.x <= x1 + 3) hovered_band = &b;
  }
  for (const auto& l : g.lines) draw_line(dl, T, l);
  for (const auto& d : g.deferred) d(T);
  // the bands' edges over the lines, so an annotation's start and end stay visible on a dense plot
  for (const auto& b : g.bands) {
    const float x0 = static_cast<float>(T.x_col(b.t0_s)), x1 = static_cast<float>(T.x_col(b.t1_s));
    dl->AddRectFilled(v2(x0, r.y), v2(x0 + 1, r.y + r.h), b.color | 0xFF000000u);
    if (x1 > x0) dl->AddRectFilled(v2(x1, r.y), v2(x1 + 1, r.y + r.h), b.color | 0xFF000000u);
  }
  for (const auto& h : g.hlines) {
    const float row = static_cast<float>(T.y_row(h.y));
    dl->AddRectFilled(v2(r.x, row), v2(r.x + r.w, row + 1), h.color);
    if (!h.label.empty()) {
      const ImVec2 ts = ImGui::CalcTextSize(h.label.c_str());
      const float ty = row - ts.y - 1 < r.y ? row + 2 : row - ts.y - 1;  // below the line at the top edge
      dl->AddText(v2(r.x + r.w - ts.x - 4, ty), h.color, h.label.c_str());
    }
  }
  // events: a thin line and a tag at the top; hovering shows the detail
  const EventMark* hovered_event = nullptr;
  for (const auto& e : g.events) {
    const float x = std::floor(T.x_to_px(e.t_s));
    const Color c = e.color ? e.color : rgb(200, 200, 200);
    dl->AddRectFilled(v2(x, r.y), v2(x + 1, r.y + r.h), (c & 0x00FFFFFFu) | 0x70000000u);
    dl->AddTriangleFilled(v2(x - 4, r.y), v2(x + 5, r.y), v2(x + 0.5f, r.y + 6), c);
    if (g.hovered && std::fabs(mouse.x - x) < 3) hovered_event = &e;
  }
  // cursors last so they stay visible over everything
  if (s.cursor_t) {
    const float x = static_cast<float>(T.x_col(*s.cursor_t));
    dl->AddRectFilled(v2(x, r.y), v2(x + 1, r.y + r.h), kCursorColor);
  }
  if (s.cursor2_t) {
    const float x = static_cast<float>(T.x_col(*s.cursor2_t));
    dl->AddRectFilled(v2(x, r.y), v2(x + 1, r.y + r.h), kCursor2Color);
  }
  // legend with the zero-order-hold readouts at the cursors
  {
    float ly = r.y + 3;
    char buf[160], va[24], vb[24], vd[24];
    for (const auto& l : g.lines) {
      if (l.label.rfind("##", 0) == 0) continue;  // ImGui's convention: a hidden label
      std::string text = l.label;
      if (l.at_a) fmt_value(va, sizeof va, *l.at_a), text += std::string("  A ") + va;
      if (l.at_b) fmt_value(vb, sizeof vb, *l.at_b), text += std::string("  B ") + vb;
      if (l.at_a && l.at_b) fmt_value(vd, sizeof vd, *l.at_b - *l.at_a), text += std::string("  B-A ") + vd;
      std::snprintf(buf, sizeof buf, "%s", text.c_str());
      const ImVec2 ts = ImGui::CalcTextSize(buf);
      dl->AddRectFilled(v2(r.x + 3, ly - 1), v2(r.x + 18 + ts.x, ly + ts.y), rgb(0, 0, 0, 150));
      dl->AddRectFilled(v2(r.x + 5, ly + 4), v2(r.x + 13, ly + 10), l.color);
      dl->AddText(v2(r.x + 16, ly - 1), rgb(230, 230, 230), buf);
      ly += ts.y + 1;
    }
    for (const auto& [text, color] : g.notes) {
      const ImVec2 ts = ImGui::CalcTextSize(text.c_str());
      dl->AddRectFilled(v2(r.x + 3, ly - 1), v2(r.x + 8 + ts.x, ly + ts.y), rgb(0, 0, 0, 150));
      dl->AddText(v2(r.x + 5, ly - 1), color, text.c_str());
      ly += ts.y + 1;
    }
  }
  // input -> PlotInput (the caller applies it as actions)
  const ImGuiIO& io = ImGui::GetIO();
  in.hovered = g.hovered;
  if (g.hovered) {
    in.hover_t = T.px_to_x(mouse.x);
    in.hover_y = T.px_to_y(mouse.y);
    if (io.MouseWheel != 0) {
      in.zoom_factor = std::pow(0.8, io.MouseWheel);
      in.zoom_about_t = in.hover_t;
    }
    if (ImGui::IsMouseDoubleClicked(0)) in.fit = true;
  }
  ImGuiStorage* st = ImGui::GetStateStorage();
  const ImGuiID grab_key = g.id + 1;
  if (g.activated && ImGui::IsMouseClicked(0)) {
    int grabbed = -1;
    for (std::size_t i = 0; i < g.hlines.size(); ++i)
      if (g.hlines[i].drag && std::fabs(T.y_to_px(g.hlines[i].y) - mouse.y) < 5) grabbed = static_cast<int>(i);
    st->SetInt(grab_key, grabbed);
  }
  if (g.active && ImGui::IsMouseDown(0)) {
    const int grabbed = st->GetInt(grab_key, -1);
    if (grabbed >= 0 && grabbed < static_cast<int>(g.hlines.size())) {
      in.dragged_line = g.hlines[static_cast<std::size_t>(grabbed)].id;
      in.dragged_y = T.px_to_y(mouse.y);
    } else if (io.KeyCtrl) {
      // Ctrl + drag marks an interval to annotate instead of panning (the press is MouseClickedPos)
      const float c0 = io.MouseClickedPos[0].x;
      if (std::fabs(mouse.x - c0) > 2)
        dl->AddRectFilled(v2(std::min(c0, mouse.x), r.y), v2(std::max(c0, mouse.x), r.y + r.h), rgb(255, 255, 255, 40));
    } else if (ImGui::IsMouseDragging(0, 2.0f) && io.MouseDelta.x != 0) {
      in.pan_dt = -io.MouseDelta.x / r.w * s.x.span();
    }
  }
  if (ImGui::IsMouseReleased(0) && io.KeyCtrl && io.MouseDragMaxDistanceSqr[0] >= 9 &&
      r.contains(io.MouseClickedPos[0].x, io.MouseClickedPos[0].y) && st->GetInt(grab_key, -1) < 0) {
    const float c0 = io.MouseClickedPos[0].x;
    const float a = std::clamp(std::min(c0, mouse.x), r.x, r.x + r.w), b = std::clamp(std::max(c0, mouse.x), r.x, r.x + r.w);
    in.annotate_x = Range{T.px_to_x(a), T.px_to_x(b)};
  }
  if (g.hovered && ImGui::IsMouseReleased(0) && io.MouseDragMaxDistanceSqr[0] < 9 && st->GetInt(grab_key, -1) < 0) {
    if (io.KeyShift)
      in.set_cursor2_t = T.px_to_x(mouse.x);
    else
      in.set_cursor_t = T.px_to_x(mouse.x);
  }
  // right drag: box zoom (the press position is ImGui's own MouseClickedPos)
  const ImVec2 p0 = io.MouseClickedPos[1];
  if (r.contains(p0.x, p0.y) && (ImGui::IsMouseDown(1) || ImGui::IsMouseReleased(1))) {
    const float dx = std::fabs(mouse.x - p0.x), dy = std::fabs(mouse.y - p0.y);
    if (dx > 4 || dy > 4) {
      const ImVec2 b0 = v2(std::min(p0.x, mouse.x), std::min(p0.y, mouse.y));
      const ImVec2 b1 = v2(std::max(p0.x, mouse.x), std::max(p0.y, mouse.y));
      dl->AddRectFilled(b0, b1, rgb(120, 170, 255, 50));
      dl->AddRect(b0, b1, rgb(120, 170, 255, 200));
      if (ImGui::IsMouseReleased(1)) {
        in.box_x = Range{T.px_to_x(b0.x), T.px_to_x(b1.x)};
        if (dy > 4 && !s.lanes) in.box_y = Range{T.px_to_y(b1.y), T.px_to_y(b0.y)};
      }
    } else if (ImGui::IsMouseReleased(1) && g.hovered) {
      in.set_cursor2_t = T.px_to_x(mouse.x);
    }
  }
  dl->PopClipRect();
  if (hovered_band && !hovered_event)
    ImGui::SetTooltip("%.3f..%.3f s\n%s", hovered_band->t0_s, hovered_band->t1_s, hovered_band->label.c_str());
  else if (hovered_event) ImGui::SetTooltip("%.3f s  %s\n%s", hovered_event->t_s, hovered_event->kind.c_str(),
                                       hovered_event->detail.c_str());
  else if (g.hovered && !s.lanes && s.x_label[0])  // a figure: x is not time
    ImGui::SetTooltip("x %.4g\ny %.4g", in.hover_t, in.hover_y);
  else if (g.hovered && !s.lanes)
    ImGui::SetTooltip("t %.3f s\ny %.4g", in.hover_t, in.hover_y);
  return in;
}

}  // namespace s2d::plot
