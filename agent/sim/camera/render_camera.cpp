#include "agent/sim/camera/render_camera.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>  // Matx::inv
#include <stdexcept>
#include <vector>

namespace s2d {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double unit_uniform(std::uint64_t& state) {
  return (splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

// Standard-normal noise, quantised to int8 in units of 1/kNoiseScale sigma and clipped at +-5 sigma.
// Generated once with our own PRNG and Box-Muller so it is the same on every platform and build.
constexpr int kNoiseSize = 1024;  // square tile; a power of two so offsets wrap with a mask
constexpr float kNoiseScale = 25.0f;

const std::vector<std::int8_t>& noise_tile() {
  static const std::vector<std::int8_t> tile = [] {
    std::vector<std::int8_t> t(static_cast<std::size_t>(kNoiseSize) * kNoiseSize);
    std::uint64_t state = 0x5EED0F5C0FFEEull;
    for (std::size_t i = 0; i < t.size(); i += 2) {
      const double u1 = std::max(unit_uniform(state), 1e-300), u2 = unit_uniform(state);
      const double r = std::sqrt(-2.0 * std::log(u1));
      const double n[2] = {r * std::cos(2.0 * kPi * u2), r * std::sin(2.0 * kPi * u2)};
      for (int k = 0; k < 2; ++k)
        t[i + k] = static_cast<std::int8_t>(std::clamp(std::lround(n[k] * kNoiseScale), -125L, 125L));
    }
    return t;
  }();
  return tile;
}

// What the frame seed decides: the exposure gain and where in the noise tile this frame reads.
struct FrameDraw {
  double gain;
  int noise_col;
  int noise_row;
};

FrameDraw draw_frame(const CameraModel& m, std::uint64_t frame_seed) {
  std::uint64_t state = frame_seed ^ 0xCA3E7A5EEDull;
  FrameDraw d{};
  d.gain = 1.0 + m.exposure_jitter * (2.0 * unit_uniform(state) - 1.0);
  const std::uint64_t z = splitmix64(state);
  d.noise_col = static_cast<int>(z & (kNoiseSize - 1));
  d.noise_row = static_cast<int>((z >> 20) & (kNoiseSize - 1));
  return d;
}

constexpr int kMaxWidth = 4096;  // parse_camera_model's limit; sizes the per-row scratch on the stack
constexpr int kSpan = 16;        // pixels between exact perspective divisions (see render_row)

// Everything one frame needs, computed once; rows are then independent of each other.
class FrameRenderer {
 public:
  FrameRenderer(const CameraModel& m, const FloorTexture& tex, const BodyPose& pose, std::uint64_t seed)
      : m_(m), tex_(tex), draw_(draw_frame(m, seed)), noise_(noise_tile()) {
    const CameraPose cam = camera_pose(m, pose);
    // A camera at or below the floor sees nothing but background: map every pixel behind it (w < 0).
    map_ = cam.center_world_m[2] > 1e-6 ? tex.world_to_texel() * floor_homography(m, pose).inv()
                                        : cv::Matx33d{0, 0, 0, 0, 0, 0, 0, 0, -1};
  }

  // Image row v into `out` (width_px bytes).
  //
  // Geometry: the inverse map takes pixel (u, v) to homogeneous texel coordinates (x, y, w); w > 0
  // exactly when the pixel's ray meets the floor in front of the camera (the homography's other sheet is
  // the floor behind it), so the sky and the horizon come out as background without a separate mask.
  // The perspective division is exact every kSpan pixels and linear in between: over 16 pixels the
  // error is far below a texel, and the division was the loop's largest cost.
  // Sampling is bilinear: in the lower half the texture is magnified (1-2.5 mm per pixel against 2 mm
  // texels) and nearest-neighbour makes the tape edges step visibly.
  void render_row(int v, std::uint8_t* out) const {
    const cv::Mat& img = tex_.image();
    const std::uint8_t* texels = img.data;
    const std::size_t stride = img.step;
    const float max_x = static_cast<float>(img.cols - 1), max_y = static_cast<float>(img.rows - 1);
    const float bg = static_cast<float>(tex_.style().background_gray);
    const int width = m_.width_px;
    const double x0 = map_(0, 1) * v + map_(0, 2), y0 = map_(1, 1) * v + map_(1, 2),
                 w0 = map_(2, 1) * v + map_(2, 2);
    std::array<float, kMaxWidth> radiance;
    for (int ua = 0; ua < width; ua += kSpan) {
      const int ub = std::min(width, ua + kSpan);
      double xa, ya, xb, yb;
      const bool a_ok = texel_at(ua, x0, y0, w0, xa, ya), b_ok = texel_at(ub, x0, y0, w0, xb, yb);
      if (!a_ok || !b_ok) {
        // A span crossing the horizon: exact per pixel (rare, one span per row at most).
        for (int u = ua; u < ub; ++u) {
          double x, y;
          radiance[u] = texel_at(u, x0, y0, w0, x, y) ? sample(texels, stride, max_x, max_y, bg,
                                                               static_cast<float>(x), static_cast<float>(y))
                                                      : bg;
        }
        continue;
      }
      const float sx = static_cast<float>((xb - xa) / (ub - ua)),
                  sy = static_cast<float>((yb - ya) / (ub - ua));
      const float fxa = static_cast<float>(xa), fya = static_cast<float>(ya);
      for (int u = ua; u < ub; ++u) {
        const float k = static_cast<float>(u - ua);
        radiance[u] = sample(texels, stride, max_x, max_y, bg, fxa + k * sx, fya + k * sy);
      }
    }
    shade_row(v, radiance.data(), out);
  }

 private:
  // Texel coordinates of pixel (u, v); false if the pixel looks at or above the horizon.
  bool texel_at(int u, double x0, double y0, double w0, double& x, double& y) const {
    const double w = w0 + map_(2, 0) * u;
    if (w <= 1e-12) return false;
    x = (x0 + map_(0, 0) * u) / w;
    y = (y0 + map_(1, 0) * u) / w;
    return true;
  }

  static float sample(const std::uint8_t* texels, std::size_t stride, float max_x, float max_y, float bg,
                      float x, float y) {
    if (!(x >= 0.0f && y >= 0.0f && x < max_x && y < max_y)) return bg;  // off the floor
    const int ix = static_cast<int>(x), iy = static_cast<int>(y);
    const float fx = x - ix, fy = y - iy;
    const std::uint8_t* t = texels + iy * stride + ix;
    const float top = t[0] + fx * (t[1] - t[0]);
    const float bottom = t[stride] + fx * (t[stride + 1] - t[stride]);
    return top + fy * (bottom - top);
  }

  // Exposure gain and vignetting (1 - k r^2, a cheap stand-in for the cos^4 falloff), then additive
  // noise read from the tile at this frame's offset; rounded and saturated to 8 bits.
  void shade_row(int v, const float* radiance, std::uint8_t* out) const {
    const float cx = static_cast<float>(m_.cx_px()), cy = static_cast<float>(m_.cy_px());
    const float k = static_cast<float>(m_.vignetting) / (cx * cx + cy * cy);
    const float gain = static_cast<float>(draw_.gain);
    const float dy = static_cast<float>(v) - cy;
    const float a = gain * (1.0f - k * dy * dy), b = gain * k;
    const float sigma = static_cast<float>(m_.noise_sigma_gray) / kNoiseScale;
    const std::int8_t* nrow =
        noise_.data() + static_cast<std::size_t>((draw_.noise_row + v) & (kNoiseSize - 1)) * kNoiseSize;
    const int width = m_.width_px;
    // The noise row wraps at most a few times per image row: contiguous chunks keep the loop simple.
    int u = 0;
    while (u < width) {
      const int col = (draw_.noise_col + u) & (kNoiseSize - 1);
      const int n = std::min(width - u, kNoiseSize - col);
      const std::int8_t* nz = nrow + col;
      for (int i = 0; i < n; ++i) {
        const float dx = static_cast<float>(u + i) - cx;
        float val = radiance[u + i] * (a - b * dx * dx) + sigma * nz[i] + 0.5f;
        val = val < 0.0f ? 0.0f : (val > 255.0f ? 255.0f : val);
        out[u + i] = static_cast<std::uint8_t>(static_cast<int>(val));
      }
      u += n;
    }
  }

  const CameraModel& m_;
  const FloorTexture& tex_;
  FrameDraw draw_;
  const std::vector<std::int8_t>& noise_;
  cv::Matx33d map_;  // image pixel -> texel, homogeneous
};

void prepare(const CameraModel& m, cv::Mat& out) {
  if (m.width_px > kMaxWidth)
    throw std::invalid_argument(fmt::format("render_camera: width {} > {}", m.width_px, kMaxWidth));
  if (out.rows != m.height_px || out.cols != m.width_px || out.type() != CV_8UC1)
    out.create(m.height_px, m.width_px, CV_8UC1);
}

}  // namespace

double exposure_gain(const CameraModel& model, std::uint64_t frame_seed) {
  return draw_frame(model, frame_seed).gain;
}

void render_camera(const CameraModel& m, const FloorTexture& tex, const BodyPose& pose,
                   std::uint64_t frame_seed, cv::Mat& out, int row_begin, int row_end) {
  if (row_begin < 0 || row_end > m.height_px || row_begin >= row_end)
    throw std::invalid_argument(fmt::format(
        "render_camera: row range [{}, {}) is not inside the {}-row image", row_begin, row_end, m.height_px));
  prepare(m, out);
  const FrameRenderer frame(m, tex, pose, frame_seed);
  for (int v = row_begin; v < row_end; ++v) frame.render_row(v, out.ptr<std::uint8_t>(v));
}

void render_camera_rows(const CameraModel& m, const FloorTexture& tex, const BodyPose& pose,
                        std::uint64_t frame_seed, cv::Mat& out, std::span<const int> rows) {
  for (const int v : rows)
    if (v < 0 || v >= m.height_px)
      throw std::invalid_argument(
          fmt::format("render_camera_rows: row {} is not inside the {}-row image", v, m.height_px));
  prepare(m, out);
  const FrameRenderer frame(m, tex, pose, frame_seed);
  for (const int v : rows) frame.render_row(v, out.ptr<std::uint8_t>(v));
}

}  // namespace s2d
