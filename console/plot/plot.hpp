// The plot engine: an ImPlot-like immediate-mode API drawn on ImGui's draw list (Debian ships no
// ImPlot). Between BeginPlot and EndPlot the caller declares items; EndPlot fits the y axis over
// what was declared (when asked), draws everything with one Transform and returns what the user did
// to the plot (PlotInput). The engine never changes application state: the caller turns PlotInput
// into actions, so a click and a script line do the same thing. This header does not include ImGui.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "console/plot/decimate.hpp"
#include "console/plot/runs.hpp"
#include "console/plot/transform.hpp"

namespace s2d::plot {

using Color = std::uint32_t;  // ImGui's packed colour (IM_COL32 layout)
constexpr Color rgb(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
  return (a << 24) | (b << 16) | (g << 8) | r;
}

struct PlotSpec {
  const char* id = "plot";
  const char* title = "";
  float height_px = 150;  // whole widget
  Range x;                // shared trial-time range, s
  bool y_auto = true;     // fit y over the visible items (PlotLine, and lines with fit = true)
  Range y;                // used when !y_auto
  std::optional<double> cursor_t;   // cursor A, s
  std::optional<double> cursor2_t;  // cursor B, s
  bool lanes = false;     // a state-lane plot: y is lane index, no y ticks
  bool show_x_ticks = true;
  const char* x_label = "";  // drawn under the x ticks, right-aligned (figures)
};

struct EventMark {
  double t_s = 0;
  std::string kind;
  std::string detail;
  Color color = 0;
};

// An annotation over a time plot: a translucent band for an interval, a line for a point
// (t1_s == t0_s); hovering shows `label`.
struct BandMark {
  double t0_s = 0, t1_s = 0;
  std::string label;
  Color color = 0;  // the band is drawn at kBandAlpha, the point line and the edges opaque
};
inline constexpr unsigned kBandAlpha = 70;

// What the user did to the plot this frame, in data units.
struct PlotInput {
  Transform transform;  // the mapping EndPlot drew with (tests and the frame report use it)
  bool hovered = false;
  double hover_t = 0, hover_y = 0;
  double pan_dt = 0;           // left drag: move the x range by this, s
  double zoom_factor = 1;      // wheel: scale the x span by this ...
  double zoom_about_t = 0;     // ... keeping this time under the mouse
  std::optional<double> set_cursor_t;   // click
  std::optional<double> set_cursor2_t;  // shift-click
  std::optional<Range> box_x, box_y;    // right drag: zoom to this box
  bool fit = false;                     // double click: whole trial, y auto
  std::optional<Range> annotate_x;      // Ctrl + left drag released: annotate this interval
  std::optional<std::string> dragged_line;  // a draggable DragLineY moved ...
  double dragged_y = 0;                     // ... to this value
};

bool BeginPlot(const PlotSpec& spec);
// A line through (t[i], map(v[i])); a label starting with "##" stays out of the legend, decimated per pixel column; its zero-order-hold value at the
// cursors goes to the legend. Integer thicknesses take ImGui's textured-line fast path.
void PlotLine(const char* label, std::span<const double> t, std::span<const float> v, Color color,
              ValueMap map = {}, float thickness = 2.0f, const MinMaxIndex* index = nullptr);
void PlotLine(const char* label, std::span<const double> t, std::span<const std::int16_t> v, Color color,
              ValueMap map = {}, float thickness = 2.0f);
// A horizontal reference line at y (drawn 1 px on row Transform::y_row(y)); `fit` includes it in
// the y autoscale; `draggable` lets the user move it (reported in PlotInput::dragged_line).
void DragLineY(const char* id, double y, Color color, const char* label, bool fit = true, bool draggable = false);
// Shaded time intervals over the plot's height.
void PlotShaded(const char* label, std::span<const Interval> intervals, Color color);
// One state lane (PlotDigital): runs coloured and named by value; lane 0 is the top one.
void PlotDigital(const char* label, std::span<const Run> runs, int lane, int lane_count,
                 const std::vector<std::string>& names, const std::vector<Color>& colors);
void PlotEvents(std::span<const EventMark> events);
// Annotation bands and points, under the lines (hover: their label).
void PlotBands(std::span<const BandMark> bands);
// A line of text in the legend box (for panels whose readout is not one line item).
void PlotNote(const std::string& text, Color color);
PlotInput EndPlot();

// Items for figures whose x is not time (plot_items.cpp): drawn after the lines, in declaration
// order, with the plot's Transform; never part of the y autoscale (give such plots a y range).
struct XY {
  double x = 0, y = 0;
};
struct Box {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // data units
  Color color = 0;
};
enum class Marker { circle, open_circle, square, star };
// Markers of `size_px` radius at each point.
void PlotScatter(std::span<const XY> pts, Color color, Marker marker = Marker::circle, float size_px = 4.0f);
// A vertical error bar per point: from lo[i] to hi[i] at x[i], with caps `cap_px` wide. The bar is
// `thickness_px` wide, starting at column Transform::x_col(x) (what the pixel tests predict).
void PlotErrorBars(std::span<const double> x, std::span<const double> lo, std::span<const double> hi, Color color,
                   float cap_px = 4.0f, float thickness_px = 1.0f);
// Filled data-space rectangles, each its own colour (region maps).
void PlotBoxes(std::span<const Box> boxes);
// A polyline through data points in their order (paths on a map; no decimation), optionally closed
// and filled (convex polygons).
void PlotPath(std::span<const XY> pts, Color color, float thickness = 2.0f, bool closed = false, Color fill = 0);
// A vertical line at x over the plot's height, with a label at its bottom (the legend is at the top).
void PlotVLine(double x, Color color, const char* label = "");
// Text at a data point (its top-left corner), offset by (dx, dy) pixels.
void PlotText(double x, double y, const std::string& text, Color color, float dx_px = 0, float dy_px = 0);

namespace detail {
// The hook plot_items.cpp uses: a draw call run by EndPlot with the plot's Transform.
using Deferred = std::function<void(const Transform&)>;
bool plot_open();
void defer(Deferred d);
}  // namespace detail

// Palette shared by panels (readable on the dark background).
Color palette(int i);
inline constexpr Color kCursorColor = rgb(255, 220, 0);
inline constexpr Color kCursor2Color = rgb(0, 220, 255);

}  // namespace s2d::plot
