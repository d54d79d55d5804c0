// OpenCV's VideoCapture behind VideoSource: seek by frame index, decode, hold the last decoded frame
// so that a paused view or a step within one frame's time costs nothing.
#include "console/model/video_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

// Times a hair below a frame boundary (t computed as offset + k / fps) must still land on frame k.
constexpr double kBoundaryTolerance = 1e-6;

cv::VideoCapture open_capture(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(fmt::format("video {}: no such file", path));
  cv::VideoCapture cap;
  try {
    // FFmpeg reads every common container; letting OpenCV try each backend in turn on a file that is
    // no video fills stderr with GStreamer's and the image-sequence reader's complaints.
    cap.open(path, cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY);
  } catch (const cv::Exception& e) {
    throw ConfigError(fmt::format("video {}: OpenCV cannot open it: {}", path, e.what()));
  }
  if (!cap.isOpened()) throw ConfigError(fmt::format("video {}: OpenCV cannot open it as a video", path));
  return cap;
}

bool read_frame(cv::VideoCapture& cap, std::int64_t k, cv::Mat& out) {
  if (!cap.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(k))) return false;
  return cap.read(out) && !out.empty();
}

class VideoFileSource final : public VideoSource {
 public:
  VideoFileSource(std::string path, double offset_s, VideoFileInfo info)
      : path_(std::move(path)), offset_s_(offset_s), info_(info), cap_(open_capture(path_)) {}

  double t_begin_s() const override { return offset_s_; }
  double t_end_s() const override { return offset_s_ + static_cast<double>(info_.n_frames - 1) / info_.fps; }
  double frame_period_s() const override { return 1.0 / info_.fps; }

  VideoFrame frame_at(double t_s) override {
    const double k_real = std::floor((t_s - offset_s_) * info_.fps + kBoundaryTolerance);
    const std::int64_t k = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::isfinite(k_real) ? k_real : 0), 0,
                                                    info_.n_frames - 1);
    if (k != held_) {
      cv::Mat bgr;
      // The next frame needs no seek: reading on is exact in every container, seeking may not be.
      const bool ok = k == held_ + 1 ? (cap_.read(bgr) && !bgr.empty()) : read_frame(cap_, k, bgr);
      if (!ok) throw ConfigError(fmt::format("video {}: cannot read frame {} of {}", path_, k, info_.n_frames));
      cv::cvtColor(bgr, rgba_, bgr.channels() == 1 ? cv::COLOR_GRAY2RGBA : cv::COLOR_BGR2RGBA);
      held_ = k;
    }
    VideoFrame f;
    f.t_s = offset_s_ + static_cast<double>(k) / info_.fps;
    f.width = rgba_.cols;
    f.height = rgba_.rows;
    f.rgba.assign(rgba_.data, rgba_.data + rgba_.total() * 4);
    return f;
  }

  std::string describe() const override { return fmt::format("video file {} (offset {} s)", path_, offset_s_); }

 private:
  std::string path_;
  double offset_s_;
  VideoFileInfo info_;
  cv::VideoCapture cap_;
  std::int64_t held_ = -1;  // the frame in rgba_
  cv::Mat rgba_;
};

}  // namespace

VideoFileInfo probe_video_file(const std::string& path) {
  cv::VideoCapture cap = open_capture(path);
  VideoFileInfo info;
  info.fps = cap.get(cv::CAP_PROP_FPS);
  if (!std::isfinite(info.fps) || info.fps <= 0)
    throw ConfigError(fmt::format("video {}: no frame rate (OpenCV reads {} fps)", path, info.fps));
  cv::Mat first;
  if (!cap.read(first) || first.empty()) throw ConfigError(fmt::format("video {}: has no frames", path));
  info.width = first.cols;
  info.height = first.rows;
  // The container's count can be an estimate: believe it only if its last frame reads, else count.
  const double declared = cap.get(cv::CAP_PROP_FRAME_COUNT);
  cv::Mat last;
  if (declared >= 1 && read_frame(cap, static_cast<std::int64_t>(declared) - 1, last)) {
    info.n_frames = static_cast<std::int64_t>(declared);
    if (cap.grab()) info.n_frames = -1;  // more frames than declared: count them
  }
  if (info.n_frames <= 0) {
    cv::VideoCapture counter = open_capture(path);
    info.n_frames = 0;
    while (counter.grab()) ++info.n_frames;
  }
  if (info.n_frames <= 0) throw ConfigError(fmt::format("video {}: has no frames", path));
  return info;
}

std::unique_ptr<VideoSource> open_video_file(const std::string& path, double offset_s) {
  if (!std::isfinite(offset_s)) throw ConfigError(fmt::format("video {}: offset {} s is not finite", path, offset_s));
  return std::make_unique<VideoFileSource>(path, offset_s, probe_video_file(path));
}

}  // namespace s2d::console
