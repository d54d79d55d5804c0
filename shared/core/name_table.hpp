// One name per enumerator, in enumerator order: the single table an enum's text comes from and is
// parsed back with (the store, DDS, CSV and JSON keep strings; code keeps the enum).
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace s2d {

template <class E, std::size_t N>
class NameTable {
 public:
  constexpr explicit NameTable(std::array<std::string_view, N> names) : names_(names) {}
  // Names are string literals, so name(e).data() is null-terminated.
  constexpr const char* name(E e) const {
    const auto i = static_cast<std::size_t>(e);
    return i < N ? names_[i].data() : "?";
  }
  constexpr std::optional<E> parse(std::string_view s) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names_[i] == s) return static_cast<E>(i);
    return std::nullopt;
  }
  constexpr const std::array<std::string_view, N>& names() const { return names_; }
  static constexpr std::size_t size() { return N; }

 private:
  std::array<std::string_view, N> names_;
};

}  // namespace s2d
