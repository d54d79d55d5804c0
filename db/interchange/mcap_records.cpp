#include "db/interchange/mcap_records.hpp"

#include <limits>
#include <stdexcept>

namespace s2d::db::mcap {
namespace {

template <class T>
void put(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((std::uint64_t(v) >> (8 * i)) & 0xFFu));
}

std::uint32_t length32(std::size_t n, const char* what) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error(std::string("MCAP: ") + what + " longer than 4 GiB");
  return static_cast<std::uint32_t>(n);
}

void put_string(std::string& out, std::string_view s) {
  put<std::uint32_t>(out, length32(s.size(), "string"));
  out.append(s);
}

void put_string_map(std::string& out, const StringMap& m) {
  std::size_t bytes = 0;
  for (const auto& [k, v] : m) bytes += 8 + k.size() + v.size();
  put<std::uint32_t>(out, length32(bytes, "map"));
  for (const auto& [k, v] : m) {
    put_string(out, k);
    put_string(out, v);
  }
}

template <class K>
void put_u64_map(std::string& out, const std::vector<std::pair<K, std::uint64_t>>& m) {
  put<std::uint32_t>(out, length32(m.size() * (sizeof(K) + 8), "map"));
  for (const auto& [k, v] : m) {
    put<K>(out, k);
    put<std::uint64_t>(out, v);
  }
}

// Opcode and a length placeholder; end() patches the length and returns the record's size.
class Record {
 public:
  Record(std::string& out, Op op) : out_(out), start_(out.size()) {
    out_.push_back(static_cast<char>(op));
    put<std::uint64_t>(out_, 0);
  }
  std::uint64_t end() {
    const std::uint64_t content = out_.size() - start_ - 9;
    for (std::size_t i = 0; i < 8; ++i)
      out_[start_ + 1 + i] = static_cast<char>((content >> (8 * i)) & 0xFFu);
    return out_.size() - start_;
  }

 private:
  std::string& out_;
  std::size_t start_;
};

}  // namespace

std::uint64_t append_header(std::string& out, std::string_view profile, std::string_view library) {
  Record r(out, Op::header);
  put_string(out, profile);
  put_string(out, library);
  return r.end();
}

std::uint64_t append_footer(std::string& out, std::uint64_t summary_start, std::uint64_t summary_offset_start,
                            std::uint32_t summary_crc) {
  Record r(out, Op::footer);
  put<std::uint64_t>(out, summary_start);
  put<std::uint64_t>(out, summary_offset_start);
  put<std::uint32_t>(out, summary_crc);
  return r.end();
}

std::uint64_t append_schema(std::string& out, std::uint16_t id, std::string_view name,
                            std::string_view encoding, std::string_view data) {
  if (id == 0) throw std::invalid_argument("MCAP: schema id 0 is reserved");
  Record r(out, Op::schema);
  put<std::uint16_t>(out, id);
  put_string(out, name);
  put_string(out, encoding);
  put_string(out, data);  // data: u32 length + bytes, the same layout as a String
  return r.end();
}

std::uint64_t append_channel(std::string& out, std::uint16_t id, std::uint16_t schema_id,
                             std::string_view topic, std::string_view message_encoding,
                             const StringMap& metadata) {
  Record r(out, Op::channel);
  put<std::uint16_t>(out, id);
  put<std::uint16_t>(out, schema_id);
  put_string(out, topic);
  put_string(out, message_encoding);
  put_string_map(out, metadata);
  return r.end();
}

std::uint64_t append_message(std::string& out, std::uint16_t channel_id, std::uint32_t sequence,
                             std::uint64_t log_time, std::uint64_t publish_time, std::string_view data) {
  Record r(out, Op::message);
  put<std::uint16_t>(out, channel_id);
  put<std::uint32_t>(out, sequence);
  put<std::uint64_t>(out, log_time);
  put<std::uint64_t>(out, publish_time);
  out.append(data);
  return r.end();
}

std::uint64_t append_chunk(std::string& out, std::uint64_t message_start_time, std::uint64_t message_end_time,
                           std::string_view records, std::uint32_t records_crc) {
  Record r(out, Op::chunk);
  put<std::uint64_t>(out, message_start_time);
  put<std::uint64_t>(out, message_end_time);
  put<std::uint64_t>(out, records.size());  // uncompressed_size
  put<std::uint32_t>(out, records_crc);
  put_string(out, "");  // compression: none
  put<std::uint64_t>(out, records.size());
  out.append(records);
  return r.end();
}

std::uint64_t append_message_index(std::string& out, std::uint16_t channel_id,
                                   const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  Record r(out, Op::message_index);
  put<std::uint16_t>(out, channel_id);
  put_u64_map(out, entries);  // Array<Tuple<u64,u64>>: u32 byte length + pairs, the same layout
  return r.end();
}

std::uint64_t append_chunk_index(std::string& out, const ChunkIndex& c) {
  Record r(out, Op::chunk_index);
  put<std::uint64_t>(out, c.message_start_time);
  put<std::uint64_t>(out, c.message_end_time);
  put<std::uint64_t>(out, c.chunk_start_offset);
  put<std::uint64_t>(out, c.chunk_length);
  put_u64_map(out, c.message_index_offsets);
  put<std::uint64_t>(out, c.message_index_length);
  put_string(out, "");
  put<std::uint64_t>(out, c.compressed_size);
  put<std::uint64_t>(out, c.uncompressed_size);
  return r.end();
}

std::uint64_t append_statistics(std::string& out, const Statistics& s) {
  Record r(out, Op::statistics);
  put<std::uint64_t>(out, s.message_count);
  put<std::uint16_t>(out, s.schema_count);
  put<std::uint32_t>(out, s.channel_count);
  put<std::uint32_t>(out, 0);  // attachment_count
  put<std::uint32_t>(out, s.metadata_count);
  put<std::uint32_t>(out, s.chunk_count);
  put<std::uint64_t>(out, s.message_start_time);
  put<std::uint64_t>(out, s.message_end_time);
  put_u64_map(out, s.channel_message_counts);
  return r.end();
}

std::uint64_t append_metadata(std::string& out, std::string_view name, const StringMap& metadata) {
  Record r(out, Op::metadata);
  put_string(out, name);
  put_string_map(out, metadata);
  return r.end();
}

std::uint64_t append_metadata_index(std::string& out, std::uint64_t offset, std::uint64_t length,
                                    std::string_view name) {
  Record r(out, Op::metadata_index);
  put<std::uint64_t>(out, offset);
  put<std::uint64_t>(out, length);
  put_string(out, name);
  return r.end();
}

std::uint64_t append_summary_offset(std::string& out, Op group, std::uint64_t group_start,
                                    std::uint64_t group_length) {
  Record r(out, Op::summary_offset);
  put<std::uint8_t>(out, static_cast<std::uint8_t>(group));
  put<std::uint64_t>(out, group_start);
  put<std::uint64_t>(out, group_length);
  return r.end();
}

std::uint64_t append_data_end(std::string& out, std::uint32_t data_section_crc) {
  Record r(out, Op::data_end);
  put<std::uint32_t>(out, data_section_crc);
  return r.end();
}

}  // namespace s2d::db::mcap
