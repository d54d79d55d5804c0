// Internal to db/: an MCAP file writer. Every message goes into an uncompressed chunk, with a Message
// Index per channel after each chunk; the summary holds the Schemas, Channels, Statistics, a Metadata
// Index and a Chunk Index, then one Summary Offset per group, the Footer and the closing magic. Chunk,
// data-section and summary CRCs are computed as the bytes are written. The file is written under a
// temporary name and renamed by finish(), so a failed export leaves no half file.
#pragma once
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "db/interchange/mcap_records.hpp"

namespace s2d::db::mcap {

struct WriterOptions {
  std::string profile;                 // "" for non-ROS data
  std::string library = "s2d";         // the writer's name in the Header
  std::size_t chunk_bytes = 1u << 20;  // a chunk is closed once its records pass this size
};

struct WriteSummary {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t metadata = 0;
  std::uint64_t file_bytes = 0;
};

class Writer {
 public:
  // Throws StoreError naming `path` if its temporary sibling cannot be created.
  Writer(std::string path, WriterOptions options);
  ~Writer();  // without finish(), removes the temporary file
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::uint16_t add_schema(std::string name, std::string encoding, std::string data);  // ids from 1
  std::uint16_t add_channel(std::uint16_t schema_id, std::string topic, std::string message_encoding,
                            StringMap metadata);  // ids from 1
  // The Schema and Channel records go into the chunk before the channel's first message.
  void add_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                   std::string_view data);
  // A Metadata record in the data section, outside chunks.
  void add_metadata(std::string name, const StringMap& metadata);
  // Closes the last chunk, writes Data End, the summary and the footer, and renames the file into place.
  WriteSummary finish();

 private:
  struct Schema {
    std::string name, encoding, data;
    bool written = false;
  };
  struct Channel {
    std::uint16_t schema_id = 0;
    std::string topic, encoding;
    StringMap metadata;
    bool written = false;
    std::uint32_t next_sequence = 0;
    std::uint64_t messages = 0;
  };
  struct MetadataEntry {
    std::uint64_t offset = 0, length = 0;
    std::string name;
  };

  void write(std::string_view bytes);  // to the file, advancing the offset and the data-section CRC
  void flush_chunk();
  void fail(const char* what);

  std::string path_, tmp_path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;       // bytes written so far
  std::uint32_t data_crc_ = 0;     // CRC of every byte written before the Data End record
  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1
  std::vector<MetadataEntry> metadata_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // per channel
  // Whole file.
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  bool finished_ = false;
};

}  // namespace s2d::db::mcap
