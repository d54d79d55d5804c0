// Internal to db/: CRC-32 as MCAP uses it (IEEE 802.3 / ISO-HDLC: reflected polynomial 0xEDB88320,
// initial value and final XOR 0xFFFFFFFF; the same function as zlib's crc32()). Computed
// incrementally: crc = mcap_crc32_update(crc, bytes) over consecutive pieces gives the CRC of the whole.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace s2d::db {

// The CRC of nothing is 0; update(0, a + b) == update(update(0, a), b).
std::uint32_t mcap_crc32_update(std::uint32_t crc, const void* data, std::size_t n);
inline std::uint32_t mcap_crc32(std::string_view bytes) {
  return mcap_crc32_update(0, bytes.data(), bytes.size());
}

}  // namespace s2d::db
