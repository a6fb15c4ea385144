// Each subcommand registers itself on the app; its callback stores the exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace hanim::cli {

// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitErrors = 1;      // the input has errors / the job failed
constexpr int kExitUnreadable = 2;  // the input could not be read at all, or bad usage

void addInfoCommand(CLI::App& app, int& exitCode);
void addConvertCommand(CLI::App& app, int& exitCode);

}  // namespace hanim::cli
