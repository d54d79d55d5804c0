// `s2d db attach-video --db F --trial ID FILE --offset S`: a hardware trial's camera recording for the
// blind coder. The file must open in OpenCV and have frames; the store keeps the path as given and
// resolved, the offset (trial time = video time + offset) and what OpenCV read (frames, fps), as a new
// revision if the trial had a video already. Registers under the `db` group that cmd_db.cpp creates.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "console/cli/cli_util.hpp"
#include "console/cli/command_registry.hpp"
#include "console/model/video_file.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::cli {
namespace {

struct AttachArgs {
  std::string db, file, offset;
  std::int64_t trial = 0;
};

void attach(const AttachArgs& a) {
  // Parsed here rather than by CLI11, so that "nan" and "inf" are refused by name.
  double offset_s = 0;
  try {
    std::size_t used = 0;
    offset_s = std::stod(a.offset, &used);
    if (used != a.offset.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    throw UsageError(fmt::format("--offset '{}' is not a time in seconds", a.offset));
  }
  if (!std::isfinite(offset_s) || std::abs(offset_s) >= 1e12)
    throw UsageError(fmt::format("--offset {} is not a finite time in seconds", a.offset));
  require_readable_file("FILE", a.file);
  auto store = db::TrialStore::open(a.db, db::TrialStore::Access::read_write);
  store.trial(a.trial);  // names the store and the id if there is no such trial
  const console::VideoFileInfo info = console::probe_video_file(a.file);
  db::VideoAttachment v;
  v.trial_id = a.trial;
  v.path = a.file;
  v.resolved_path = std::filesystem::canonical(a.file).string();
  v.offset_s = offset_s;
  v.n_frames = info.n_frames;
  v.fps = info.fps;
  v = store.attach_video(v);
  std::printf("trial %lld: video %s (%lld frames, %g fps, %dx%d, offset %g s: trial time = video time + offset), "
              "revision %d\n",
              static_cast<long long>(v.trial_id), v.resolved_path.c_str(), static_cast<long long>(v.n_frames), v.fps,
              info.width, info.height, v.offset_s, v.revision);
}

void setup(CLI::App& app, CommandResult&) {
  CLI::App* dbc = app.get_subcommand("db");  // created by cmd_db.cpp, which registers first
  auto args = std::make_shared<AttachArgs>();
  auto* cmd = dbc->add_subcommand("attach-video",
                                  "attach a video file to a trial for blind coding (a new revision if it has one)");
  cmd->add_option("--db", args->db, "trial store file (SQLite)")->required();
  cmd->add_option("--trial", args->trial, "trial id (see `s2d db list`)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("FILE", args->file, "the video file (any container and codec OpenCV reads)")->required();
  cmd->add_option("--offset", args->offset,
                  "trial time of the video's first frame, s (trial time = video time + offset)")
      ->required();
  cmd->callback([args] { attach(*args); });
}

CommandRegistration reg(41, setup);

}  // namespace
}  // namespace s2d::cli
