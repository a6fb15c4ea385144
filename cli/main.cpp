// The hanim command line: one program, one subcommand per job (cmd_*.cpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>

#include "cli/commands.h"
#include "cli/read_input.h"

namespace hanim::cli {
std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace hanim::cli

int main(int argc, char** argv) {
  CLI::App app{"hanim: open, animate and export H-Anim humanoids"};
  app.require_subcommand(1);
  // Given before or after the verb (fallthrough), it applies to every file the verb reads.
  app.add_flag("--allow-outside-folder", hanim::cli::inputReadOptions().allowOutsideFolder,
               "Let EXTERNPROTO and Inline URLs leave the model's folder (absolute paths, '..', "
               "symlinks out of it); refused by default");
  app.add_option("--map", hanim::cli::inputOptions().mapFile,
                 "glTF / VRM input: a table of joint names to H-Anim names, looked up before the "
                 "built-in ones (`NODE HANIM` lines or a JSON object; see --print-map)");
  app.add_flag("--print-map", hanim::cli::inputOptions().printMap,
               "glTF / VRM input: print the joint name table applied (node name, H-Anim name, "
               "source) to standard output");
  app.fallthrough();
  int exitCode = hanim::cli::kExitOk;
  auto entries = hanim::cli::commandRegistry();
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return a.order != b.order ? a.order < b.order : std::string(a.name) < b.name;
  });
  for (const auto& e : entries) e.add(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : hanim::cli::kExitUnreadable;
  }
  return exitCode;
}
