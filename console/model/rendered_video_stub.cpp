// Placeholder for builds without the ground-truth renderer: the blind view then says that a simulated
// trial without an attached file has no video. The renderer's own rendered_video.cpp replaces this file.
#include "console/model/rendered_video.hpp"

#include "shared/core/error.hpp"

namespace s2d::console {

std::unique_ptr<VideoSource> open_rendered_video(const std::string&, std::int64_t) {
  throw ConfigError("no rendered video in this build");
}

}  // namespace s2d::console
