// The trial browser's filter and sort, as pure functions over rows.
#include <gtest/gtest.h>

#include "console/model/trial_index.hpp"

namespace s2d::console {
namespace {

TrialRow row(std::int64_t id, std::string kind, std::string cadence, double rate, std::int64_t seed,
             std::string campaign, std::string trace = "") {
  TrialRow r;
  r.info.id = id;
  r.info.kind = std::move(kind);
  r.info.seed = seed;
  r.info.campaign = std::move(campaign);
  r.info.status = db::TrialStatus::finished;
  r.cadence = std::move(cadence);
  r.rate_hz = rate;
  if (!trace.empty()) r.labels["trace_criterion"] = trace;
  return r;
}

const std::vector<TrialRow> kRows{row(1, "stair", "settle", 15, 1, "abl", "safe"),
                                  row(2, "stair", "continuous", 15, 2, "abl", "overshoot"),
                                  row(3, "stair", "continuous", 5, 3, "abl"),
                                  row(4, "corridor", "", 15, 1, "cor")};

std::vector<std::int64_t> ids(const std::vector<std::size_t>& idx) {
  std::vector<std::int64_t> out;
  for (auto i : idx) out.push_back(kRows[i].info.id);
  return out;
}

TEST(Browser, FiltersByEveryField) {
  TrialFilter f;
  f.kind = "stair";
  f.cadence = "continuous";
  EXPECT_EQ(ids(browse(kRows, f, SortKey::id, true)), (std::vector<std::int64_t>{2, 3}));
  f.rate_hz = 15;
  EXPECT_EQ(ids(browse(kRows, f, SortKey::id, true)), (std::vector<std::int64_t>{2}));
  TrialFilter g;
  g.campaign = "cor";
  EXPECT_EQ(ids(browse(kRows, g, SortKey::id, true)), (std::vector<std::int64_t>{4}));
  TrialFilter s;
  s.seed = 1;
  EXPECT_EQ(ids(browse(kRows, s, SortKey::id, true)), (std::vector<std::int64_t>{1, 4}));
  TrialFilter l;
  l.label_source = "trace_criterion";
  EXPECT_EQ(ids(browse(kRows, l, SortKey::id, true)), (std::vector<std::int64_t>{1, 2}));
  l.label_outcome = "overshoot";
  EXPECT_EQ(ids(browse(kRows, l, SortKey::id, true)), (std::vector<std::int64_t>{2}));
  l.label_outcome = "none";
  EXPECT_EQ(ids(browse(kRows, l, SortKey::id, true)), (std::vector<std::int64_t>{3, 4}));
}

TEST(Browser, SortsByAColumnWithTiesById) {
  EXPECT_EQ(ids(browse(kRows, {}, SortKey::rate, true)), (std::vector<std::int64_t>{3, 1, 2, 4}));
  EXPECT_EQ(ids(browse(kRows, {}, SortKey::id, false)), (std::vector<std::int64_t>{4, 3, 2, 1}));
  EXPECT_EQ(ids(browse(kRows, {}, SortKey::cadence, true)), (std::vector<std::int64_t>{4, 2, 3, 1}));
  EXPECT_EQ(ids(browse(kRows, {}, SortKey::trace_criterion, false)), (std::vector<std::int64_t>{1, 2, 3, 4}));
  EXPECT_EQ(parse_sort_key("operator"), SortKey::operator_label);
  EXPECT_FALSE(parse_sort_key("colour"));
}

}  // namespace
}  // namespace s2d::console
