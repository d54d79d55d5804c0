// Small helpers shared by the s2d subcommands: validated option values with one-line errors.
#pragma once
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "console/cli/command_registry.hpp"

namespace s2d::cli {

inline void require_range(const char* option, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw UsageError(fmt::format("{} {} is outside the allowed range [{}, {}]", option, v, lo, hi));
}

inline void require_readable_file(const char* option, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw UsageError(fmt::format("{} {}: no such file", option, path));
}

// The folder an output file goes into must exist (we never create folders silently).
inline void require_writable_target(const char* option, const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw UsageError(fmt::format("{} {}: folder {} does not exist", option, path, parent.string()));
}

}  // namespace s2d::cli
