// Cost of one camera frame in the lockstep simulation: the full 640x480 image, the line follower's
// lower-half ROI only, and only the rows the line pipeline samples. Run single-threaded (the renderer
// uses no threads). Poses move along the tape so every frame is a new view.
#include <benchmark/benchmark.h>

#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/sim/camera/render_camera.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

BodyPose moving_pose(std::int64_t i) {
  BodyPose p = testing::pose_on_tape(0.5 + 0.001 * static_cast<double>(i % 1500), 0.01, 0.02);
  p.roll_rad = 0.02;  // a little gait roll: the general (tilted-horizon) case
  p.pitch_rad = -0.01;
  return p;
}

void BM_RenderFull(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  const FloorTexture& tex = testing::e2e_texture();
  cv::Mat img;
  std::int64_t i = 0;
  for (auto _ : state) {
    render_camera(m, tex, moving_pose(i), static_cast<std::uint64_t>(i), img);
    benchmark::DoNotOptimize(img.data);
    ++i;
  }
}
BENCHMARK(BM_RenderFull)->Unit(benchmark::kMicrosecond);

void BM_RenderLowerHalfRoi(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  const FloorTexture& tex = testing::e2e_texture();
  const auto [first, last] = line_roi_rows(m.height_px, LinePipelineParams{});
  cv::Mat img;
  std::int64_t i = 0;
  for (auto _ : state) {
    render_camera(m, tex, moving_pose(i), static_cast<std::uint64_t>(i), img, first, last);
    benchmark::DoNotOptimize(img.data);
    ++i;
  }
}
BENCHMARK(BM_RenderLowerHalfRoi)->Unit(benchmark::kMicrosecond);

void BM_RenderSampledRows(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  const FloorTexture& tex = testing::e2e_texture();
  std::vector<int> rows;
  line_sample_rows(m.height_px, LinePipelineParams{}, rows);
  cv::Mat img;
  std::int64_t i = 0;
  for (auto _ : state) {
    render_camera_rows(m, tex, moving_pose(i), static_cast<std::uint64_t>(i), img, rows);
    benchmark::DoNotOptimize(img.data);
    ++i;
  }
}
BENCHMARK(BM_RenderSampledRows)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace s2d
