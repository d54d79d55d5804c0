// Errors raised at the project's boundaries (files, command lines, wire input).
// Each message names the file, the field or the value so a user can act on it.
#pragma once
#include <stdexcept>
#include <string>

namespace s2d {

// A configuration file or value that cannot be used as given.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace s2d
