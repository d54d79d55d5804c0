// Internal helpers shared by the statistics sources; not part of the public interface.
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace s2d::stats::detail {

[[noreturn]] inline void bad(const std::string& fn, const std::string& what) {
  throw std::invalid_argument(fn + ": " + what);
}

inline void check_count(const char* fn, const char* name, std::int64_t v) {
  if (v < 0) bad(fn, std::string(name) + " = " + std::to_string(v) + " is negative");
}

inline void check_kn(const char* fn, std::int64_t k, std::int64_t n) {
  if (n <= 0) bad(fn, "n = " + std::to_string(n) + " must be positive");
  if (k < 0) bad(fn, "k = " + std::to_string(k) + " is negative");
  if (k > n) bad(fn, "k = " + std::to_string(k) + " exceeds n = " + std::to_string(n));
}

inline void check_level(const char* fn, double level) {
  if (!(level > 0.0 && level < 1.0)) bad(fn, "level " + std::to_string(level) + " must be in (0, 1)");
}

// The two-sided standard normal quantile for a confidence level: qnorm(1 - (1 - level) / 2).
double z_for_level(double level);

}  // namespace s2d::stats::detail
