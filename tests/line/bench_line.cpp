// Cost of the line pipeline per camera frame: detect_line on a rendered 640x480 frame, and the whole
// lockstep camera step (render the ROI, or only the sampled rows, then detect).
#include <benchmark/benchmark.h>

#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/sim/camera/render_camera.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

BodyPose moving_pose(std::int64_t i) {
  BodyPose p = testing::pose_on_tape(0.5 + 0.001 * static_cast<double>(i % 1500), 0.01, 0.02);
  p.roll_rad = 0.02;
  p.pitch_rad = -0.01;
  return p;
}

void BM_DetectLine(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  cv::Mat img;
  render_camera(m, testing::e2e_texture(), moving_pose(0), 1, img);
  const LinePipelineParams lp;
  LineWorkspace ws;
  for (auto _ : state) benchmark::DoNotOptimize(detect_line(img, lp, ws));
}
BENCHMARK(BM_DetectLine)->Unit(benchmark::kMicrosecond);

void BM_RenderRoiAndDetect(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  const LinePipelineParams lp;
  const auto [first, last] = line_roi_rows(m.height_px, lp);
  LineWorkspace ws;
  cv::Mat img;
  std::int64_t i = 0;
  for (auto _ : state) {
    render_camera(m, testing::e2e_texture(), moving_pose(i), static_cast<std::uint64_t>(i), img, first, last);
    benchmark::DoNotOptimize(detect_line(img, lp, ws));
    ++i;
  }
}
BENCHMARK(BM_RenderRoiAndDetect)->Unit(benchmark::kMicrosecond);

void BM_RenderSampledRowsAndDetect(benchmark::State& state) {
  const CameraModel m = testing::default_camera();
  const LinePipelineParams lp;
  std::vector<int> rows;
  line_sample_rows(m.height_px, lp, rows);
  LineWorkspace ws;
  cv::Mat img;
  std::int64_t i = 0;
  for (auto _ : state) {
    render_camera_rows(m, testing::e2e_texture(), moving_pose(i), static_cast<std::uint64_t>(i), img, rows);
    benchmark::DoNotOptimize(detect_line(img, lp, ws));
    ++i;
  }
}
BENCHMARK(BM_RenderSampledRowsAndDetect)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace s2d
