// A simulated trial's video: the side and top views rendered from its recorded ground truth
// (console/model/truth_render.hpp), one frame per truth sample, held until the next (zero-order hold).
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "console/model/video_source.hpp"

namespace s2d::console {

// Opens the store read-only and reads the trial's ground truth and course. Throws ConfigError naming
// the store and the trial when it has no ground truth (a hardware trial, or one recorded without it).
std::unique_ptr<VideoSource> open_rendered_video(const std::string& db_path, std::int64_t trial_id);

}  // namespace s2d::console
