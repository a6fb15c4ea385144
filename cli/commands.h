// Each subcommand lives in its own cmd_*.cpp and registers itself at start-up with
// HANIM_REGISTER_COMMAND, so adding a verb touches no other file. Its callback stores the exit
// code.
#pragma once

#include <CLI/CLI.hpp>

namespace hanim::cli {

// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitErrors = 1;      // the input has errors / the job failed
constexpr int kExitUnreadable = 2;  // the input could not be read at all, or bad usage

using AddCommand = void (*)(CLI::App& app, int& exitCode);

// Registered commands, in the order `hanim --help` lists them (by `order`, then name).
struct CommandEntry {
  int order;
  const char* name;
  AddCommand add;
};
std::vector<CommandEntry>& commandRegistry();

struct CommandRegistration {
  CommandRegistration(int order, const char* name, AddCommand add) {
    commandRegistry().push_back({order, name, add});
  }
};

#define HANIM_REGISTER_COMMAND(order, name, fn) \
  static ::hanim::cli::CommandRegistration hanim_register_##fn(order, name, fn)

}  // namespace hanim::cli
