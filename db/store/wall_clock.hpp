// Wall-clock UTC time as the store keeps it: integer nanoseconds since the Unix epoch, shown as
// ISO 8601 ("2026-06-10T08:30:00.000000000Z").
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace s2d::db {

std::int64_t now_utc_ns();
std::string format_utc(std::int64_t utc_ns);
// Accepts "YYYY-MM-DDTHH:MM:SS[.fraction]Z"; nullopt if malformed.
std::optional<std::int64_t> parse_utc(std::string_view text);

}  // namespace s2d::db
