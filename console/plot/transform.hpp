// Data <-> pixel mapping of one plot: the single place that decides where a value lands on screen.
// Pure (no ImGui), so tests predict pixels with exactly the function the renderer used.
#pragma once
#include <cmath>

namespace s2d::plot {

struct Range {
  double min = 0.0;
  double max = 1.0;
  double span() const { return max - min; }
  bool valid() const { return std::isfinite(min) && std::isfinite(max) && max > min; }
};

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;  // pixels, top-left origin (framebuffer coordinates)
  bool contains(float px, float py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

// A plot's mapping: x = trial time, y = the panel's value axis (up on screen).
struct Transform {
  Rect rect;  // the plotting area, pixels
  Range x;    // trial time shown, s
  Range y;    // value shown, panel units

  float x_to_px(double t) const { return rect.x + static_cast<float>((t - x.min) / x.span() * rect.w); }
  float y_to_px(double v) const { return rect.y + rect.h - static_cast<float>((v - y.min) / y.span() * rect.h); }
  double px_to_x(float px) const { return x.min + (px - rect.x) / rect.w * x.span(); }
  double px_to_y(float py) const { return y.min + (rect.y + rect.h - py) / rect.h * y.span(); }
  // The pixel row / column a value is drawn on (the renderer's lines are 1 px wide at floor(px)).
  int y_row(double v) const { return static_cast<int>(std::floor(y_to_px(v))); }
  int x_col(double t) const { return static_cast<int>(std::floor(x_to_px(t))); }
};

// A per-series value transform, applied before the axis mapping (unit changes, offsets such as
// "running minimum + margin").
struct ValueMap {
  double scale = 1.0;
  double offset = 0.0;
  double operator()(double v) const { return v * scale + offset; }
};

}  // namespace s2d::plot
