#include "db/store/wall_clock.hpp"

#include <fmt/format.h>

#include <charconv>
#include <chrono>
#include <ctime>

namespace s2d::db {

std::int64_t now_utc_ns() {
  using namespace std::chrono;
  return duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count();
}

std::string format_utc(std::int64_t utc_ns) {
  std::int64_t secs = utc_ns / 1'000'000'000;
  std::int64_t frac = utc_ns % 1'000'000'000;
  if (frac < 0) {
    frac += 1'000'000'000;
    --secs;
  }
  std::time_t t = static_cast<std::time_t>(secs);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:09}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, frac);
}

std::optional<std::int64_t> parse_utc(std::string_view s) {
  auto num = [&](std::size_t pos, std::size_t len, int lo, int hi) -> std::optional<int> {
    if (pos + len > s.size()) return std::nullopt;
    int v = 0;
    auto r = std::from_chars(s.data() + pos, s.data() + pos + len, v);
    if (r.ec != std::errc() || r.ptr != s.data() + pos + len || v < lo || v > hi) return std::nullopt;
    return v;
  };
  if (s.size() < 20 || s[4] != '-' || s[7] != '-' || s[10] != 'T' || s[13] != ':' || s[16] != ':') {
    return std::nullopt;
  }
  auto year = num(0, 4, 1970, 9999), mon = num(5, 2, 1, 12), day = num(8, 2, 1, 31);
  auto hour = num(11, 2, 0, 23), min = num(14, 2, 0, 59), sec = num(17, 2, 0, 60);
  if (!year || !mon || !day || !hour || !min || !sec) return std::nullopt;
  std::int64_t frac_ns = 0;
  std::size_t i = 19;
  if (i < s.size() && s[i] == '.') {
    ++i;
    std::int64_t scale = 100'000'000;
    std::size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
      if (digits >= 9) return std::nullopt;
      frac_ns += (s[i] - '0') * scale;
      scale /= 10;
      ++i;
      ++digits;
    }
    if (digits == 0) return std::nullopt;
  }
  if (i + 1 != s.size() || s[i] != 'Z') return std::nullopt;
  std::tm tm{};
  tm.tm_year = *year - 1900;
  tm.tm_mon = *mon - 1;
  tm.tm_mday = *day;
  tm.tm_hour = *hour;
  tm.tm_min = *min;
  tm.tm_sec = *sec;
  std::time_t t = timegm(&tm);
  if (tm.tm_mday != *day) return std::nullopt;  // e.g. February 30th normalized away
  return static_cast<std::int64_t>(t) * 1'000'000'000 + frac_ns;
}

}  // namespace s2d::db
