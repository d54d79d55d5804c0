// A top-down grey image of the course floor, built once from the course and immutable afterwards: the
// camera renderer warps it through the floor homography. Only what lies flat on the floor is drawn —
// tiles with their grout, the black tape (absent in its gaps and outside its laid part) and the baffle
// boards over it. Walls, the obstacle and the platform stand up from the floor and are deliberately NOT
// drawn: the line camera looks at the floor just ahead, and the paper's camera serves the line only.
#pragma once
#include <opencv2/core/mat.hpp>

#include "shared/course/course.hpp"

namespace s2d {

// How the floor looks. Grey levels are the scene's radiance before the camera's gain and noise.
struct FloorTextureStyle {
  double m_per_px = 0.002;      // texel size; finer than the camera's ~1-3 mm footprint in its ROI
  int tile_gray = 200;          // light floor tiles
  int tile_gray_variation = 6;  // per-tile brightness spread, +- grey levels (deterministic)
  int grout_gray = 150;         // thin darker lines between tiles
  double grout_width_m = 0.003;
  int tape_gray = 25;        // black tape
  int board_gray = 140;      // baffle board: mid grey, clearly lighter than the tape
  int background_gray = 40;  // beyond the surround (and, in the renderer, above the horizon): dark
  // The course is laid out on a larger tiled floor: tiles (without tape) continue this far past the
  // course floor's edges before the background. 0 puts the dark background right at the floor's edge,
  // where a line follower near the edge would see a tape-dark band (the e2e track's west legs run
  // 0.6 m from it and the camera looks ~0.5-0.8 m ahead).
  double surround_m = 1.0;
};

class FloorTexture {
 public:
  explicit FloorTexture(const Course& course, const FloorTextureStyle& style = {});

  const cv::Mat& image() const { return image_; }  // CV_8UC1, row 0 = north edge (y = size_y + surround)
  const FloorTextureStyle& style() const { return style_; }
  double size_x_m() const { return size_x_m_; }
  double size_y_m() const { return size_y_m_; }
  // World (x, y) metres -> texel coordinates (column, row; texel centres at integers), homogeneous.
  cv::Matx33d world_to_texel() const;
  // Grey level of the texel under a world point (background off the floor); for tests.
  int gray_at(Vec2 world_xy) const;

 private:
  FloorTextureStyle style_;
  double size_x_m_ = 0.0;
  double size_y_m_ = 0.0;
  cv::Mat image_;
};

}  // namespace s2d
