// The order a blind coder sees the trials in: shuffled per coder, the same in every session.
//   seed = FNV-1a 64 of the coder's name (UTF-8 bytes; offset basis 0xcbf29ce484222325, prime
//          0x100000001b3), never std::hash (which differs between libraries and runs);
//   key(trial) = splitmix64(seed XOR trial id) (Steele, Lea, Flood 2014: the increment
//          0x9e3779b97f4a7c15, then two xor-shift-multiply rounds);
//   the trials sorted by key (ties, which need a 64-bit collision, by id).
// Ranking by a keyed hash rather than a Fisher-Yates pass keeps every trial's place relative to the
// others when more trials are added to the store later: a coder's order only gains entries.
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

namespace s2d::console {

std::uint64_t fnv1a64(std::string_view bytes);
std::uint64_t splitmix64(std::uint64_t x);
std::vector<std::int64_t> blind_order(std::vector<std::int64_t> trial_ids, std::string_view coder);

}  // namespace s2d::console
