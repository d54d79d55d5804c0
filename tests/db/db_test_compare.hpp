// Field-by-field comparison of samples, via the column descriptors (so no field is forgotten).
#pragma once
#include <gtest/gtest.h>

#include "db/schema/trace_columns.hpp"

namespace s2d::db::test {

inline void expect_same(const TelemetrySample& a, const TelemetrySample& b) {
  for (const auto& c : telemetry_columns()) {
    EXPECT_TRUE(same_value(c.get(a), c.get(b))) << c.name << ": " << c.get(a) << " vs " << c.get(b);
  }
}

inline void expect_same(const TruthSample& a, const TruthSample& b) {
  for (const auto& c : truth_columns()) {
    EXPECT_TRUE(same_value(c.get(a), c.get(b))) << c.name << ": " << c.get(a) << " vs " << c.get(b);
  }
}

}  // namespace s2d::db::test
