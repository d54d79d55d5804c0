#include "db/interchange/mcap_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "db/interchange/mcap_crc.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db::mcap {

Writer::Writer(std::string path, WriterOptions options)
    : path_(std::move(path)), options_(std::move(options)) {
  tmp_path_ = path_ + ".tmp";
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (!file_) throw StoreError(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
  std::string head(kMagic);
  append_header(head, options_.profile, options_.library);
  write(head);
}

Writer::~Writer() {
  if (file_) std::fclose(file_);
  if (!finished_) std::remove(tmp_path_.c_str());
}

void Writer::fail(const char* what) {
  const int err = errno;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_path_.c_str());
  throw StoreError(fmt::format("{}: cannot {}: {}", path_, what, std::strerror(err)));
}

void Writer::write(std::string_view bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write");
  data_crc_ = mcap_crc32_update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(std::string name, std::string encoding, std::string data) {
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max() - 1)
    throw StoreError("MCAP: too many schemas");
  schemas_.push_back({std::move(name), std::move(encoding), std::move(data)});
  return static_cast<std::uint16_t>(schemas_.size());
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, std::string topic, std::string message_encoding,
                                  StringMap metadata) {
  if (schema_id == 0 || schema_id > schemas_.size())
    throw StoreError(fmt::format("MCAP: channel {} names schema {}, which was not added", topic, schema_id));
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max() - 1)
    throw StoreError("MCAP: too many channels");
  Channel c;
  c.schema_id = schema_id;
  c.topic = std::move(topic);
  c.encoding = std::move(message_encoding);
  c.metadata = std::move(metadata);
  channels_.push_back(std::move(c));
  return static_cast<std::uint16_t>(channels_.size());
}

void Writer::add_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                         std::string_view data) {
  if (channel_id == 0 || channel_id > channels_.size())
    throw StoreError(fmt::format("MCAP: message for channel {}, which was not added", channel_id));
  Channel& c = channels_[channel_id - 1];
  if (!c.written) {
    Schema& s = schemas_[c.schema_id - 1];
    if (!s.written) append_schema(chunk_, c.schema_id, s.name, s.encoding, s.data);
    s.written = true;
    append_channel(chunk_, channel_id, c.schema_id, c.topic, c.encoding, c.metadata);
    c.written = true;
  }
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  append_message(chunk_, channel_id, c.next_sequence++, log_time, publish_time, data);
  ++c.messages;
  chunk_start_ = chunk_has_messages_ ? std::min(chunk_start_, log_time) : log_time;
  chunk_end_ = chunk_has_messages_ ? std::max(chunk_end_, log_time) : log_time;
  chunk_has_messages_ = true;
  start_time_ = message_count_ ? std::min(start_time_, log_time) : log_time;
  end_time_ = message_count_ ? std::max(end_time_, log_time) : log_time;
  ++message_count_;
  if (chunk_.size() >= options_.chunk_bytes) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex ci;
  ci.message_start_time = chunk_has_messages_ ? chunk_start_ : 0;
  ci.message_end_time = chunk_has_messages_ ? chunk_end_ : 0;
  ci.chunk_start_offset = offset_;
  ci.compressed_size = ci.uncompressed_size = chunk_.size();
  std::string rec;
  rec.reserve(chunk_.size() + 64);
  ci.chunk_length = append_chunk(rec, ci.message_start_time, ci.message_end_time, chunk_, mcap_crc32(chunk_));
  const std::uint64_t index_start = offset_ + rec.size();
  for (const auto& [channel, entries] : chunk_index_) {
    ci.message_index_offsets.emplace_back(channel, index_start + (rec.size() - ci.chunk_length));
    append_message_index(rec, channel, entries);
  }
  ci.message_index_length = rec.size() - ci.chunk_length;
  write(rec);
  chunk_indexes_.push_back(std::move(ci));
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void Writer::add_metadata(std::string name, const StringMap& metadata) {
  std::string rec;
  const std::uint64_t length = append_metadata(rec, name, metadata);
  metadata_.push_back({offset_, length, std::move(name)});
  write(rec);
}

WriteSummary Writer::finish() {
  flush_chunk();
  std::string end;
  append_data_end(end, data_crc_);
  write(end);

  // The summary: each group's records, then where each group starts.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::pair<Op, std::pair<std::uint64_t, std::uint64_t>>> groups;  // opcode, (start, length)
  const auto group = [&](Op op, auto&& body) {
    const std::uint64_t start = summary.size();
    body();
    if (summary.size() > start) groups.push_back({op, {summary_start + start, summary.size() - start}});
  };
  group(Op::schema, [&] {
    for (std::size_t i = 0; i < schemas_.size(); ++i)
      if (schemas_[i].written)
        append_schema(summary, static_cast<std::uint16_t>(i + 1), schemas_[i].name, schemas_[i].encoding,
                      schemas_[i].data);
  });
  Statistics st;
  group(Op::channel, [&] {
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      const Channel& c = channels_[i];
      if (!c.written) continue;
      append_channel(summary, static_cast<std::uint16_t>(i + 1), c.schema_id, c.topic, c.encoding,
                     c.metadata);
      ++st.channel_count;
      st.channel_message_counts.emplace_back(static_cast<std::uint16_t>(i + 1), c.messages);
    }
  });
  st.message_count = message_count_;
  st.schema_count = static_cast<std::uint16_t>(
      std::count_if(schemas_.begin(), schemas_.end(), [](const Schema& s) { return s.written; }));
  st.metadata_count = static_cast<std::uint32_t>(metadata_.size());
  st.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  st.message_start_time = start_time_;
  st.message_end_time = end_time_;
  group(Op::statistics, [&] { append_statistics(summary, st); });
  group(Op::metadata_index, [&] {
    for (const auto& m : metadata_) append_metadata_index(summary, m.offset, m.length, m.name);
  });
  group(Op::chunk_index, [&] {
    for (const auto& c : chunk_indexes_) append_chunk_index(summary, c);
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, g] : groups) append_summary_offset(summary, op, g.first, g.second);
  // The summary CRC covers the summary, the summary offsets and the Footer up to its own CRC field.
  std::string footer;
  append_footer(footer, summary_start, summary_offset_start, 0);
  std::uint32_t crc = mcap_crc32(summary);
  crc = mcap_crc32_update(crc, footer.data(), kFooterLength - 4);
  footer.resize(kFooterLength - 4);
  for (int i = 0; i < 4; ++i) footer.push_back(static_cast<char>((crc >> (8 * i)) & 0xFFu));
  summary += footer;
  summary += kMagic;
  write(summary);

  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    fail("write");
  }
  file_ = nullptr;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) fail("rename the finished file into place");
  finished_ = true;
  return {message_count_, chunk_indexes_.size(), metadata_.size(), offset_};
}

}  // namespace s2d::db::mcap
