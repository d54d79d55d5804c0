// Writes figures as PNG files (headless, through the console's EGL renderer) with their CSVs beside
// them. This header includes no GL or ImGui.
#pragma once
#include <string>
#include <vector>

#include "console/figures/figure_draw.hpp"

namespace s2d::figures {

struct WrittenFigure {
  std::string name;
  std::string png;                // the PNG's path
  std::vector<std::string> csvs;  // the CSVs' paths
  PlotTransforms transforms;      // what the plots drew with (pixel tests)
};

struct WriteOptions {
  std::string out_dir;  // created if missing (with its parents)
  int width_px = 1200;
  int height_px = 800;
  bool force = false;   // overwrite existing files; without it an existing file is an error
};

// Renders every figure the set has (in figure_names() order) and writes NAME.png and its CSVs into
// out_dir. Before anything is written, every target is checked: an existing file without `force`
// throws ConfigError naming it, so nothing is half-written. Skipped figures write nothing.
std::vector<WrittenFigure> write_figures(const FigureSet& s, const WriteOptions& o);

// The files a figure writes (NAME.png first), for the overwrite check.
std::vector<std::string> figure_files(const FigureSet& s, const std::string& name);

}  // namespace s2d::figures
