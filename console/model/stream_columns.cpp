#include "console/model/stream_columns.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <stdexcept>

namespace s2d::console {

void ColumnArenaUnmap::operator()(std::byte* p) const {
  munmap(p, bytes);
}

void StreamColumns::allocate(std::vector<Column> columns, std::size_t capacity) {
  columns_ = std::move(columns);
  std::size_t n_real = 0, n_int = 0;
  for (auto& c : columns_) c.slot = c.real ? n_real++ : n_int++;
  capacity_ = capacity;
  // Each array starts on a 64-byte boundary; the mapping is whole huge pages.
  auto round = [](std::size_t b) { return (b + 63) / 64 * 64; };
  const std::size_t bytes = round(capacity * sizeof(double)) + n_real * round(capacity * sizeof(float)) +
                            n_int * round(capacity * sizeof(std::int16_t));
  constexpr std::size_t kHuge = 2u << 20;
  const std::size_t mapped = std::max<std::size_t>(kHuge, (bytes + kHuge - 1) / kHuge * kHuge);
  void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  madvise(p, mapped, MADV_HUGEPAGE);  // advice only: the kernel may keep 4 KiB pages
  arena_ = std::unique_ptr<std::byte, ColumnArenaUnmap>(static_cast<std::byte*>(p), ColumnArenaUnmap{mapped});
  std::byte* next = arena_.get();
  auto take = [&](std::size_t b) {
    std::byte* at = next;
    next += round(b);
    return at;
  };
  t_s_ = reinterpret_cast<double*>(take(capacity * sizeof(double)));
  reals_.clear();
  ints_.clear();
  for (std::size_t i = 0; i < n_real; ++i) reals_.push_back(reinterpret_cast<float*>(take(capacity * sizeof(float))));
  for (std::size_t i = 0; i < n_int; ++i)
    ints_.push_back(reinterpret_cast<std::int16_t*>(take(capacity * sizeof(std::int16_t))));
  indexes_.clear();
  indexed_.store(false, std::memory_order_release);
  ready_.store(0, std::memory_order_release);
}

void StreamColumns::build_indexes() {
  const std::size_t n = ready();
  std::vector<plot::MinMaxIndex> ix;
  for (const auto& r : reals_) ix.push_back(plot::build_minmax_index(std::span<const float>(r, n)));
  indexes_ = std::move(ix);
  indexed_.store(true, std::memory_order_release);
}

const plot::MinMaxIndex* StreamColumns::index(std::string_view name) const {
  if (!indexed_.load(std::memory_order_acquire)) return nullptr;
  const int i = find(name);
  if (i < 0 || !columns_[static_cast<std::size_t>(i)].real) return nullptr;
  return &indexes_[columns_[static_cast<std::size_t>(i)].slot];
}

int StreamColumns::find(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].name == name) return static_cast<int>(i);
  return -1;
}

bool StreamColumns::is_real(std::string_view name) const {
  const int i = find(name);
  if (i < 0) throw std::out_of_range("no column '" + std::string(name) + "'");
  return columns_[static_cast<std::size_t>(i)].real;
}

std::span<const float> StreamColumns::real(std::string_view name) const {
  const int i = find(name);
  if (i < 0 || !columns_[static_cast<std::size_t>(i)].real)
    throw std::out_of_range("no real column '" + std::string(name) + "'");
  return {reals_[columns_[static_cast<std::size_t>(i)].slot], ready()};
}

std::span<const std::int16_t> StreamColumns::integer(std::string_view name) const {
  const int i = find(name);
  if (i < 0 || columns_[static_cast<std::size_t>(i)].real)
    throw std::out_of_range("no integer column '" + std::string(name) + "'");
  return {ints_[columns_[static_cast<std::size_t>(i)].slot], ready()};
}

std::size_t StreamColumns::bytes_allocated() const {
  std::size_t b = capacity_ * (sizeof(double) + reals_.size() * sizeof(float) + ints_.size() * sizeof(std::int16_t));
  if (indexed_.load(std::memory_order_acquire))
    for (const auto& x : indexes_) b += x.bytes();
  return b;
}

std::size_t StreamColumns::raw_bytes(std::size_t rows) const {
  return rows * (sizeof(double) + reals_.size() * sizeof(float) + ints_.size() * 1);
}

}  // namespace s2d::console
