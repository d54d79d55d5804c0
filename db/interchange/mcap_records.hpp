// Internal to db/: MCAP records byte by byte (MCAP spec, "Serialization" and "Records"). Every record is
// opcode u8 + content length u64 + content; integers little-endian; String = u32 byte length + UTF-8;
// Map = u32 byte length of all entries + entries. Each append_* writes one whole record at the end of
// `out`, field by field (never a struct's memory), and returns the record's length in bytes.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace s2d::db::mcap {

inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum class Op : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

using StringMap = std::vector<std::pair<std::string, std::string>>;  // written in this order

// Opcode + length + content of a Message record without its data: 1 + 8 + 22.
inline constexpr std::uint64_t kMessageOverhead = 31;
// Footer record (1 + 8 + 20): the footer's summary CRC covers all of it but its last 4 bytes.
inline constexpr std::uint64_t kFooterLength = 29;

std::uint64_t append_header(std::string& out, std::string_view profile, std::string_view library);
std::uint64_t append_footer(std::string& out, std::uint64_t summary_start, std::uint64_t summary_offset_start,
                            std::uint32_t summary_crc);
std::uint64_t append_schema(std::string& out, std::uint16_t id, std::string_view name,
                            std::string_view encoding, std::string_view data);
std::uint64_t append_channel(std::string& out, std::uint16_t id, std::uint16_t schema_id,
                             std::string_view topic, std::string_view message_encoding,
                             const StringMap& metadata);
std::uint64_t append_message(std::string& out, std::uint16_t channel_id, std::uint32_t sequence,
                             std::uint64_t log_time, std::uint64_t publish_time, std::string_view data);
// An uncompressed chunk (compression ""): `records` are whole Schema/Channel/Message records.
std::uint64_t append_chunk(std::string& out, std::uint64_t message_start_time, std::uint64_t message_end_time,
                           std::string_view records, std::uint32_t records_crc);
// Entries: (log_time, offset of the Message's opcode in the chunk's uncompressed records).
std::uint64_t append_message_index(std::string& out, std::uint16_t channel_id,
                                   const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // file offset of the Chunk's opcode
  std::uint64_t chunk_length = 0;        // whole Chunk record
  std::vector<std::pair<std::uint16_t, std::uint64_t>> message_index_offsets;  // channel -> file offset
  std::uint64_t message_index_length = 0;  // all Message Index records after the chunk
  std::uint64_t compressed_size = 0;       // stored records length
  std::uint64_t uncompressed_size = 0;
};
std::uint64_t append_chunk_index(std::string& out, const ChunkIndex& c);

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::vector<std::pair<std::uint16_t, std::uint64_t>> channel_message_counts;
};
std::uint64_t append_statistics(std::string& out, const Statistics& s);  // attachment_count 0

std::uint64_t append_metadata(std::string& out, std::string_view name, const StringMap& metadata);
// offset and length of the whole Metadata record in the file.
std::uint64_t append_metadata_index(std::string& out, std::uint64_t offset, std::uint64_t length,
                                    std::string_view name);
std::uint64_t append_summary_offset(std::string& out, Op group, std::uint64_t group_start,
                                    std::uint64_t group_length);
std::uint64_t append_data_end(std::string& out, std::uint32_t data_section_crc);

}  // namespace s2d::db::mcap
