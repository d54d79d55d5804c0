// `s2d campaign run` and `s2d report` as a user runs them: one-line errors with exit 2, and the report's
// ablation object equal to what `s2d stats ablation --json` computes from the store's own counts.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::campaign {
namespace {

using ::testing::HasSubstr;

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(CampaignCli, BadOptionsExitTwoWithOneLineNamingTheValue) {
  test::ScratchDir dir;
  const std::string db = dir.file("x.sqlite");
  std::ofstream(dir.file("not-a-store.sqlite")) << "hello";
  struct Bad {
    std::string args, says;
  } bad[] = {
      {"campaign run --preset paper --n-per-cell 0 --db " + db, "--n-per-cell 0"},
      {"campaign run --preset paper --n-per-cell -3 --db " + db, "--n-per-cell -3"},
      {"campaign run --preset paper --jobs 0 --db " + db, "--jobs 0"},
      {"campaign run --preset paper --jobs 65 --db " + db, "--jobs 65"},
      {"campaign run --preset paper --seed -1 --db " + db, "--seed -1"},
      {"campaign run --preset paper --seed 12x --db " + db, "--seed 12x"},
      {"campaign run --preset table8 --db " + db, "table8"},
      {"campaign run --preset paper --db " + dir.file("no/such/folder/x.sqlite"), "does not exist"},
      {"campaign run --preset paper", "--db"},
      {"campaign run --preset line --n-per-cell 1 --db " + dir.file("not-a-store.sqlite"),
       "not-a-store.sqlite"},
      {"report --db " + dir.file("missing.sqlite"), "missing.sqlite"},
      {"report --db " + dir.file("not-a-store.sqlite"), "not-a-store.sqlite"},
  };
  for (const auto& b : bad) {
    const auto r = test::s2d(dir, b.args);
    EXPECT_EQ(r.exit_code, 2) << b.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1u) << b.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(b.says)) << b.args;
  }
  EXPECT_FALSE(std::filesystem::exists(db));
}

TEST(CampaignCli, RunThenReport) {
  test::ScratchDir dir;
  const std::string db = dir.file("line.sqlite");
  const auto run = test::s2d(dir, "campaign run --preset line --n-per-cell 2 --jobs 2 --seed 3 --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("campaign line-seed3: 2 trials recorded"));
  EXPECT_EQ(lines(run.err), 2u) << run.err;  // one progress line per trial
  const auto again = test::s2d(dir, "campaign run --preset line --n-per-cell 1 --seed 3 --db " + db);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("already exists"));

  const auto text = test::s2d(dir, "report --db " + db);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* t : {"Table 5", "Table 6", "Table 7", "Table 8", "H3"})
    EXPECT_THAT(text.out, HasSubstr(t));
  const auto json = test::s2d(dir, "report --json --db " + db);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["line"]["trials"], 2);
  EXPECT_EQ(j["store"]["analysed"], 2);
  EXPECT_TRUE(j["ablation"].is_null());  // no stair trials in this store
  const auto only = test::s2d(dir, "report --json --campaign nobody --db " + db);
  EXPECT_EQ(only.exit_code, 2);
  EXPECT_THAT(only.err, HasSubstr("nobody"));
}

TEST(CampaignCli, ReportAblationIsStatsAblationOnTheStoresCounts) {
  test::ScratchDir dir;
  const std::string db = dir.file("abl.sqlite");
  const auto run = test::s2d(dir, "campaign run --preset ablation --n-per-cell 2 --quiet --db " + db);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // Count the trace criterion's labels per Table 8 cell straight from the store (the legacy batch,
  // margin 12, is not a Table 8 cell).
  std::map<std::string, std::pair<int, int>> counts;  // "rate,speed,cadence" -> (overshoot, n)
  {
    const auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
    for (const auto& t : store.trials()) {
      const auto config = nlohmann::json::parse(t.config_json);
      if (config.at("margin_deg").get<double>() != 16.0) continue;
      for (const auto& l : store.current_labels(t.id)) {
        if (l.source != "trace_criterion" || l.outcome == "unscorable") continue;
        auto& c = counts[fmt::format("{},{},{}", config.at("rate_hz").get<double>(),
                                     config.at("speed_mps").get<double>(),
                                     config.at("cadence").get<std::string>())];
        c.first += l.outcome == "overshoot";
        c.second += 1;
      }
    }
  }
  ASSERT_EQ(counts.size(), 9u);
  const auto report = test::s2d(dir, "report --json --db " + db);
  ASSERT_EQ(report.exit_code, 0) << report.err;
  auto got = nlohmann::json::parse(report.out).at("ablation");
  ASSERT_TRUE(got.contains("truth"));
  got.erase("truth");
  // The cells in the report's order (sums in the same order give the same bits).
  ASSERT_EQ(got["cells"].size(), counts.size());
  std::ofstream csv(dir.file("cells.csv"));
  csv << "rate_hz,speed_mps,cadence,overshoot,n\n";
  for (const auto& c : got["cells"]) {
    const auto key = fmt::format("{},{},{}", c["rate_hz"].get<double>(), c["speed_mps"].get<double>(),
                                 c["cadence"].get<std::string>());
    ASSERT_TRUE(counts.count(key)) << key;
    csv << key << "," << counts[key].first << "," << counts[key].second << "\n";
  }
  csv.close();
  const auto stats = test::s2d(dir, "stats ablation --json --cells " + dir.file("cells.csv"));
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  const auto expected = nlohmann::json::parse(stats.out);
  EXPECT_EQ(got, expected);
  std::vector<std::string> got_keys, expected_keys;
  for (const auto& [k, v] : got.items()) got_keys.push_back(k);
  for (const auto& [k, v] : expected.items()) expected_keys.push_back(k);
  EXPECT_EQ(got_keys, expected_keys);
}

}  // namespace
}  // namespace s2d::campaign
