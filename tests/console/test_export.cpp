// Exports from the console: the visible range as CSV (every telemetry column, a header line, exactly
// the rows inside the view) and a backup of the whole store, driven by a script as a user would.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "console/app/actions.hpp"
#include "console/app/export_actions.hpp"
#include "console/app/script.hpp"
#include "console_fixture.hpp"
#include "db/schema/check.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Export, ScriptWritesTheVisibleRangeAsCsvAndABackup) {
  test::ScratchDir d;
  const std::string db = d.file("t.sqlite");
  const auto trial = test::record_lockstep_trial(db, "stair", 5, "settle");
  AppState s = open_app(db, default_layout_dir());
  EXPECT_THROW(export_visible_csv(s, d.file("none.csv")), ConfigError);  // no trial open
  const std::string csv = d.file("view.csv"), copy = d.file("copy.sqlite");
  ScriptRunner run(parse_script(fmt::format("at 0 select trial={}\n"
                                            "at 0.1 wait\n"
                                            "at 0.2 zoom t0=2 t1=4.5\n"
                                            "at 0.3 export-csv {}\n"
                                            "at 0.5 backup {}\n",
                                            trial.id, csv, copy),
                                "t.actions"));
  run.run_due(s, 0.4, [](const std::string&) {});
  const std::string exported_status = s.status;
  run.run_due(s, 1.0, [](const std::string&) {});
  // The header: every column of the trace descriptors, in their order.
  const auto lines = lines_of(csv);
  ASSERT_FALSE(lines.empty());
  std::string header;
  for (const auto& c : db::telemetry_columns()) {
    if (!header.empty()) header += ',';
    header += c.name;
  }
  EXPECT_EQ(lines[0], header);
  // Exactly the rows with 2 <= t_s <= 4.5, first and last times as written by the store's export.
  const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  std::size_t inside = 0;
  double first = -1, last = -1;
  for (const auto& r : store.telemetry(trial.id)) {
    if (r.t_s >= 2 && r.t_s <= 4.5) {
      if (inside++ == 0) first = r.t_s;
      last = r.t_s;
    }
  }
  ASSERT_GT(inside, 20u);  // 15 Hz over 2.5 s
  ASSERT_EQ(lines.size(), inside + 1);
  EXPECT_DOUBLE_EQ(std::stod(lines[1].substr(0, lines[1].find(','))), first);
  EXPECT_DOUBLE_EQ(std::stod(lines.back().substr(0, lines.back().find(','))), last);
  EXPECT_NE(exported_status.find(fmt::format("exported {} telemetry rows", inside)), std::string::npos)
      << exported_status;
  // The backup is a sound store with the same trial and rows.
  ASSERT_TRUE(std::filesystem::exists(copy));
  EXPECT_TRUE(db::check_store(copy).ok());
  const auto backup = db::TrialStore::open(copy, db::TrialStore::Access::read_only);
  EXPECT_EQ(backup.telemetry(trial.id).size(), store.telemetry(trial.id).size());
  // Neither file is overwritten by a second run.
  EXPECT_THROW(export_visible_csv(s, csv), ConfigError);
  EXPECT_THROW(backup_store_copy(s, copy), ConfigError);
  EXPECT_EQ(lines_of(csv).size(), inside + 1);
}

TEST(Export, ScriptLinesAreValidatedAndDefaultNamesSitBesideTheStore) {
  EXPECT_THROW(parse_script("at 0 export-csv out.txt\n", "a"), ConfigError);
  EXPECT_THROW(parse_script("at 0 backup\n", "a"), ConfigError);
  AppState s;
  s.db_path = "/data/trials.sqlite";
  s.selected_trial = 7;
  s.view = {2, 4.5};
  EXPECT_EQ(default_csv_path(s), "/data/trials-trial7-2.000-4.500.csv");
  EXPECT_EQ(default_backup_path(s, 1798761600LL * 1000000000LL), "/data/trials-backup-20270101T000000Z.sqlite");
}

}  // namespace
}  // namespace s2d::console
