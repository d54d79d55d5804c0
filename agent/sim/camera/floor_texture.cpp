#include "agent/sim/camera/floor_texture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace s2d {
namespace {

struct Interval {
  double from_m;
  double to_m;
};

// [from, to] minus every interval in `holes`.
std::vector<Interval> subtract(Interval base, const std::vector<TrackInterval>& holes) {
  std::vector<Interval> out{base};
  for (const auto& h : holes) {
    std::vector<Interval> next;
    for (const auto& iv : out) {
      if (h.to_m <= iv.from_m || h.from_m >= iv.to_m) {
        next.push_back(iv);
        continue;
      }
      if (h.from_m > iv.from_m) next.push_back({iv.from_m, h.from_m});
      if (h.to_m < iv.to_m) next.push_back({h.to_m, iv.to_m});
    }
    out = std::move(next);
  }
  return out;
}

// A deterministic per-tile value in [-1, 1].
double tile_pattern(int i, int j) {
  std::uint64_t z = (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull) ^
                    (static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full);
  z ^= z >> 29;
  z *= 0xBF58476D1CE4E5B9ull;
  z ^= z >> 32;
  return (static_cast<double>(z & 0xFFFF) / 65535.0) * 2.0 - 1.0;
}

class Painter {
 public:
  Painter(cv::Mat& img, const cv::Matx33d& w2t) : img_(img), w2t_(w2t) {}

  // A rectangle from a to b along the track, half_width to each side, extended by ext_a / ext_b.
  void strip(Vec2 a, Vec2 b, double half_width, double ext_a, double ext_b, int gray) {
    const Vec2 d = (b - a) * (1.0 / norm(b - a));
    const Vec2 n{-d.y, d.x};
    const Vec2 a0 = a - ext_a * d, b0 = b + ext_b * d;
    const Vec2 corners[4] = {a0 + half_width * n, b0 + half_width * n, b0 - half_width * n,
                             a0 - half_width * n};
    cv::Point pts[4];
    for (int k = 0; k < 4; ++k) pts[k] = texel(corners[k]);
    cv::fillConvexPoly(img_, pts, 4, cv::Scalar(gray), cv::LINE_AA, kShift);
  }

 private:
  static constexpr int kShift = 4;  // sub-texel precision: 1/16 texel
  cv::Point texel(Vec2 w) const {
    const cv::Vec3d t = w2t_ * cv::Vec3d(w.x, w.y, 1.0);
    return {static_cast<int>(std::lround(t[0] * (1 << kShift))),
            static_cast<int>(std::lround(t[1] * (1 << kShift)))};
  }
  cv::Mat& img_;
  cv::Matx33d w2t_;
};

// Draws the pieces of the track where `present(s)` holds on the interval list, square-ended. At a polyline
// joint inside a piece each strip runs on by half its width, which fills the corner square as tape is laid.
void paint_track_pieces(Painter& paint, const Track& track, const std::vector<Interval>& pieces,
                        double half_width, int gray) {
  for (std::size_t i = 1; i < track.points_m.size(); ++i) {
    const double sa = track.arclength_m[i - 1], sb = track.arclength_m[i];
    for (const auto& piece : pieces) {
      const double p = std::max(sa, piece.from_m), q = std::min(sb, piece.to_m);
      if (q - p <= 1e-9) continue;
      // Run on past a joint only if the piece continues through it.
      const bool joint_a = i > 1 && p <= sa + 1e-9 && piece.from_m < sa - 1e-9;
      const bool joint_b = i + 1 < track.points_m.size() && q >= sb - 1e-9 && piece.to_m > sb + 1e-9;
      paint.strip(track.point_at(p), track.point_at(q), half_width, joint_a ? half_width : 0.0,
                  joint_b ? half_width : 0.0, gray);
    }
  }
}

void check_gray(const char* what, int g) {
  if (g < 0 || g > 255)
    throw std::invalid_argument(fmt::format("FloorTextureStyle.{} = {} is not a grey level", what, g));
}

}  // namespace

FloorTexture::FloorTexture(const Course& course, const FloorTextureStyle& style)
    : style_(style), size_x_m_(course.floor.size_x_m), size_y_m_(course.floor.size_y_m) {
  if (!(style.m_per_px >= 0.0005 && style.m_per_px <= 0.05))
    throw std::invalid_argument(
        fmt::format("FloorTextureStyle.m_per_px = {} is outside [0.0005, 0.05]", style.m_per_px));
  check_gray("tile_gray", style.tile_gray);
  check_gray("grout_gray", style.grout_gray);
  check_gray("tape_gray", style.tape_gray);
  check_gray("board_gray", style.board_gray);
  check_gray("background_gray", style.background_gray);
  if (!(style.surround_m >= 0.0 && style.surround_m <= 10.0))
    throw std::invalid_argument(
        fmt::format("FloorTextureStyle.surround_m = {} is outside [0, 10]", style.surround_m));
  const double margin = style.surround_m;
  const int cols = static_cast<int>(std::ceil((size_x_m_ + 2 * margin) / style.m_per_px));
  const int rows = static_cast<int>(std::ceil((size_y_m_ + 2 * margin) / style.m_per_px));
  if (cols <= 0 || rows <= 0 || static_cast<double>(cols) * rows > 1e8)
    throw std::invalid_argument(fmt::format("floor texture of {} x {} texels is not sensible", cols, rows));
  image_.create(rows, cols, CV_8UC1);
  image_.setTo(style.tile_gray);

  // Tiles over the course floor and its surround, then grout lines on every tile edge. Tile (i, j) spans
  // [i, i+1) x [j, j+1) tiles from the course origin; i, j < 0 lie in the surround.
  const double tile = course.floor.tile_m;
  const cv::Matx33d w2t = world_to_texel();
  const int i0 = static_cast<int>(std::floor(-margin / tile)),
            i1 = static_cast<int>(std::ceil((size_x_m_ + margin) / tile));
  const int j0 = static_cast<int>(std::floor(-margin / tile)),
            j1 = static_cast<int>(std::ceil((size_y_m_ + margin) / tile));
  auto texel_col = [&](double x) {
    return std::clamp(static_cast<int>(std::lround(w2t(0, 0) * x + w2t(0, 2) + 0.5)), 0, cols);
  };
  auto texel_row = [&](double y) {
    return std::clamp(static_cast<int>(std::lround(w2t(1, 1) * y + w2t(1, 2) + 0.5)), 0, rows);
  };
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1; ++i) {
      const int g = std::clamp(
          static_cast<int>(std::lround(style.tile_gray + style.tile_gray_variation * tile_pattern(i, j))), 0,
          255);
      const int c0 = texel_col(i * tile), c1 = texel_col((i + 1) * tile);
      const int r0 = texel_row((j + 1) * tile), r1 = texel_row(j * tile);  // rows count from the north
      if (c1 > c0 && r1 > r0) image_(cv::Range(r0, r1), cv::Range(c0, c1)).setTo(g);
    }
  }
  Painter paint(image_, w2t);
  const double gw = style.grout_width_m / 2.0;
  for (int i = i0; i <= i1; ++i)
    paint.strip({i * tile, -margin}, {i * tile, size_y_m_ + margin}, gw, 0.0, 0.0, style.grout_gray);
  for (int j = j0; j <= j1; ++j)
    paint.strip({-margin, j * tile}, {size_x_m_ + margin, j * tile}, gw, 0.0, 0.0, style.grout_gray);

  // The tape where it is laid and not in a gap; then the baffle boards on top of it.
  if (course.track) {
    const Track& t = *course.track;
    paint_track_pieces(paint, t, subtract({t.begin_m, t.end_m}, t.gaps), t.width_m / 2.0, style.tape_gray);
    for (const auto& b : t.baffles)
      paint_track_pieces(paint, t, {{b.from_m, b.to_m}}, b.width_m / 2.0, style.board_gray);
  }
}

cv::Matx33d FloorTexture::world_to_texel() const {
  const double k = 1.0 / style_.m_per_px, m = style_.surround_m;
  // Column = (x + surround) / res - 1/2; row = (size_y + surround - y) / res - 1/2 (north up, texel
  // centres at integers).
  return {k, 0, m * k - 0.5, 0, -k, (size_y_m_ + m) * k - 0.5, 0, 0, 1};
}

int FloorTexture::gray_at(Vec2 w) const {
  const cv::Vec3d t = world_to_texel() * cv::Vec3d(w.x, w.y, 1.0);
  const int c = static_cast<int>(std::lround(t[0])), r = static_cast<int>(std::lround(t[1]));
  if (c < 0 || r < 0 || c >= image_.cols || r >= image_.rows) return style_.background_gray;
  return image_.at<std::uint8_t>(r, c);
}

}  // namespace s2d
