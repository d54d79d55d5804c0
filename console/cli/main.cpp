// `s2d`: the batch command-line tool. Subcommands register themselves (command_registry.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "console/cli/command_registry.hpp"
#include "console/cli/subcommand_words.hpp"
#include "shared/core/error.hpp"

int main(int argc, char** argv) {
  using namespace s2d::cli;
  CLI::App app{"s2d (Stop-to-Decide): simulated Go2 trials, navigation stack, trial store and analysis"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "s2d 0.1.0");
  CommandResult result;
  try {
    for (const auto& c : registered_commands()) c.setup(app, result);
    if (const auto wrong = unknown_subcommand_message(app, argc, argv)) {
      std::fprintf(stderr, "s2d: %s\n", wrong->c_str());
      return kExitUsage;
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line a user can act on, not CLI11's multi-line banner.
    std::fprintf(stderr, "s2d: %s (see --help)\n", e.what());
    return kExitUsage;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "s2d: %s\n", e.what());
    return kExitUsage;
  } catch (const s2d::ConfigError& e) {
    std::fprintf(stderr, "s2d: %s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "s2d: error: %s\n", e.what());
    return kExitFailure;
  }
  return result.exit_code;
}
