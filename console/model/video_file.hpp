// A hardware trial's video file as a VideoSource (OpenCV VideoCapture). Time convention, the one the
// store keeps with the attachment: trial time = video time + offset_s, where video time of frame k is
// k / fps. So the file's first frame shows trial time offset_s, and a camera started 2 s before the
// trial has offset_s = -2.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "console/model/video_source.hpp"

namespace s2d::console {

// What OpenCV reads of a file: it must open and yield its first and its last frame.
struct VideoFileInfo {
  std::int64_t n_frames = 0;  // frames in the file
  double fps = 0;             // frames per second
  int width = 0, height = 0;  // px
};

// Opens the file and reads its first and last frames; throws ConfigError naming the file and what is
// wrong (cannot open, no frames, no frame rate).
VideoFileInfo probe_video_file(const std::string& path);

// The file played in trial time: frame_at(t) is frame floor((t - offset_s) * fps), clamped to the
// file's frames (zero-order hold). Throws ConfigError as probe_video_file does, or for an offset
// that is not finite.
std::unique_ptr<VideoSource> open_video_file(const std::string& path, double offset_s);

}  // namespace s2d::console
