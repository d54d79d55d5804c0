// The plot engine's figure items (plot_items.cpp) drawn headless through EGL: each lands at the
// pixels the plot's own Transform gives, and nowhere near them in the background.
#include <gtest/gtest.h>
#include <imgui.h>

#include "console/app/gl_render.hpp"
#include "console/plot/plot.hpp"

using namespace s2d;

namespace {

constexpr plot::Color kRed = plot::rgb(230, 20, 20), kGreen = plot::rgb(20, 230, 20), kBlue = plot::rgb(20, 20, 230);
constexpr plot::Color kWhite = plot::rgb(250, 250, 250);

bool is(const console::Pixels& p, int x, int y, plot::Color c) {
  const std::uint8_t* q = p.at(x, y);
  return q[0] == (c & 0xFF) && q[1] == ((c >> 8) & 0xFF) && q[2] == ((c >> 16) & 0xFF);
}

TEST(PlotItems, DrawWhereTheTransformSays) {
  console::HeadlessRenderer r(600, 400);
  plot::Transform T;
  const auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 400));
    ImGui::Begin("##items", nullptr, ImGuiWindowFlags_NoDecoration);
    plot::PlotSpec spec;
    spec.id = "items";
    spec.height_px = 360;
    spec.x = {0, 10};
    spec.y_auto = false;
    spec.y = {0, 10};
    spec.x_label = "x, m";
    if (plot::BeginPlot(spec)) {
      const plot::Box box{2, 4, 2, 4, kRed};
      plot::PlotBoxes(std::span<const plot::Box>(&box, 1));
      plot::PlotVLine(7, kGreen);
      const plot::XY pt{8.5, 8};
      plot::PlotScatter(std::span<const plot::XY>(&pt, 1), kBlue, plot::Marker::square, 4.0f);
      const double x[] = {5.5}, lo[] = {1}, hi[] = {6};
      plot::PlotErrorBars(x, lo, hi, kWhite, 3.0f);
      T = plot::EndPlot().transform;
    }
    ImGui::End();
  };
  for (int i = 0; i < 3; ++i) r.frame_with(draw);
  const console::Pixels p = r.pixels();
  ASSERT_GT(T.rect.w, 100);
  // the box fills its data rectangle and stops at its edges
  EXPECT_TRUE(is(p, T.x_col(3), T.y_row(3), kRed));
  EXPECT_TRUE(is(p, T.x_col(2.05), T.y_row(3.95), kRed));
  EXPECT_FALSE(is(p, T.x_col(4.2), T.y_row(3), kRed));
  EXPECT_FALSE(is(p, T.x_col(3), T.y_row(4.2), kRed));
  // the vertical line: its column, top to bottom, not the next columns
  for (double y : {0.5, 5.0, 9.5}) {
    EXPECT_TRUE(is(p, T.x_col(7), T.y_row(y), kGreen)) << y;
    EXPECT_FALSE(is(p, T.x_col(7) + 2, T.y_row(y), kGreen)) << y;
  }
  // the square marker around its point
  EXPECT_TRUE(is(p, static_cast<int>(T.x_to_px(8.5)), static_cast<int>(T.y_to_px(8)), kBlue));
  EXPECT_FALSE(is(p, static_cast<int>(T.x_to_px(8.5)) + 8, static_cast<int>(T.y_to_px(8)), kBlue));
  // the error bar: its column from lo to hi, caps beside it only at the ends
  for (double y = 1.3; y < 5.8; y += 0.5) EXPECT_TRUE(is(p, T.x_col(5.5), T.y_row(y), kWhite)) << y;
  EXPECT_FALSE(is(p, T.x_col(5.5), T.y_row(7), kWhite));
  EXPECT_TRUE(is(p, T.x_col(5.5) + 2, T.y_row(6), kWhite));
  EXPECT_FALSE(is(p, T.x_col(5.5) + 2, T.y_row(3.5), kWhite));
}

}  // namespace
