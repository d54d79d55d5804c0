// Crash safety: a child process records a trial and is killed with SIGKILL at a random moment, often
// mid-transaction. On reopening, the file must pass the integrity check, the trial must be marked
// interrupted, every row the child reported committed must be there (so at most the last commit window
// is lost), the rows must be exactly the samples it recorded, and the data must be readable.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <random>

#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

extern char** environ;

namespace s2d::db {
namespace {

struct ChildRun {
  std::int64_t last_reported_committed = 0;  // telemetry rows the child said were committed
  std::int64_t pushed = 0;                   // telemetry samples it had handed to the recorder
  int commits_seen = 0;
};

ChildRun run_and_kill(const std::string& db, const std::string& counter, const char* mode,
                      int commits_before_kill, int extra_delay_us) {
  {
    std::int64_t zero = 0;
    std::FILE* f = std::fopen(counter.c_str(), "wb");
    std::fwrite(&zero, sizeof zero, 1, f);
    std::fclose(f);
  }
  int out[2];
  EXPECT_EQ(pipe(out), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::string exe = S2D_CRASH_CHILD;
  char* argv[] = {exe.data(), const_cast<char*>(db.c_str()), const_cast<char*>(counter.c_str()),
                  const_cast<char*>(mode), nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);

  ChildRun run;
  std::FILE* in = fdopen(out[0], "r");
  long long rows = 0, events = 0;
  while (run.commits_seen < commits_before_kill &&
         std::fscanf(in, " committed %lld %lld", &rows, &events) == 2) {
    run.last_reported_committed = rows;
    ++run.commits_seen;
  }
  usleep(static_cast<useconds_t>(extra_delay_us));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended by itself";
  // Reports written before the kill still count: they were committed.
  while (std::fscanf(in, " committed %lld %lld", &rows, &events) == 2) {
    run.last_reported_committed = rows;
    ++run.commits_seen;
  }
  std::fclose(in);
  std::int64_t pushed = 0;
  std::FILE* f = std::fopen(counter.c_str(), "rb");
  EXPECT_EQ(std::fread(&pushed, sizeof pushed, 1, f), 1u);
  std::fclose(f);
  run.pushed = pushed;
  return run;
}

TEST(CrashSafety, KillDuringRecordingLosesAtMostTheLastCommitWindow) {
  std::mt19937 rng(2026);
  for (int round = 0; round < 6; ++round) {
    // Even rounds: a steady 10 kHz recording. Odd rounds: a flood, so the writer is mid-commit.
    const char* mode = round % 2 == 0 ? "paced" : "burst";
    SCOPED_TRACE(fmt::format("round {} ({})", round, mode));
    test::ScratchDir dir;
    const std::string db = dir.file("crash.db");
    const int commits = 3 + static_cast<int>(rng() % 5);
    const int delay_us = static_cast<int>(rng() % 50'000);
    const ChildRun run = run_and_kill(db, dir.file("counter"), mode, commits, delay_us);
    ASSERT_GE(run.commits_seen, commits);

    // The file is intact before anything repairs it.
    CheckReport before = check_store(db);
    EXPECT_TRUE(before.ok()) << (before.problems.empty() ? "" : before.problems[0]);

    auto store = TrialStore::open(db, TrialStore::Access::read_write);
    ASSERT_EQ(store.marked_interrupted().size(), 1u);
    const std::int64_t id = store.marked_interrupted()[0];
    const TrialInfo t = store.trial(id);
    EXPECT_EQ(t.status, TrialStatus::interrupted);
    EXPECT_THAT(t.status_note, ::testing::HasSubstr("marked interrupted"));
    EXPECT_FALSE(t.end_utc_ns.has_value());

    auto rows = store.telemetry(id);
    const auto n = static_cast<std::int64_t>(rows.size());
    EXPECT_GE(n, run.last_reported_committed) << "a committed row was lost";
    EXPECT_LE(n, run.pushed);
    EXPECT_EQ(t.rows.telemetry, n);  // the counter committed with the rows
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].t_s != test::make_telemetry(static_cast<int>(i)).t_s) {
        ADD_FAILURE() << "row " << i << " is not sample " << i;
        break;
      }
    }
    if (!rows.empty())
      test::expect_same(rows.back(), test::make_telemetry(static_cast<int>(rows.size() - 1)));
    EXPECT_EQ(static_cast<std::int64_t>(store.events(id).size()), t.rows.events);
    // Paced rounds record at 10 kHz, so the rows lost convert to the wall-clock window they covered.
    std::printf(
        "round %d (%s): killed after %d commits; telemetry rows: %lld recorded, %lld reported committed, "
        "%lld in the file, %lld lost%s\n",
        round, mode, run.commits_seen, static_cast<long long>(run.pushed),
        static_cast<long long>(run.last_reported_committed), static_cast<long long>(n),
        static_cast<long long>(run.pushed - n),
        round % 2 == 0
            ? fmt::format(" (~{:.0f} ms at 10 kHz)", 0.1 * static_cast<double>(run.pushed - n)).c_str()
            : "");
    // Still a sound store afterwards, and labelling the interrupted trial works.
    store.add_label(id, "operator", "", "intervention", "recording process killed");
    EXPECT_TRUE(check_store(db).ok());
  }
}

}  // namespace
}  // namespace s2d::db
