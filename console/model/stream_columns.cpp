#include "console/model/stream_columns.hpp"

#include <stdexcept>

namespace s2d::console {

void StreamColumns::allocate(std::vector<Column> columns, std::size_t capacity) {
  columns_ = std::move(columns);
  std::size_t n_real = 0, n_int = 0;
  for (auto& c : columns_) c.slot = c.real ? n_real++ : n_int++;
  t_s_.assign(capacity, 0.0);
  reals_.assign(n_real, std::vector<float>(capacity));
  ints_.assign(n_int, std::vector<std::int16_t>(capacity));
  indexes_.clear();
  indexed_.store(false, std::memory_order_release);
  ready_.store(0, std::memory_order_release);
}

void StreamColumns::build_indexes() {
  const std::size_t n = ready();
  std::vector<plot::MinMaxIndex> ix;
  for (const auto& r : reals_) ix.push_back(plot::build_minmax_index(std::span<const float>(r.data(), n)));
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
  return {reals_[columns_[static_cast<std::size_t>(i)].slot].data(), ready()};
}

std::span<const std::int16_t> StreamColumns::integer(std::string_view name) const {
  const int i = find(name);
  if (i < 0 || columns_[static_cast<std::size_t>(i)].real)
    throw std::out_of_range("no integer column '" + std::string(name) + "'");
  return {ints_[columns_[static_cast<std::size_t>(i)].slot].data(), ready()};
}

std::size_t StreamColumns::bytes_allocated() const {
  std::size_t b = t_s_.capacity() * sizeof(double);
  for (const auto& r : reals_) b += r.capacity() * sizeof(float);
  for (const auto& i : ints_) b += i.capacity() * sizeof(std::int16_t);
  if (indexed_.load(std::memory_order_acquire))
    for (const auto& x : indexes_) b += x.bytes();
  return b;
}

std::size_t StreamColumns::raw_bytes(std::size_t rows) const {
  return rows * (sizeof(double) + reals_.size() * sizeof(float) + ints_.size() * 1);
}

}  // namespace s2d::console
