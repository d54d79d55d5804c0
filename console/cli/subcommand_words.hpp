// A word where a subcommand must stand that names none (`s2d figurs`, `s2d db chek`): CLI11 would
// answer "A subcommand is required"; we say which word is wrong, suggest the nearest name and list them.
// With no word at all (`s2d stats`) we list the subcommands it needs.
#pragma once
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace s2d::cli {

// Edit distance with adjacent transpositions counted as one edit (optimal string alignment).
int edit_distance(const std::string& a, const std::string& b);

// Follows argv's leading words down `app`'s subcommands. The message for the first word that should
// name a subcommand and does not, or for words that end where a subcommand is required; nullopt when
// every such word names one (or an option comes first, which CLI11 then judges: --help, --version).
std::optional<std::string> unknown_subcommand_message(const CLI::App& app, int argc, const char* const* argv);

}  // namespace s2d::cli
