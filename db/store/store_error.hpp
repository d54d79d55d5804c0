// Errors raised by the trial store. A file that cannot be used as given (missing, not an s2d store,
// a schema from a newer s2d) is a ConfigError; a failure while reading or writing a usable store is
// a StoreError. Both messages name the database file and what was being done.
#pragma once
#include <stdexcept>

#include "shared/core/error.hpp"

namespace s2d::db {

struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace s2d::db
