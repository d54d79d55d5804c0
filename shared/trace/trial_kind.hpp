// The trial kinds (each is also the name of its course): the enum code branches on, and the one
// name table the CLI, the store, DDS and JSON spell them with.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "shared/core/name_table.hpp"

namespace s2d {

enum class TrialKind : std::uint8_t { e2e, line, corridor, stair };
inline constexpr NameTable<TrialKind, 4> kTrialKindNames{{"e2e", "line", "corridor", "stair"}};
inline const char* to_string(TrialKind k) { return kTrialKindNames.name(k); }
inline std::optional<TrialKind> parse_trial_kind(std::string_view s) { return kTrialKindNames.parse(s); }

}  // namespace s2d
