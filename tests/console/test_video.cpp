// Video files: OpenCV writes a real MJPG/AVI whose frames show their index; the file source must
// return frame floor((t - offset) * fps) at trial time t (zero-order hold, clamped), and
// `s2d db attach-video` must store it as revisions and refuse bad input by name.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "blind_fixture.hpp"
#include "console/model/trial_video.hpp"
#include "console/model/video_file.hpp"
#include "console_fixture.hpp"
#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

using ::testing::HasSubstr;

struct CliRun {
  int code = 0;
  std::string out, err;
};

CliRun s2d(const std::string& args, const std::string& dir) {
  const std::string err_file = dir + "/stderr.txt";
  std::FILE* p = popen((std::string(S2D_CLI) + " " + args + " 2>" + err_file).c_str(), "r");
  CliRun r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::int64_t record_trial(const std::string& db, db::TrialOrigin origin) {
  db::TrialSpec spec;
  spec.kind = "stair";
  spec.origin = origin;
  spec.software_version = "test";
  spec.course_name = "paper";
  db::Recorder r(db, spec);
  TelemetrySample s;
  r.record(s);
  r.finish();
  return r.trial_id();
}

int bar_at(VideoSource& v, double t_s) {
  const VideoFrame f = v.frame_at(t_s);
  return test::read_bar_index(f.rgba, f.width, f.height);
}

TEST(VideoFile, FrameAtTrialTimeWithOffset) {
  test::ScratchDir dir;
  const std::string file = dir.file("bars.avi");
  test::write_bar_video(file, test::kVideoFrames, 25.0);
  const VideoFileInfo info = probe_video_file(file);
  EXPECT_EQ(info.n_frames, test::kVideoFrames);
  EXPECT_DOUBLE_EQ(info.fps, 25.0);
  EXPECT_EQ(info.width, test::kVideoW);
  EXPECT_EQ(info.height, test::kVideoH);

  // trial time = video time + offset: the first frame shows trial time 2.0 s.
  auto v = open_video_file(file, 2.0);
  EXPECT_DOUBLE_EQ(v->t_begin_s(), 2.0);
  EXPECT_DOUBLE_EQ(v->t_end_s(), 2.0 + (test::kVideoFrames - 1) / 25.0);
  EXPECT_DOUBLE_EQ(v->frame_period_s(), 0.04);
  EXPECT_EQ(bar_at(*v, 2.0), 0);
  EXPECT_EQ(bar_at(*v, 2.0 + 5 * 0.04), 5) << "exactly at a frame's time: that frame";
  EXPECT_EQ(bar_at(*v, 2.0 + 5 * 0.04 + 0.039), 5) << "zero-order hold, never the nearest frame";
  EXPECT_EQ(bar_at(*v, 2.0 + 6 * 0.04), 6) << "the next frame, read on without a seek";
  EXPECT_EQ(bar_at(*v, 2.0 + 17 * 0.04 + 0.01), 17) << "a seek forward";
  EXPECT_EQ(bar_at(*v, 2.0 + 3 * 0.04), 3) << "a seek back";
  EXPECT_EQ(bar_at(*v, 0.0), 0) << "before the video: its first frame";
  EXPECT_EQ(bar_at(*v, 100.0), test::kVideoFrames - 1) << "after it: its last";
  const VideoFrame f = v->frame_at(2.0 + 9 * 0.04 + 0.02);
  EXPECT_DOUBLE_EQ(f.t_s, 2.0 + 9 * 0.04) << "the frame's own trial time";

  auto neg = open_video_file(file, -0.4);  // camera started 0.4 s before the trial
  EXPECT_EQ(bar_at(*neg, 0.0), 10);
  EXPECT_THROW(open_video_file(file, std::nan("")), ConfigError);
}

TEST(VideoFile, RefusesWhatIsNoVideo) {
  test::ScratchDir dir;
  const std::string text = dir.file("notes.avi");
  std::ofstream(text) << "not a video\n";
  try {
    probe_video_file(text);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
  EXPECT_THROW(probe_video_file(dir.file("missing.avi")), ConfigError);
}

TEST(AttachVideo, RoundTripRevisionsAndChooser) {
  test::ScratchDir dir;
  const std::string db = dir.file("v.sqlite");
  const auto hw = record_trial(db, db::TrialOrigin::hardware);
  const auto sim = record_trial(db, db::TrialOrigin::simulation);
  const std::string file = dir.file("cam.avi");
  test::write_bar_video(file, test::kVideoFrames, 10.0);

  try {
    open_trial_video(db, hw);
    FAIL() << "a hardware trial without a file has no video";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("attach-video"));
  }
  EXPECT_THROW(open_trial_video(db, sim), ConfigError) << "this build has no renderer";

  CliRun r = s2d(fmt::format("db attach-video --db {} --trial {} {} --offset 1.5", db, hw, file), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(fmt::format("{} frames, 10 fps", test::kVideoFrames)));
  EXPECT_THAT(r.out, HasSubstr("revision 1"));
  r = s2d(fmt::format("db attach-video --db {} --trial {} {} --offset=-0.3", db, hw, file), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("revision 2"));
  {
    auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
    const auto all = store.videos(hw);
    ASSERT_EQ(all.size(), 2u) << "attaching again keeps the first";
    EXPECT_EQ(all[0].path, file);
    EXPECT_EQ(all[0].resolved_path, std::filesystem::canonical(file).string());
    EXPECT_DOUBLE_EQ(all[0].offset_s, 1.5);
    EXPECT_EQ(all[0].n_frames, test::kVideoFrames);
    EXPECT_DOUBLE_EQ(all[0].fps, 10.0);
    EXPECT_EQ(all[1].revision, 2);
    EXPECT_DOUBLE_EQ(store.current_video(hw)->offset_s, -0.3);
    EXPECT_FALSE(store.current_video(sim));
  }
  auto v = open_trial_video(db, hw);  // the latest revision: offset -0.3 s
  EXPECT_EQ(bar_at(*v, 0.0), 3);
  EXPECT_EQ(bar_at(*v, 0.45), 7);
  EXPECT_TRUE(db::check_store(db).ok());
  r = s2d(fmt::format("db check --db {}", db), dir.path);
  EXPECT_EQ(r.code, 0) << r.out;

  std::filesystem::remove(file);
  const auto report = db::check_store(db);
  EXPECT_TRUE(report.ok()) << "a moved file is not damage to the store";
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_THAT(report.notes[0], HasSubstr("does not exist"));
  try {
    open_trial_video(db, hw);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cam.avi"));
  }
}

TEST(AttachVideo, RefusesBadInputByName) {
  test::ScratchDir dir;
  const std::string db = dir.file("v.sqlite");
  const auto hw = record_trial(db, db::TrialOrigin::hardware);
  const std::string file = dir.file("cam.avi");
  test::write_bar_video(file, 5, 10.0);
  const std::string text = dir.file("text.avi");
  std::ofstream(text) << "not a video\n";
  const std::string empty = dir.file("empty.avi");
  test::write_bar_video(empty, 0, 10.0);  // a container with no frame in it
  const auto refused = [&](const std::string& args, const std::string& named) {
    const CliRun r = s2d("db attach-video --db " + db + " " + args, dir.path);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_THAT(r.err, HasSubstr(named)) << args;
  };
  refused(fmt::format("--trial 99 {} --offset 0", file), "no trial with id 99");
  refused(fmt::format("--trial {} {} --offset 0", hw, dir.file("none.avi")), "none.avi: no such file");
  refused(fmt::format("--trial {} {} --offset 0", hw, text), "text.avi");
  refused(fmt::format("--trial {} {} --offset 0", hw, empty), "empty.avi");
  refused(fmt::format("--trial {} {} --offset nan", hw, file), "--offset nan");
  refused(fmt::format("--trial {} {} --offset inf", hw, file), "--offset inf");
  refused(fmt::format("--trial {} {} --offset 1.5s", hw, file), "--offset '1.5s'");
  refused(fmt::format("--trial {} {}", hw, file), "--offset");
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  EXPECT_TRUE(store.videos(hw).empty()) << "nothing stored by a refused attach";
}

}  // namespace
}  // namespace s2d::console
