// The hanim command line: one program, one subcommand per job.
#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hanim: open, animate and export H-Anim humanoids"};
  app.require_subcommand(1);
  int exitCode = hanim::cli::kExitOk;
  hanim::cli::addInfoCommand(app, exitCode);
  hanim::cli::addConvertCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : hanim::cli::kExitUnreadable;
  }
  return exitCode;
}
