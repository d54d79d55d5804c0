// SHA-256 (FIPS 180-4), small and dependency-free: it hash-chains the pre-registered predictions.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace s2d::db {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t n);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::array<std::uint8_t, 32> digest();  // finishes; the object must not be updated afterwards

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buf_{};
  std::size_t buf_len_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// Lower-case hex digest of `s`.
std::string sha256_hex(std::string_view s);

}  // namespace s2d::db
