// Internal to db/: the JSON text of MCAP messages, written directly (one message per telemetry row,
// so no document object in between). Strings are escaped per RFC 8259; bytes become base64 (RFC 4648)
// as foxglove.CompressedImage's `data` requires.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace s2d::db::mcap {

void append_json_string(std::string& out, std::string_view s);  // with the quotes
void append_base64(std::string& out, const std::uint8_t* data, std::size_t n);
// A foxglove time object {"sec":S,"nsec":N} of nanoseconds since the epoch.
void append_json_time(std::string& out, std::uint64_t ns);

}  // namespace s2d::db::mcap
