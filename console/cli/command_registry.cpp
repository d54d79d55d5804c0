#include "console/cli/command_registry.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace s2d::cli {
namespace {
std::vector<RegisteredCommand>& registry() {
  static std::vector<RegisteredCommand> r;
  return r;
}
}  // namespace

CommandRegistration::CommandRegistration(int order, CommandSetup setup) {
  registry().push_back({order, std::move(setup)});
}

std::vector<RegisteredCommand> registered_commands() {
  auto commands = registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (std::size_t i = 1; i < commands.size(); ++i) {
    if (commands[i].order == commands[i - 1].order)
      throw std::logic_error(fmt::format("two s2d commands share registration order {}", commands[i].order));
  }
  return commands;
}

}  // namespace s2d::cli
