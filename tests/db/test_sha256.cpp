// SHA-256 against the FIPS 180-2 examples and against coreutils' sha256sum on lengths around the
// 55/56/64-byte padding boundaries.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "db/store/sha256.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

TEST(Sha256, FipsExamples) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, MatchesCoreutilsAcrossBlockBoundaries) {
  test::ScratchDir dir;
  std::mt19937 rng(7);
  for (std::size_t n : {1u, 54u, 55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 128u, 1000u}) {
    std::string data(n, '\0');
    for (auto& ch : data) ch = static_cast<char>(rng() & 0xff);
    const std::string path = dir.file("blob");
    test::write_text(path, data);
    std::FILE* p = popen(("sha256sum " + path).c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[65] = {};
    ASSERT_EQ(std::fread(buf, 1, 64, p), 64u);
    pclose(p);
    EXPECT_EQ(sha256_hex(data), std::string(buf)) << "length " << n;
  }
}

TEST(Sha256, IncrementalUpdatesEqualOneShot) {
  std::string data(300, 'x');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>(i * 7);
  Sha256 h;
  for (std::size_t i = 0; i < data.size(); i += 13) h.update(data.substr(i, 13));
  auto d = h.digest();
  std::string hex;
  for (auto b : d) hex += fmt::format("{:02x}", b);
  EXPECT_EQ(hex, sha256_hex(data));
}

}  // namespace
}  // namespace s2d::db
