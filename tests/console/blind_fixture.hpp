// Test support for blind coding: real video files written by OpenCV (MJPG in AVI, which OpenCV's
// own writer makes without FFmpeg), each frame showing its index as a bright bar at a known column,
// and a real store of trials with distinct, unusual conditions, so that a test can search the blind
// view for every one of them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace s2d::console::test {

// Frame k of a test video: kVideoW x kVideoH, dark, with a bright bar kBarW px wide at column bar_x(k).
inline constexpr int kVideoW = 160, kVideoH = 96, kBarW = 6;
inline constexpr int kVideoFrames = 20;
inline int bar_x(int k) { return 4 + 7 * k; }

// Writes `frames` frames at `fps`; throws std::runtime_error if OpenCV cannot write the file.
void write_bar_video(const std::string& path, int frames, double fps);
// The frame index whose bar is in this RGBA image (the brightest kBarW-wide band), or -1.
int read_bar_index(const std::vector<std::uint8_t>& rgba, int width, int height);

// One trial of the blind-coding store and the conditions it was recorded with.
struct BlindTrial {
  std::int64_t id = 0;
  std::string kind;
  std::string cadence;
  double rate_hz = 0;
  double margin_deg = 0;
  std::int64_t seed = 0;
  bool has_video = false;
};

// A store with a placeholder trial that pushes the ids to 700000+, then `n` trials in campaign
// "dose_cell_study" (stair and corridor, cadences, rates, margins and seeds all distinct), each
// with a video attached except the last (a simulated trial with no file), an operator label and
// another blind coder's label on the first. Returns the campaign's trials.
std::vector<BlindTrial> make_blind_store(const std::string& db_path, const std::string& video_dir, int n);

}  // namespace s2d::console::test
