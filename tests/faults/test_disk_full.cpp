// The disk fills while `s2d record` records: the trial store lives on a 2 MiB tmpfs this test mounts
// (it needs root: anywhere else it skips, saying so), mostly taken by a filler file. The recorder must
// report the failure, stop writing that trial (closed as interrupted, with the reason), keep every row
// it reported committed, and leave a store that passes the full check (and that, once space is freed,
// opens with the trial marked interrupted). Domain id 196.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>

#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "tests/dds_record/child_process.hpp"
#include "tests/dds_record/test_util.hpp"

using namespace s2d;
using namespace std::chrono_literals;
using test::ChildProcess;

namespace {

constexpr int kDomain = 196;
constexpr unsigned long kFreeBytes = 384 * 1024;  // left free beside the filler: fills in a few seconds

// A tmpfs of `size` mounted on a fresh folder, unmounted (and the folder removed) at scope exit.
class SmallTmpfs {
 public:
  explicit SmallTmpfs(const std::string& size) {
    dir_ = std::filesystem::temp_directory_path() / ("s2d_disk_full_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    const std::string opts = "size=" + size;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, opts.c_str()) == 0)
      mounted_ = true;
    else
      error_ = std::strerror(errno);
  }
  ~SmallTmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  std::filesystem::path dir() const { return dir_; }
  unsigned long free_bytes() const {
    struct statvfs s {};
    statvfs(dir_.c_str(), &s);
    return s.f_bavail * s.f_frsize;
  }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string error_;
};

}  // namespace

TEST(DiskFull, RecorderReportsStopsTheTrialAndKeepsWhatItCommitted) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a 2 MiB tmpfs needs root (this test fills a disk on purpose)";
  SmallTmpfs fs("2m");
  if (!fs.mounted()) GTEST_SKIP() << "mount -t tmpfs -o size=2m failed: " << fs.error();
  const std::string db = (fs.dir() / "trials.s2d").string();
  {  // the store exists (schema written) before the filler takes the rest
    auto store = db::TrialStore::open(db, db::TrialStore::Access::create);
  }
  {
    const unsigned long fill = fs.free_bytes() - kFreeBytes;
    std::ofstream filler(fs.dir() / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (unsigned long n = 0; n + block.size() <= fill; n += block.size()) filler << block;
  }
  std::cout << "free beside the filler: " << fs.free_bytes() << " bytes\n";

  // `s2d record`, as a lab runs it: its report is what it prints.
  ChildProcess rec({std::string(S2D_BINARY_DIR) + "/bin/s2d", "record", "--domain", std::to_string(kDomain), "--db",
                    db, "--silence-s", "5"});
  ASSERT_TRUE(rec.wait_for_line("recording domain " + std::to_string(kDomain) + " into " + db + " until interrupted", 20s))
      << rec.output_so_far();
  ChildProcess pub({S2D_TEST_PUBLISHER, "--domain", std::to_string(kDomain), "--mode", "hang", "--uid", "4711"});
  ASSERT_TRUE(pub.wait_for_line("ready", 20s)) << pub.output_so_far();
  pub.write_line("go");  // a trial that never ends: telemetry 200 Hz, truth 50 Hz, ROI 20 Hz (~2-10 kB)

  // The publisher never goes quiet: only the store's failure can close the trial.
  std::optional<std::string> closed;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (!closed && std::chrono::steady_clock::now() < until)
    if (auto line = rec.read_line(1s); line && line->rfind("trial ", 0) == 0) closed = line;
  ASSERT_TRUE(closed) << "the trial was not closed; free " << fs.free_bytes() << " bytes; " << rec.output_so_far();
  EXPECT_TRUE(pub.running()) << "the trial was still running when the recorder closed it";
  pub.kill(SIGKILL);
  pub.wait(5s);
  rec.kill(SIGINT);
  std::string totals;
  while (auto line = rec.read_line(10s)) totals += *line + "\n";
  EXPECT_EQ(rec.wait(10s), 0);
  std::cout << *closed << "\n" << totals;

  // Reported: the trial closed as interrupted naming the failure, and the store error in the totals.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(*closed, m,
                                std::regex("trial (\\d+) \\(uid 4711, stair\\): interrupted — telemetry (\\d+), truth "
                                           "(\\d+), events (\\d+), frames (\\d+) committed")))
      << *closed;
  const std::int64_t trial_id = std::stoll(m[1]);
  const db::StreamCounts committed{std::stoll(m[2]), std::stoll(m[3]), std::stoll(m[4]), std::stoll(m[5])};
  EXPECT_NE(closed->find("database or disk is full"), std::string::npos) << *closed;
  EXPECT_NE(totals.find("last store error:"), std::string::npos) << totals;
  EXPECT_NE(totals.find("database or disk is full"), std::string::npos) << totals;
  EXPECT_GT(committed.telemetry, 0);

  // Every row it reported committed is in the file; the file passes the full check.
  const auto report = db::check_store(db);
  for (const auto& p : report.problems) ADD_FAILURE() << "check: " << p;
  EXPECT_TRUE(report.ok());
  {
    auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
    const auto info = store.trial(trial_id);
    EXPECT_EQ(info.rows.telemetry, committed.telemetry);
    EXPECT_EQ(info.rows.truth, committed.truth);
    EXPECT_EQ(info.rows.events, committed.events);
    EXPECT_EQ(info.rows.frames, committed.frames);
    EXPECT_EQ(static_cast<std::int64_t>(store.telemetry(trial_id).size()), committed.telemetry);
    EXPECT_EQ(static_cast<std::int64_t>(store.truth(trial_id).size()), committed.truth);
    EXPECT_EQ(static_cast<std::int64_t>(store.events(trial_id).size()), committed.events);
    EXPECT_EQ(static_cast<std::int64_t>(store.frames(trial_id, {}, false).size()), committed.frames);
    // Where the full disk still took the one-row update the trial is interrupted already; else it is
    // 'running', as after a crash.
    std::cout << "in the file: status " << db::to_string(info.status) << " (" << info.status_note << ")\n";
    EXPECT_TRUE(info.status == db::TrialStatus::interrupted || info.status == db::TrialStatus::running)
        << db::to_string(info.status);
  }

  // Space freed and the recorder gone, the next writer to open the file marks a trial still 'running'
  // interrupted; no row is lost on the way and the file still passes the check.
  std::filesystem::remove(fs.dir() / "filler");
  {
    auto w = db::TrialStore::open(db, db::TrialStore::Access::create);
  }
  auto reopened = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto after = reopened.trial(trial_id);
  EXPECT_EQ(after.status, db::TrialStatus::interrupted) << after.status_note;
  EXPECT_EQ(static_cast<std::int64_t>(reopened.telemetry(trial_id).size()), committed.telemetry);
  EXPECT_TRUE(db::check_store(db).ok());
}
