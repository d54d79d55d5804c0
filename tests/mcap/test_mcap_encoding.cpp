// The MCAP writer's pieces against known values: CRC-32 check values, record bytes worked out by hand
// from the MCAP spec's field tables, base64 (RFC 4648 test vectors) and JSON string escaping.
#include <gtest/gtest.h>

#include <string>

#include "db/interchange/export.hpp"
#include "db/interchange/mcap_crc.hpp"
#include "db/interchange/mcap_json.hpp"
#include "db/interchange/mcap_records.hpp"

namespace s2d::db {
namespace {

std::string hex(const std::string& bytes) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (const unsigned char c : bytes) {
    if (!s.empty()) s += ' ';
    s += d[c >> 4];
    s += d[c & 15];
  }
  return s;
}

TEST(McapCrc, StandardCheckValues) {
  EXPECT_EQ(mcap_crc32("123456789"), 0xCBF43926u);  // CRC-32/ISO-HDLC check value
  EXPECT_EQ(mcap_crc32(""), 0u);
  // python3 -c 'import zlib; print(hex(zlib.crc32(b"The quick brown fox jumps over the lazy dog")))'
  EXPECT_EQ(mcap_crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  // python3 -c 'import zlib; print(hex(zlib.crc32(b"a")))'
  EXPECT_EQ(mcap_crc32("a"), 0xE8B7BE43u);
}

TEST(McapCrc, IncrementalEqualsWholeAtEverySplit) {
  std::string s;
  for (int i = 0; i < 300; ++i) s.push_back(static_cast<char>((i * 37 + 11) & 0xFF));
  const std::uint32_t whole = mcap_crc32(s);
  for (std::size_t cut = 0; cut <= s.size(); ++cut) {
    const std::uint32_t a = mcap_crc32_update(0, s.data(), cut);
    ASSERT_EQ(mcap_crc32_update(a, s.data() + cut, s.size() - cut), whole) << "split at " << cut;
  }
}

TEST(McapRecords, HeaderMatchesTheSpecsWorkedBytes) {
  std::string out;
  EXPECT_EQ(mcap::append_header(out, "", "s2d"), 20u);
  EXPECT_EQ(hex(out), "01 0b 00 00 00 00 00 00 00 00 00 00 00 03 00 00 00 73 32 64");
}

TEST(McapRecords, FooterDataEndAndSummaryOffset) {
  std::string out;
  EXPECT_EQ(mcap::append_footer(out, 0x0102030405060708ull, 0x1112131415161718ull, 0xAABBCCDDu),
            mcap::kFooterLength);
  EXPECT_EQ(hex(out),
            "02 14 00 00 00 00 00 00 00 08 07 06 05 04 03 02 01 18 17 16 15 14 13 12 11 dd cc bb aa");
  out.clear();
  EXPECT_EQ(mcap::append_data_end(out, 0xCBF43926u), 13u);
  EXPECT_EQ(hex(out), "0f 04 00 00 00 00 00 00 00 26 39 f4 cb");
  out.clear();
  EXPECT_EQ(mcap::append_summary_offset(out, mcap::Op::chunk_index, 0x100, 0x22), 26u);
  EXPECT_EQ(hex(out), "0e 11 00 00 00 00 00 00 00 08 00 01 00 00 00 00 00 00 22 00 00 00 00 00 00 00");
}

TEST(McapRecords, MessageContentIs22BytesPlusData) {
  std::string out;
  EXPECT_EQ(mcap::append_message(out, 3, 7, 0x10, 0x20, "{}"), mcap::kMessageOverhead + 2);
  EXPECT_EQ(
      hex(out),
      "05 18 00 00 00 00 00 00 00 03 00 07 00 00 00 10 00 00 00 00 00 00 00 20 00 00 00 00 00 00 00 7b 7d");
}

TEST(McapRecords, MapLengthCountsBytesNotEntries) {
  std::string out;
  mcap::append_channel(out, 1, 2, "/t", "json", {{"a", "bc"}});
  // id 01 00, schema 02 00, topic (6), encoding (8), map: byte length 11 = 4+1 + 4+2, then the entry
  EXPECT_EQ(hex(out),
            "04 21 00 00 00 00 00 00 00 01 00 02 00 02 00 00 00 2f 74 04 00 00 00 6a 73 6f 6e "
            "0b 00 00 00 01 00 00 00 61 02 00 00 00 62 63");
  out.clear();
  mcap::append_message_index(out, 5, {{1, 2}, {3, 4}});
  EXPECT_EQ(
      hex(out),
      "07 26 00 00 00 00 00 00 00 05 00 20 00 00 00 "
      "01 00 00 00 00 00 00 00 02 00 00 00 00 00 00 00 03 00 00 00 00 00 00 00 04 00 00 00 00 00 00 00");
  out.clear();
  mcap::Statistics st;
  st.message_count = 2;
  st.schema_count = 1;
  st.channel_count = 1;
  st.chunk_count = 1;
  st.message_start_time = 5;
  st.message_end_time = 6;
  st.channel_message_counts = {{1, 2}};
  mcap::append_statistics(out, st);
  // 8 + 2 + 4 + 4 + 4 + 4 + 8 + 8 + (4 + 10) = 56 bytes of content; one Map<u16,u64> entry is 10 bytes
  EXPECT_EQ(hex(out),
            "0b 38 00 00 00 00 00 00 00 02 00 00 00 00 00 00 00 01 00 01 00 00 00 00 00 00 00 00 00 00 00 "
            "01 00 00 00 05 00 00 00 00 00 00 00 06 00 00 00 00 00 00 00 0a 00 00 00 01 00 02 00 00 00 00 00 "
            "00 00");
}

TEST(McapRecords, ChunkCarriesSizesCrcAndEmptyCompression) {
  std::string records;
  mcap::append_message(records, 1, 0, 9, 9, "x");
  std::string out;
  const auto n = mcap::append_chunk(out, 9, 9, records, mcap_crc32(records));
  EXPECT_EQ(n, 9u + 8 + 8 + 8 + 4 + 4 + 8 + records.size());
  EXPECT_EQ(out.substr(9 + 16, 8), std::string("\x20\0\0\0\0\0\0\0", 8));  // uncompressed_size 32
  const std::uint32_t crc = mcap_crc32(records);
  EXPECT_EQ(static_cast<unsigned char>(out[33]), crc & 0xFF);
  EXPECT_EQ(out.substr(37, 4), std::string("\0\0\0\0", 4));  // compression ""
  EXPECT_EQ(out.substr(41, 8), std::string("\x20\0\0\0\0\0\0\0", 8));
  EXPECT_EQ(out.substr(49), records);
}

TEST(McapRecords, SchemaIdZeroIsRefused) {
  std::string out;
  EXPECT_THROW(mcap::append_schema(out, 0, "s", "jsonschema", "{}"), std::invalid_argument);
}

TEST(McapJson, Base64Rfc4648Vectors) {
  const std::pair<const char*, const char*> v[] = {{"", ""},
                                                   {"f", "Zg=="},
                                                   {"fo", "Zm8="},
                                                   {"foo", "Zm9v"},
                                                   {"foob", "Zm9vYg=="},
                                                   {"fooba", "Zm9vYmE="},
                                                   {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, want] : v) {
    std::string out;
    const std::string s(in);
    mcap::append_base64(out, reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    EXPECT_EQ(out, want) << in;
  }
  const std::uint8_t high[] = {0xFF, 0xFE, 0xFD};
  std::string out;
  mcap::append_base64(out, high, 3);
  EXPECT_EQ(out, "//79");
}

TEST(McapJson, StringsAreEscaped) {
  std::string out;
  mcap::append_json_string(out, std::string("a\"b\\c\nd\te\x01", 10));
  EXPECT_EQ(out, R"("a\"b\\c\nd\te\u0001")");
  out.clear();
  mcap::append_json_time(out, 1700000000123456789ull);
  EXPECT_EQ(out, R"({"sec":1700000000,"nsec":123456789})");
}

TEST(McapTrial, LogTimeAndFileNames) {
  EXPECT_EQ(mcap_log_time_ns(1'700'000'000'000'000'000, 1.5), 1'700'000'001'500'000'000);
  EXPECT_EQ(mcap_log_time_ns(10, 0.0000000014), 11);  // rounded to the nanosecond
  EXPECT_EQ(mcap_trial_file_name(12, "stair/continuous/30Hz/0.30mps/m16"),
            "trial-000012_stair_continuous_30Hz_0.30mps_m16.mcap");
  EXPECT_EQ(mcap_trial_file_name(3, ""), "trial-000003.mcap");
}

}  // namespace
}  // namespace s2d::db
