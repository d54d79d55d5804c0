// The OpenGL side shared by the window and the headless renderer: ImGui's OpenGL3 backend, the ROI
// texture, reading pixels back. Only the .cpp files include GL.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "console/app/ui.hpp"

namespace s2d::console {

// An RGBA8 image read back from the framebuffer, top row first.
struct Pixels {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  const std::uint8_t* at(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};
// Writes a PNG (OpenCV); throws ConfigError naming the path if it cannot.
void write_png(const Pixels& p, const std::string& path);

// Uploads decoded ROI images into one GL texture (re-uploaded when the frame changes).
class RoiTexture {
 public:
  ~RoiTexture();
  void* get(const RoiImage& img);
  // Any RGBA8 image; `index` must change whenever its pixels do (the blind coder's video frame).
  void* get_rgba(std::size_t index, int width, int height, const std::uint8_t* rgba);
 private:
  unsigned tex_ = 0;
  std::size_t index_ = static_cast<std::size_t>(-1);
  const void* source_ = nullptr;
};

// Reads the bound framebuffer's pixels (w x h) into top-first rows.
Pixels read_pixels(int width, int height);

// Headless: an EGL surfaceless desktop-GL 3.3 core context with an FBO of the given size and an
// ImGui context with the OpenGL3 backend; no display needed. Throws std::runtime_error on failure.
class HeadlessRenderer {
 public:
  HeadlessRenderer(int width, int height);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // One frame of draw_frame(s) into the FBO; dt_s is the frame's ImGui delta time.
  void frame(AppState& s, double dt_s = 1.0 / 60.0);
  // One frame of any UI (the blind coder's, `s2d figures`' figures), drawn by `draw` between NewFrame and Render.
  void frame_with(const std::function<void()>& draw, double dt_s = 1.0 / 60.0);
  // The renderer's image texture, for a frame drawn by frame_with (see RoiTexture::get_rgba).
  void* texture_rgba(std::size_t index, int width, int height, const std::uint8_t* rgba) {
    return roi_->get_rgba(index, width, height, rgba);
  }
  // Where the last frame's time went, ms: building it (panels, decimation, ImGui) and submitting
  // it to GL (the rasterizer runs on its own threads and may still be drawing when this returns).
  double last_build_ms() const { return build_ms_; }
  double last_submit_ms() const { return submit_ms_; }
  std::size_t last_vertices() const { return vertices_; }
  Pixels pixels() const;
  void finish() const;  // glFinish: the frame is drawn
  int width() const { return w_; }
  int height() const { return h_; }

  struct Egl;

 private:
  int w_, h_;
  double build_ms_ = 0, submit_ms_ = 0;
  std::size_t vertices_ = 0;
  std::unique_ptr<Egl> egl_;
  std::unique_ptr<RoiTexture> roi_;
  std::unique_ptr<RoiTexture> video_;
  UiServices services_;
};

}  // namespace s2d::console
