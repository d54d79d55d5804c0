#include "console/app/blind_order.hpp"

#include <algorithm>

namespace s2d::console {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::vector<std::int64_t> blind_order(std::vector<std::int64_t> ids, std::string_view coder) {
  const std::uint64_t seed = fnv1a64(coder);
  const auto key = [seed](std::int64_t id) { return splitmix64(seed ^ static_cast<std::uint64_t>(id)); };
  std::sort(ids.begin(), ids.end(), [&](std::int64_t a, std::int64_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  return ids;
}

}  // namespace s2d::console
