// `s2d db ...` as a user runs it: exit codes, one-line errors naming the value, and the files it writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "db/recording/recorder.hpp"
#include "db/schema/schema.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

struct Run {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

Run s2d(const test::ScratchDir& dir, const std::string& args) {
  const std::string err_file = dir.file("stderr.txt");
  std::FILE* p = popen((std::string(S2D_CLI) + " " + args + " 2>" + err_file).c_str(), "r");
  Run r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = test::read_text(err_file);
  return r;
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

class DbCli : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = dir_.file("cli.db");
    TrialStore::open(db_, TrialStore::Access::create).create_campaign("abl", "ablation");
    Recorder rec(db_, test::stair_spec("abl", "rate_hz=20,cadence=continuous"));
    for (int i = 0; i < 100; ++i) rec.record(test::make_telemetry(i));
    rec.finish();
  }
  test::ScratchDir dir_;
  std::string db_;
};

TEST_F(DbCli, CheckPassesThenFailsOnACorruptedCopy) {
  auto ok = s2d(dir_, "db check --db " + db_);
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_THAT(ok.out, HasSubstr(fmt::format(": ok (schema version {})", kSchemaVersion)));
  std::string bytes = test::read_text(db_);
  for (std::size_t i = 4096 + 100; i < bytes.size(); i += 4096) bytes.replace(i, 64, 64, '\x77');
  test::write_text(dir_.file("bad.db"), bytes);
  auto bad = s2d(dir_, "db check --db " + dir_.file("bad.db"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.out, HasSubstr("problem"));
  auto missing = s2d(dir_, "db check --db " + dir_.file("none.db"));
  EXPECT_EQ(missing.exit_code, 1);
}

TEST_F(DbCli, LabelValidatesWithOneLineErrors) {
  auto ok =
      s2d(dir_, "db label --db " + db_ + " --trial 1 --source operator --outcome safe --note 'clean stop'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("operator = safe (revision 1)"));
  auto again = s2d(dir_, "db label --db " + db_ + " --trial 1 --source operator --outcome overshoot");
  EXPECT_THAT(again.out, HasSubstr("(revision 2)"));
  struct Bad {
    std::string args, says;
  } bad[] = {
      {"--trial 1 --source operator --outcome bogus", "'bogus' is not valid for a stair trial"},
      {"--trial 1 --source video --outcome safe", "'video' is not one of"},
      {"--trial 7 --source operator --outcome safe", "no trial with id 7"},
      {"--trial 0 --source operator --outcome safe", "--trial"},
      {"--trial 1 --source operator", "--outcome"},
      {"--trial 1 --source blind_coder --outcome safe", "coder"},
  };
  for (const auto& b : bad) {
    auto r = s2d(dir_, "db label --db " + db_ + " " + b.args);
    EXPECT_EQ(r.exit_code, 2) << b.args;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(b.says)) << b.args;
  }
  EXPECT_EQ(TrialStore::open(db_, TrialStore::Access::read_only).labels(1).size(), 2u);
}

TEST_F(DbCli, ExportImportBackupListAndCampaign) {
  auto exp = s2d(dir_, "db export --db " + db_ + " --trial 1 --out " + dir_.file("x"));
  EXPECT_EQ(exp.exit_code, 0) << exp.err;
  auto imp = s2d(dir_, "db import --db " + db_ + " --csv " + dir_.file("x/telemetry.csv") +
                           " --kind stair --origin simulation --start-utc 2026-06-11T09:00:00Z");
  EXPECT_EQ(imp.exit_code, 0) << imp.err;
  EXPECT_THAT(imp.out, HasSubstr("imported trial 2 (100 telemetry rows)"));
  auto exp2 = s2d(dir_, "db export --db " + db_ + " --trial 2 --out " + dir_.file("y"));
  EXPECT_EQ(test::read_text(dir_.file("x/telemetry.csv")), test::read_text(dir_.file("y/telemetry.csv")));

  test::write_text(dir_.file("bad.csv"),
                   "t_s,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl\n"
                   "0,1,1,1,1,1\n0.1,1,1,x,1,1\n");
  auto bad = s2d(dir_, "db import --db " + db_ + " --csv " + dir_.file("bad.csv") + " --kind stair");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(lines(bad.err), 1u);
  EXPECT_THAT(bad.err, HasSubstr("bad.csv:3: column foot_force_fl: 'x' is not a float number"));
  auto bad_time = s2d(dir_, "db import --db " + db_ + " --csv " + dir_.file("x/telemetry.csv") +
                                " --kind stair --start-utc yesterday");
  EXPECT_EQ(bad_time.exit_code, 2);
  EXPECT_THAT(bad_time.err, HasSubstr("--start-utc 'yesterday'"));

  auto unwritable =
      s2d(dir_, "db export --db " + db_ + " --trial 1 --out " + dir_.file("x/telemetry.csv/sub"));
  EXPECT_EQ(unwritable.exit_code, 1);
  EXPECT_EQ(lines(unwritable.err), 1u);
  EXPECT_THAT(unwritable.err, HasSubstr("cannot create the export directory"));

  auto backup = s2d(dir_, "db backup --db " + db_ + " --out " + dir_.file("copy.db"));
  EXPECT_EQ(backup.exit_code, 0) << backup.err;
  EXPECT_EQ(s2d(dir_, "db check --db " + dir_.file("copy.db")).exit_code, 0);
  EXPECT_EQ(s2d(dir_, "db backup --db " + db_ + " --out " + dir_.file("copy.db")).exit_code, 2);

  auto list = s2d(dir_, "db list --db " + db_);
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_THAT(list.out, HasSubstr("campaign abl"));
  EXPECT_THAT(list.out, HasSubstr("rate_hz=20,cadence=continuous"));

  auto pred =
      s2d(dir_, "db predict --db " + db_ + " --campaign abl --cell rate_hz=40,cadence=continuous --text 43%");
  EXPECT_EQ(pred.exit_code, 0) << pred.err;
  auto late =
      s2d(dir_, "db predict --db " + db_ + " --campaign abl --cell rate_hz=20,cadence=continuous --text 50%");
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_THAT(late.err, HasSubstr("before its cells run"));
  auto summary = s2d(dir_, "db export-campaign --db " + db_ + " --campaign abl --json");
  EXPECT_EQ(summary.exit_code, 0) << summary.err;
  auto j = nlohmann::json::parse(summary.out);
  EXPECT_EQ(j["trials"].size(), 1u);
  EXPECT_EQ(j["predictions"][0]["registered_before_first_trial"], true);
  EXPECT_EQ(s2d(dir_, "db export-campaign --db " + db_ + " --campaign nope --json").exit_code, 2);
}

TEST_F(DbCli, OlderStoreIsCheckedThenMigrated) {
  const std::string old = dir_.file("v1.db");
  {
    sql::Connection c(old, sql::OpenMode::create);
    migrate(c, 1);
  }
  auto check = s2d(dir_, "db check --db " + old);
  EXPECT_EQ(check.exit_code, 0) << check.out;
  EXPECT_THAT(check.out, HasSubstr("s2d db migrate"));
  auto ro = s2d(dir_, "db export --db " + old + " --trial 1 --out " + dir_.file("z"));
  EXPECT_EQ(ro.exit_code, 2);
  EXPECT_THAT(ro.err, HasSubstr("older than this s2d's"));
  auto up = s2d(dir_, "db migrate --db " + old);
  EXPECT_EQ(up.exit_code, 0) << up.err;
  EXPECT_THAT(up.out, HasSubstr(fmt::format("schema version {}", kSchemaVersion)));
  EXPECT_THAT(s2d(dir_, "db check --db " + old).out,
              HasSubstr(fmt::format("ok (schema version {})", kSchemaVersion)));
}

}  // namespace
}  // namespace s2d::db
