// The plot engine's items for figures (plot.hpp): markers, error bars, filled boxes, paths, vertical
// lines and text. Each is gathered between BeginPlot and EndPlot and drawn by EndPlot with the
// plot's one Transform, so a test predicts its pixels with the same function.
#include <imgui.h>

#include <cmath>
#include <vector>

#include "console/plot/plot.hpp"

namespace s2d::plot {
namespace {

ImVec2 px(const Transform& T, double x, double y) { return ImVec2(T.x_to_px(x), T.y_to_px(y)); }

void marker(ImDrawList* dl, ImVec2 c, Color color, Marker m, float r) {
  switch (m) {
    case Marker::circle:
      dl->AddCircleFilled(c, r, color, 16);
      break;
    case Marker::open_circle:
      dl->AddCircle(c, r, color, 16, 1.5f);
      break;
    case Marker::square:
      dl->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), color);
      break;
    case Marker::star: {
      ImVec2 p[10];
      for (int i = 0; i < 10; ++i) {
        const float a = -1.5707963f + static_cast<float>(i) * 0.6283185f;
        const float rr = i % 2 == 0 ? r : r * 0.45f;
        p[i] = ImVec2(c.x + rr * std::cos(a), c.y + rr * std::sin(a));
      }
      // a star is not convex: a fan of triangles from its centre
      for (int i = 0; i < 10; ++i) dl->AddTriangleFilled(c, p[i], p[(i + 1) % 10], color);
      break;
    }
  }
}

}  // namespace

void PlotScatter(std::span<const XY> pts, Color color, Marker m, float size_px) {
  if (!detail::plot_open()) return;
  std::vector<XY> v(pts.begin(), pts.end());
  detail::defer([v = std::move(v), color, m, size_px](const Transform& T) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const XY& p : v)
      if (std::isfinite(p.x) && std::isfinite(p.y)) marker(dl, px(T, p.x, p.y), color, m, size_px);
  });
}

void PlotErrorBars(std::span<const double> x, std::span<const double> lo, std::span<const double> hi, Color color,
                   float cap_px, float thickness_px) {
  if (!detail::plot_open()) return;
  struct Bar {
    double x, lo, hi;
  };
  std::vector<Bar> v;
  for (std::size_t i = 0; i < x.size() && i < lo.size() && i < hi.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(lo[i]) && std::isfinite(hi[i])) v.push_back({x[i], lo[i], hi[i]});
  detail::defer([v = std::move(v), color, cap_px, thickness_px](const Transform& T) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const Bar& b : v) {
      const float c = static_cast<float>(T.x_col(b.x));
      const float top = static_cast<float>(T.y_row(b.hi)), bottom = static_cast<float>(T.y_row(b.lo)) + 1;
      dl->AddRectFilled(ImVec2(c, top), ImVec2(c + thickness_px, bottom), color);
      dl->AddRectFilled(ImVec2(c - cap_px, top), ImVec2(c + thickness_px + cap_px, top + 1), color);
      dl->AddRectFilled(ImVec2(c - cap_px, bottom - 1), ImVec2(c + thickness_px + cap_px, bottom), color);
    }
  });
}

void PlotBoxes(std::span<const Box> boxes) {
  if (!detail::plot_open()) return;
  std::vector<Box> v(boxes.begin(), boxes.end());
  detail::defer([v = std::move(v)](const Transform& T) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const Box& b : v) {
      // whole pixels, so neighbouring boxes tile without seams or overlaps
      const ImVec2 a(std::floor(T.x_to_px(b.x0)), std::floor(T.y_to_px(b.y1)));
      const ImVec2 c(std::floor(T.x_to_px(b.x1)), std::floor(T.y_to_px(b.y0)));
      dl->AddRectFilled(a, c, b.color);
    }
  });
}

void PlotPath(std::span<const XY> pts, Color color, float thickness, bool closed, Color fill) {
  if (!detail::plot_open() || pts.empty()) return;
  std::vector<XY> v(pts.begin(), pts.end());
  detail::defer([v = std::move(v), color, thickness, closed, fill](const Transform& T) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    std::vector<ImVec2> p;
    p.reserve(v.size());
    for (const XY& q : v)
      if (std::isfinite(q.x) && std::isfinite(q.y)) p.push_back(px(T, q.x, q.y));
    if (p.size() < 2) return;
    if (fill) dl->AddConvexPolyFilled(p.data(), static_cast<int>(p.size()), fill);
    if (color) dl->AddPolyline(p.data(), static_cast<int>(p.size()), color, closed ? ImDrawFlags_Closed : 0, thickness);
  });
}

void PlotVLine(double x, Color color, const char* label) {
  if (!detail::plot_open() || !std::isfinite(x)) return;
  detail::defer([x, color, text = std::string(label)](const Transform& T) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float c = static_cast<float>(T.x_col(x));
    dl->AddRectFilled(ImVec2(c, T.rect.y), ImVec2(c + 1, T.rect.y + T.rect.h), color);
    if (!text.empty()) dl->AddText(ImVec2(c + 4, T.rect.y + T.rect.h - 16), color, text.c_str());  // the legend is at the top
  });
}

void PlotText(double x, double y, const std::string& text, Color color, float dx_px, float dy_px) {
  if (!detail::plot_open()) return;
  detail::defer([x, y, text, color, dx_px, dy_px](const Transform& T) {
    const ImVec2 p = px(T, x, y);
    ImGui::GetWindowDrawList()->AddText(ImVec2(p.x + dx_px, p.y + dy_px), color, text.c_str());
  });
}

}  // namespace s2d::plot
