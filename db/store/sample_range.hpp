// A closed interval of trial time for reads; the default covers the whole trial.
#pragma once
#include <limits>

namespace s2d::db {

struct TimeRange {
  double from_s = -std::numeric_limits<double>::infinity();  // inclusive
  double to_s = std::numeric_limits<double>::infinity();     // inclusive
};

}  // namespace s2d::db
