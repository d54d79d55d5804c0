#include "console/model/trial_video.hpp"

#include <fmt/format.h>

#include "console/model/rendered_video.hpp"
#include "console/model/video_file.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {

std::unique_ptr<VideoSource> open_trial_video(const std::string& db_path, std::int64_t trial_id) {
  std::optional<db::VideoAttachment> file;
  db::TrialOrigin origin = db::TrialOrigin::hardware;
  std::int64_t truth_rows = 0;
  {
    auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_only);
    const auto info = store.trial(trial_id);
    origin = info.origin;
    truth_rows = info.rows.truth;
    file = store.current_video(trial_id);
  }
  if (file) {
    try {
      return open_video_file(file->resolved_path, file->offset_s);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: trial {}: attached video: {}", db_path, trial_id, e.what()));
    }
  }
  // A trial recorded over DDS from `s2d-sim` carries the simulator's ground truth whatever origin its
  // recorder gave it: whatever has truth can be rendered.
  if (origin == db::TrialOrigin::simulation || truth_rows > 0) return open_rendered_video(db_path, trial_id);
  throw ConfigError(fmt::format("{}: trial {} is a hardware trial with no video attached (`s2d db attach-video "
                                "--db {} --trial {} FILE --offset S`)",
                                db_path, trial_id, db_path, trial_id));
}

}  // namespace s2d::console
