// The measured figures as a regression test: the paper campaign at seed 1 (Tables 5-8 through
// `s2d report --json`, and every trial's status, row counts and labels through `s2d db export-campaign`)
// and the `s2d run` figures the README quotes, each compared with a committed golden JSON file.
// Same seed, same result: a change that moves any of them either is a bug or is regenerated on purpose
// with S2D_UPDATE_GOLDEN=1 (and the diff explained).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs a command line and returns its standard output. `s2d run` exits 1 for a trial that failed (a fall,
// a non-arrival), which is a result, not an error; anything else but 0 fails the test.
std::string run(const std::string& cmd, bool trial_may_fail = false) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    ADD_FAILURE() << "cannot run: " << cmd;
    return out;
  }
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (trial_may_fail)
    EXPECT_TRUE(rc == 0 || rc == 1) << "exit " << rc << ": " << cmd;
  else
    EXPECT_EQ(rc, 0) << cmd;
  return out;
}

// Wall-clock stamps, hashes over them, file paths (the checkout's folder) and store-assigned ids differ between runs of the same
// campaign (trials finish in a different order with two jobs); everything else must not.
bool volatile_key(const std::string& k) {
  const auto ends = [&](const std::string& suffix) {
    return k.size() >= suffix.size() && k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends("_utc") || ends("_file") || ends("trial_id") || k == "hash" || k == "path" ||
         k == "prediction_chain_head" || k == "previous_hash";
}

json normalised(const json& j) {
  if (j.is_object()) {
    json o = json::object();
    for (const auto& [k, v] : j.items())
      if (!volatile_key(k)) o[k] = normalised(v);
    return o;
  }
  if (j.is_array()) {
    json a = json::array();
    for (const auto& v : j) a.push_back(normalised(v));
    return a;
  }
  return j;
}

// The campaign summary's trials in (cell, seed) order rather than the order they finished in.
json trials_by_cell_and_seed(json summary) {
  auto& t = summary["trials"];
  std::sort(t.begin(), t.end(), [](const json& a, const json& b) {
    return std::make_pair(a.at("cell").get<std::string>(), a.at("seed").get<std::uint64_t>()) <
           std::make_pair(b.at("cell").get<std::string>(), b.at("seed").get<std::uint64_t>());
  });
  return summary;
}

// Compares with the golden file, or writes it when S2D_UPDATE_GOLDEN=1.
void expect_golden(const json& actual, const std::string& name) {
  const fs::path golden = fs::path(S2D_GOLDEN_DIR) / name;
  if (const char* u = std::getenv("S2D_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(golden) << actual.dump(1) << "\n";
    GTEST_SKIP() << "golden file rewritten: " << golden << " (review the diff before committing)";
  }
  std::ifstream in(golden);
  ASSERT_TRUE(in) << "missing golden file " << golden << " (S2D_UPDATE_GOLDEN=1 writes it)";
  const json expected = json::parse(in);
  if (expected == actual) return;
  const fs::path seen = fs::temp_directory_path() / ("s2d-golden-actual-" + name);
  std::ofstream(seen) << actual.dump(1) << "\n";
  std::ostringstream where;
  int shown = 0;
  for (const auto& op : json::diff(expected, actual)) {
    if (++shown > 25) break;
    where << "  " << op.value("op", "") << " " << op.value("path", "") << ": "
          << (op.contains("value") ? op["value"].dump() : std::string()) << "\n";
  }
  ADD_FAILURE() << name << " differs from the golden file " << golden << "\nfirst differences:\n"
                << where.str() << "whole output: " << seen;
}

class Golden : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("s2d-golden-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Golden, PaperCampaignAtSeedOneGivesTheSameTablesAndTrials) {
  const std::string db = (dir_ / "paper.sqlite").string();
  const std::string cli = S2D_CLI;
  run(cli + " campaign run --preset paper --seed 1 --db " + db + " --jobs 2 > /dev/null");
  const json report = json::parse(run(cli + " report --json --db " + db));
  expect_golden(normalised(report), "paper_seed1_report.json");
  const json summary = json::parse(run(cli + " db export-campaign --campaign paper-seed1 --db " + db));
  expect_golden(trials_by_cell_and_seed(normalised(summary)), "paper_seed1_trials.json");
}

TEST_F(Golden, TheReadmeRunFiguresAreUnchanged) {
  const std::string cli = S2D_CLI;
  // The `s2d run` lines the README quotes (and the main job's e2e trial).
  const char* runs[] = {
      "run --trial e2e --seed 1 --json",
      "run --trial line --seed 1 --json",
      "run --trial stair --seed 3 --cadence continuous --rate 15 --margin 16 --json",
      "run --trial stair --seed 3 --cadence settle --rate 15 --margin 16 --json",
      "run --trial stair --seed 5 --cadence settle --rate 15 --margin 16 --json",
      "run --trial corridor --seed 1 --maneuver inplace --json",
      "run --trial corridor --seed 1 --maneuver split --json",
  };
  json all = json::object();
  for (const char* r : runs) all[r] = normalised(json::parse(run(cli + " " + r, true)));
  expect_golden(all, "readme_runs.json");
}

// The README's 30-seeds-per-cell stair figures: every trial's summary, 9 cells x 30 seeds.
TEST_F(Golden, TheStairSweepOfThirtySeedsPerCellIsUnchanged) {
  const std::string cli = S2D_CLI;
  const char* cells[] = {"continuous --rate 40 --speed 0.30", "continuous --rate 30 --speed 0.30",
                         "continuous --rate 20 --speed 0.30", "continuous --rate 15 --speed 0.30",
                         "continuous --rate 10 --speed 0.35", "settle --rate 30 --speed 0.30",
                         "settle --rate 20 --speed 0.30",     "settle --rate 15 --speed 0.30",
                         "settle --rate 10 --speed 0.35"};
  json all = json::object();
  for (const char* c : cells) {
    json trials = json::array();
    for (int seed = 1; seed <= 30; ++seed)
      trials.push_back(normalised(json::parse(run(cli + " run --trial stair --margin 16 --json --seed " +
                                                  std::to_string(seed) + " --cadence " + c,
                                                  true))));
    all[c] = trials;
  }
  expect_golden(all, "stair_sweep_30_seeds.json");
}

}  // namespace
