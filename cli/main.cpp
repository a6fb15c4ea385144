// The hanim command line: one program, one subcommand per job.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"hanim: open, animate and export H-Anim humanoids"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
