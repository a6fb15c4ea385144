#ifdef HANIM_HAVE_VIEWER
#include "cli/viewer_input.h"

#include <iostream>

#include "cli/commands.h"
#include "cli/diagnostics_output.h"
#include "cli/read_input.h"
#include "parser/read.h"
#include "viewer/pose_json.h"

namespace hanim::cli {

int loadViewerInput(const std::string& verb, const std::string& file, const std::string& poseFile,
                    ViewerInput& out) {
  parser::ReadResult read = readInput(file);
  printDiagnostics(read.diagnostics);
  if (read.scene.body.statements.empty() && read.diagnostics.hasErrors()) return kExitUnreadable;
  out.hadErrors = read.diagnostics.hasErrors();
  Result<Humanoid> built = buildHumanoid(read.scene);
  printDiagnostics(built.diagnostics);
  if (built.value.jointCount() == 0) {
    std::cerr << "hanim " << verb << ": error: " << file << " has no humanoid with joints\n";
    return kExitErrors;
  }
  out.hadErrors |= built.diagnostics.hasErrors();
  out.scene = std::move(read.scene);
  out.humanoid = std::move(built.value);
  out.pose = restPose(out.humanoid);
  if (!poseFile.empty()) {
    std::string error;
    std::vector<std::string> warnings;
    const bool ok = viewer::applyPoseFile(poseFile, out.humanoid, out.pose, error, &warnings);
    for (const std::string& w : warnings) std::cerr << poseFile << ": warning: " << w << '\n';
    if (!ok) {
      std::cerr << error << '\n';
      return kExitUnreadable;
    }
  }
  return -1;
}

}  // namespace hanim::cli
#endif  // HANIM_HAVE_VIEWER
