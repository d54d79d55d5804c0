// `s2d` run as a user runs it: a mistyped subcommand is named with the nearest name and the list, the
// help lists every command, and a command's exit code reaches the shell.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

CliRun s2d(const std::string& args) {
  char err_path[] = "/tmp/s2d-test-cli-XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  std::FILE* p = popen((std::string(S2D_CLI) + " " + args + " 2>" + err_path).c_str(), "r");
  if (p == nullptr) throw std::runtime_error("popen failed");
  CliRun r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  std::remove(err_path);
  return r;
}

const char* const kCommands[] = {"sim",   "run",    "db",    "campaign", "report",
                                 "stats", "record", "trial", "status",   "feasibility"};

TEST(Cli, AMistypedSubcommandIsNamedAndTheSubcommandsListed) {
  const CliRun r = s2d("figurs");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_THAT(r.err, HasSubstr("s2d: 'figurs' is not a subcommand of s2d"));
  EXPECT_THAT(r.err, Not(HasSubstr("A subcommand is required")));
  for (const char* c : kCommands) EXPECT_THAT(r.err, HasSubstr(c)) << c;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
}

TEST(Cli, ANearMissSuggestsTheNearestSubcommand) {
  const CliRun r = s2d("feasability --length 0.7 --width 0.3 --corridor 0.6 --push 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'feasability' is not a subcommand of s2d; did you mean 'feasibility'?"));
}

TEST(Cli, ANestedNearMissNamesItsCommand) {
  const CliRun r = s2d("db chek --db /nonexistent.sqlite");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'chek' is not a subcommand of s2d db; did you mean 'check'?"));
  EXPECT_THAT(r.err, HasSubstr("export-campaign"));
}

TEST(Cli, NoSubcommandListsTheOnesNeeded) {
  const CliRun top = s2d("");
  EXPECT_EQ(top.exit_code, 2);
  EXPECT_THAT(top.err, HasSubstr("s2d: s2d needs a subcommand: sim, run, params, db,"));
  const CliRun stats = s2d("stats");
  EXPECT_EQ(stats.exit_code, 2);
  EXPECT_EQ(stats.err, "s2d: s2d stats needs a subcommand: ablation\n");
}

TEST(Cli, HelpListsEveryCommand) {
  // Also proves the registry holds no two commands at one order (s2d would exit 1 with a logic error).
  const CliRun r = s2d("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : kCommands) EXPECT_THAT(r.out, HasSubstr(std::string("  ") + c + " ")) << c;
}

TEST(Cli, ACommandsExitCodeReachesTheShell) {
  // A corridor of 0.40 m blocks the in-place turn of a 0.70 x 0.31 m footprint: the analysis still
  // succeeds (0); a bad value is a usage error (2).
  const CliRun ok = s2d("feasibility --length 0.70 --width 0.31 --corridor 0.40 --push 0.10");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("in-place turn: blocked"));
  const CliRun bad = s2d("feasibility --length 0.70 --width 0.31 --corridor -1 --push 0.10");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--corridor must be in (0, 20] m, got -1"));
  // `db check` sets the failure code through its CommandResult when it finds damage: a file that is
  // not a store.
  char path[] = "/tmp/s2d-test-cli-db-XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(write(fd, "not a database\n", 15), 15);
  close(fd);
  const CliRun damaged = s2d(std::string("db check --db ") + path);
  std::remove(path);
  EXPECT_EQ(damaged.exit_code, 1) << damaged.err;
  EXPECT_THAT(damaged.out, HasSubstr("problem: "));
}

}  // namespace
