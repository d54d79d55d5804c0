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

// Adds the subcommand to `app` and sets its callback. Callbacks report bad input by throwing
// UsageError (or s2d::ConfigError); main prints one line and exits non-zero.
using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandRegistration {
  CommandRegistration(int order, CommandSetup setup);
};

struct RegisteredCommand {
  int order;
  CommandSetup setup;
};
const std::vector<RegisteredCommand>& registered_commands();

// Exit codes shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the command ran and reports a failed outcome
constexpr int kExitUsage = 2;    // bad command line or input file

// A value the user gave that cannot be used; the message names it.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A command's callback may set this to report a non-zero exit without an error message.
void set_exit_code(int code);
int exit_code();

}  // namespace s2d::cli
