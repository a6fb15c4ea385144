// hanim convert IN OUT: rewrite a scene in another encoding.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/diagnostics_output.h"
#include "parser/read.h"
#include "parser/write.h"

namespace hanim::cli {
namespace {

struct Opts {
  std::string in, out, to;
  bool force = false;
};

int run(const Opts& o) {
  std::optional<parser::Encoding> enc;
  if (!o.to.empty()) {
    enc = parser::encodingFromExtension("x." + o.to);
    if (!enc) {
      std::cerr << "hanim convert: error: --to must be x3d, x3dv or wrl, not '" << o.to << "'\n";
      return kExitUnreadable;
    }
  } else {
    enc = parser::encodingFromExtension(o.out);
    if (!enc) {
      std::cerr << "hanim convert: error: cannot tell the output encoding from '" << o.out
                << "': use a .x3d, .x3dv or .wrl name, or --to\n";
      return kExitUnreadable;
    }
  }
  if (o.out != "-" && !o.force && std::filesystem::exists(o.out)) {
    std::cerr << o.out << ": error: output file exists; use --force to overwrite it\n";
    return kExitErrors;
  }
  parser::ReadResult r = parser::readScene(o.in);
  printDiagnostics(r.diagnostics);
  if (!r.ok()) {
    std::cerr << o.in << ": error: not converted (" << r.diagnostics.errorCount() << " errors)\n";
    return r.scene.body.statements.empty() ? kExitUnreadable : kExitErrors;
  }
  parser::Diagnostics wd;
  bool ok = parser::writeSceneFile(r.scene, o.out, *enc, wd);
  printDiagnostics(wd);
  return ok ? kExitOk : kExitErrors;
}

void addConvertCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Rewrite a scene as X3D XML, X3D classic or VRML97 (by OUT's extension)");
  cmd->add_option("IN", opts->in, "Input file (- for stdin)")->required();
  cmd->add_option("OUT", opts->out, "Output file (.x3d .x3dv .wrl; - for stdout with --to)")
      ->required();
  cmd->add_option("--to", opts->to, "Output encoding: x3d, x3dv or wrl");
  cmd->add_flag("-f,--force", opts->force, "Overwrite an existing output file");
  cmd->callback([opts, &exitCode] { exitCode = run(*opts); });
}

HANIM_REGISTER_COMMAND(20, "convert", addConvertCommand);

}  // namespace
}  // namespace hanim::cli
