// TrialStore's video attachments: a trial's camera recording for the blind coder, append-only with
// revisions (attaching again keeps the old row), like labels.
#include <fmt/format.h>

#include <cmath>

#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

const char* kVideoColumns =
    "id, trial_id, revision, path, resolved_path, offset_s, n_frames, fps, attached_utc_ns";

VideoAttachment video_from_row(const sql::Statement& st) {
  VideoAttachment v;
  v.id = st.integer(0);
  v.trial_id = st.integer(1);
  v.revision = static_cast<int>(st.integer(2));
  v.path = st.text(3);
  v.resolved_path = st.text(4);
  v.offset_s = st.real(5);
  v.n_frames = st.integer(6);
  v.fps = st.real(7);
  v.attached_utc_ns = st.integer(8);
  return v;
}

}  // namespace

VideoAttachment TrialStore::attach_video(const VideoAttachment& video) {
  impl_->require_writable("attach a video");
  impl_->require_trial(video.trial_id);
  if (video.path.empty()) throw ConfigError("video path is empty");
  if (video.resolved_path.empty() || video.resolved_path.front() != '/')
    throw ConfigError(fmt::format("video resolved path '{}' is not absolute", video.resolved_path));
  if (!std::isfinite(video.offset_s) || std::abs(video.offset_s) >= 1e12)
    throw ConfigError(fmt::format("video offset {} s is not a finite time", video.offset_s));
  if (video.n_frames <= 0) throw ConfigError(fmt::format("video {}: frame count {} is not > 0", video.path, video.n_frames));
  if (!std::isfinite(video.fps) || video.fps <= 0 || video.fps >= 1e6)
    throw ConfigError(fmt::format("video {}: frame rate {} fps is not > 0", video.path, video.fps));
  const auto& c = impl_->conn;
  sql::Transaction tx(c);
  sql::Statement rev(c, "SELECT coalesce(max(revision), 0) + 1 FROM videos WHERE trial_id = ?");
  rev.bind(1, video.trial_id);
  rev.step();
  VideoAttachment v = video;
  v.revision = static_cast<int>(rev.integer(0));
  v.attached_utc_ns = now_utc_ns();
  sql::Statement ins(c,
                     "INSERT INTO videos (trial_id, revision, path, resolved_path, offset_s, n_frames, fps, "
                     "attached_utc_ns) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, v.trial_id).bind(2, v.revision).bind(3, v.path).bind(4, v.resolved_path).bind(5, v.offset_s);
  ins.bind(6, v.n_frames).bind(7, v.fps).bind(8, v.attached_utc_ns).run();
  v.id = sqlite3_last_insert_rowid(c.get());
  tx.commit();
  return v;
}

std::vector<VideoAttachment> TrialStore::videos(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn,
                    fmt::format("SELECT {} FROM videos WHERE trial_id = ? ORDER BY revision", kVideoColumns));
  st.bind(1, trial_id);
  std::vector<VideoAttachment> out;
  while (st.step()) out.push_back(video_from_row(st));
  return out;
}

std::optional<VideoAttachment> TrialStore::current_video(std::int64_t trial_id) const {
  sql::Statement st(impl_->conn, fmt::format("SELECT {} FROM videos WHERE trial_id = ? ORDER BY revision DESC "
                                             "LIMIT 1",
                                             kVideoColumns));
  st.bind(1, trial_id);
  if (!st.step()) return std::nullopt;
  return video_from_row(st);
}

}  // namespace s2d::db
