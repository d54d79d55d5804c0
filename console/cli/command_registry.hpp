// Each `s2d` subcommand lives in its own cmd_*.cpp and registers itself here at static-init time,
// so adding a command never means editing main.cpp.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace s2d::cli {

// Exit codes shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the command ran and reports a failed outcome
constexpr int kExitUsage = 2;    // bad command line or input file

// What a command's callback reports to main besides an exception: the process's exit code. main owns
// the one instance and returns its code once the command has run.
struct CommandResult {
  int exit_code = kExitOk;
};

// Adds the subcommand to `app` and sets its callback. Callbacks report bad input by throwing
// UsageError (or s2d::ConfigError), and a failed outcome without a message by setting
// `result.exit_code`; main prints one line and exits non-zero.
using CommandSetup = std::function<void(CLI::App& app, CommandResult& result)>;

// `order` places the command in `s2d --help`; no two commands may share one.
struct CommandRegistration {
  CommandRegistration(int order, CommandSetup setup);
};

struct RegisteredCommand {
  int order;
  CommandSetup setup;
};
// Every registered command by order; std::logic_error if two share an order.
std::vector<RegisteredCommand> registered_commands();

// A value the user gave that cannot be used; the message names it.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace s2d::cli
