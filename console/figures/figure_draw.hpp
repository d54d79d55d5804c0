// Draws a figure of a FigureSet with the plot engine into the current ImGui window, at the cursor,
// in a width x height box. Used by `s2d figures` (headless) and the console's study view. This
// header includes no ImGui.
#pragma once
#include <map>
#include <string>

#include "console/figures/figure_data.hpp"
#include "console/plot/plot.hpp"

namespace s2d::figures {

// The transforms each plot of the figure drew with ("fig7", "fig9/pitch", ...): the pixel tests
// predict colours with them.
using PlotTransforms = std::map<std::string, plot::Transform>;

// The colours of the arms and series (tests look for them).
inline constexpr plot::Color kContinuousColor = plot::rgb(255, 140, 40);
inline constexpr plot::Color kSettleColor = plot::rgb(80, 160, 255);
inline constexpr plot::Color kLegacyColor = plot::rgb(200, 200, 200);
inline constexpr plot::Color kFitColor = plot::rgb(255, 90, 90);
inline constexpr plot::Color kRegionColors[3] = {plot::rgb(60, 120, 70), plot::rgb(150, 130, 50),
                                                 plot::rgb(110, 50, 50)};
inline constexpr plot::Color kTruePathColor = plot::rgb(255, 255, 255);
inline constexpr plot::Color kOdomPathColor = plot::rgb(80, 160, 255);

// Draws figure `name` (figure_names()); false (and nothing drawn) when the set has no data for it.
bool draw_figure(const FigureSet& s, const std::string& name, float width_px, float height_px,
                 PlotTransforms* transforms = nullptr);

// The caption line drawn under the figure's plots (what it shows, from which trials).
std::string figure_caption(const FigureSet& s, const std::string& name);

}  // namespace s2d::figures
