// `s2d params --list` as a user runs it: every key of the shipped params.json and robot.json is listed
// once, with its unit, default, range and meaning; the JSON form gives the same and the defaults equal
// the shipped values.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun s2d(const std::string& args) {
  std::FILE* p = popen((std::string(S2D_CLI) + " " + args + " 2>&1").c_str(), "r");
  CliRun r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

nlohmann::json asset(const char* name) {
  std::ifstream in(std::string(S2D_ASSETS_DIR) + "/" + name);
  return nlohmann::json::parse(in);
}

TEST(ParamsCli, ListsEveryParameterOfBothFiles) {
  const CliRun r = s2d("params --list --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto list = nlohmann::json::parse(r.out);
  std::map<std::string, nlohmann::json> by_key;
  for (const auto& p : list) {
    for (const char* field : {"key", "file", "type", "unit", "default", "meaning"})
      EXPECT_TRUE(p.contains(field)) << p.dump();
    EXPECT_TRUE(by_key.emplace(p["file"].get<std::string>() + ":" + p["key"].get<std::string>(), p).second)
        << p["key"];
  }
  std::size_t n = 0;
  for (const char* file : {"params.json", "robot.json"}) {
    const auto doc = asset(file);
    for (auto s = doc.begin(); s != doc.end(); ++s)
      for (auto k = s->begin(); k != s->end(); ++k, ++n) {
        const auto it = by_key.find(std::string(file) + ":" + s.key() + "." + k.key());
        ASSERT_NE(it, by_key.end()) << file << " " << s.key() << "." << k.key();
        EXPECT_EQ(it->second["default"], k.value()) << it->first;  // the shipped value is the default
        if (k->is_number()) {
          EXPECT_LE(it->second["min"].get<double>(), k->get<double>()) << it->first;
          EXPECT_GE(it->second["max"].get<double>(), k->get<double>()) << it->first;
        }
      }
  }
  EXPECT_EQ(n, list.size());
}

TEST(ParamsCli, TextListHasALinePerParameter) {
  const CliRun r = s2d("params --list");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::size_t n = 0;
  for (const char* file : {"params.json", "robot.json"}) {
    const auto doc = asset(file);
    for (auto s = doc.begin(); s != doc.end(); ++s)
      for (auto k = s->begin(); k != s->end(); ++k, ++n)
        EXPECT_NE(r.out.find("\n  " + s.key() + "." + k.key() + " "), std::string::npos) << s.key() << "." << k.key();
  }
  EXPECT_GT(n, 200u);
  // e.g. the stair's settle delay with its unit, default and range
  EXPECT_NE(r.out.find("stair.settle_delay_s"), std::string::npos);
  EXPECT_NE(r.out.find("[0, 30]"), std::string::npos);
}

TEST(ParamsCli, NothingAskedIsAUsageError) {
  const CliRun r = s2d("params");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--list"), std::string::npos) << r.out;
  EXPECT_EQ(s2d("params --list --of robots").exit_code, 2);
}

}  // namespace
