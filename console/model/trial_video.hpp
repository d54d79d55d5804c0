// Which video a trial is watched through: the file attached to it (`s2d db attach-video`, latest
// revision) if it has one, else, for a simulated trial, the views rendered from its ground truth.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "console/model/video_source.hpp"

namespace s2d::console {

// Throws ConfigError naming the store, the trial and the reason when there is no video to show (a
// hardware trial with no file attached, an attached file that is gone or unreadable).
std::unique_ptr<VideoSource> open_trial_video(const std::string& db_path, std::int64_t trial_id);

}  // namespace s2d::console
