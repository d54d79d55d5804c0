// A simulated trial's video: side and top views of the robot on the course, rendered from the
// trial's recorded ground truth (body pose and where each foot stands), in trial time.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "console/model/video_source.hpp"

namespace s2d::console {

// Throws ConfigError naming the store and trial if the trial has no ground truth to render.
std::unique_ptr<VideoSource> open_rendered_video(const std::string& db_path, std::int64_t trial_id);

}  // namespace s2d::console
