// Renders what the camera sees of the floor: the floor texture warped through the floor-to-image
// homography, the sky and everything off the floor as a dark background, then the camera's per-frame
// exposure gain, vignetting and sensor noise. Deterministic: the same pose and frame_seed give the same
// image, bit for bit; noise comes from a fixed pre-generated tile sampled at a seed-derived offset.
#pragma once
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <span>

#include "agent/sim/camera/camera_geometry.hpp"
#include "agent/sim/camera/camera_model.hpp"
#include "agent/sim/camera/floor_texture.hpp"

namespace s2d {

// Writes rows [row_begin, row_end) of `out` (created as height_px x width_px CV_8UC1 if it is not
// already); other rows are left untouched, so the lockstep simulation can render only the line
// follower's region of interest. Rows rendered alone equal the same rows of a full render.
// Throws std::invalid_argument on an empty or out-of-range row range.
void render_camera(const CameraModel& model, const FloorTexture& texture, const BodyPose& pose,
                   std::uint64_t frame_seed, cv::Mat& out, int row_begin, int row_end);

// The whole frame.
inline void render_camera(const CameraModel& model, const FloorTexture& texture, const BodyPose& pose,
                          std::uint64_t frame_seed, cv::Mat& out) {
  render_camera(model, texture, pose, frame_seed, out, 0, model.height_px);
}

// Only the listed rows (any order; the line follower's sampled rows, see s2d::line_sample_rows): the
// cheapest frame for the lockstep simulation when the consumer reads nothing else. Each listed row
// equals the same row of a full render.
void render_camera_rows(const CameraModel& model, const FloorTexture& texture, const BodyPose& pose,
                        std::uint64_t frame_seed, cv::Mat& out, std::span<const int> rows);

// The per-frame exposure gain the renderer applies for `frame_seed` (in [1 - jitter, 1 + jitter]).
double exposure_gain(const CameraModel& model, std::uint64_t frame_seed);

}  // namespace s2d
