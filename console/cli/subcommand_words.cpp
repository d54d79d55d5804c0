#include "console/cli/subcommand_words.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <vector>

namespace s2d::cli {

int edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

namespace {

std::string command_path(const CLI::App* app) {
  std::string path;
  for (const CLI::App* a = app; a != nullptr; a = a->get_parent()) {
    const std::string name = a->get_parent() == nullptr ? "s2d" : a->get_name();
    path = path.empty() ? name : name + " " + path;
  }
  return path;
}

std::string message(const CLI::App* at, const std::string& word, const std::vector<const CLI::App*>& subs) {
  std::vector<std::string> names;
  for (const CLI::App* s : subs) names.push_back(s->get_name());
  // The nearest name, if it is near enough to be a typo: at most half the word's letters edited.
  const std::string* nearest = nullptr;
  int best = 0;
  for (const auto& name : names) {
    const int d = edit_distance(word, name);
    if (nearest == nullptr || d < best) {
      nearest = &name;
      best = d;
    }
  }
  const int allowed = std::max<int>(1, static_cast<int>(word.size()) / 2);
  const std::string hint =
      nearest != nullptr && best <= allowed ? fmt::format("; did you mean '{}'?", *nearest) : ".";
  return fmt::format("'{}' is not a subcommand of {}{} Subcommands: {}", word, command_path(at), hint,
                     fmt::join(names, ", "));
}

}  // namespace

std::optional<std::string> unknown_subcommand_message(const CLI::App& app, int argc,
                                                      const char* const* argv) {
  const CLI::App* at = &app;
  for (int i = 1;; ++i) {
    const auto subs = at->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) return std::nullopt;
    if (i >= argc) {  // the words ran out where a subcommand is required
      if (at->get_require_subcommand_min() == 0) return std::nullopt;
      std::vector<std::string> names;
      for (const CLI::App* s : subs) names.push_back(s->get_name());
      return fmt::format("{} needs a subcommand: {}", command_path(at), fmt::join(names, ", "));
    }
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return std::nullopt;
    const CLI::App* next = nullptr;
    for (const CLI::App* s : subs)
      if (s->check_name(word)) next = s;
    if (next == nullptr) return message(at, word, subs);
    at = next;
  }
}

}  // namespace s2d::cli
