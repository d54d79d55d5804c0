// What a coder watches: frames in trial time, whatever made them. A hardware trial's video file
// (OpenCV, shifted by the offset attached with it) and a simulated trial's side and top views
// rendered from the recorded ground truth both implement it, so the blind view does not care which.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace s2d::console {

struct VideoFrame {
  double t_s = 0;                  // trial time this frame shows, s (agent's trial clock)
  int width = 0, height = 0;       // px
  std::vector<std::uint8_t> rgba;  // RGBA8, row-major, width * height * 4 bytes
};

class VideoSource {
 public:
  virtual ~VideoSource() = default;
  virtual double t_begin_s() const = 0;   // first trial time with a frame, s
  virtual double t_end_s() const = 0;     // last trial time with a frame, s
  virtual double frame_period_s() const = 0;  // one step (pause/step), s
  // The frame shown at trial time t (zero-order hold: the last frame at or before t, clamped to
  // [t_begin_s, t_end_s]). Throws ConfigError with the file or trial when it cannot be read.
  virtual VideoFrame frame_at(double t_s) = 0;
  // What it is, for the status line, never shown to a blind coder: e.g. "video file X" or "rendered".
  virtual std::string describe() const = 0;
};

}  // namespace s2d::console
