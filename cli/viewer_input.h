// What `hanim render` and `hanim view` share: reading the file, building its humanoid, and the
// starting pose (rest, then --pose). Only with the viewer (HANIM_HAVE_VIEWER).
#pragma once

#include <string>

#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "parser/scene.h"

namespace hanim::cli {

struct ViewerInput {
  parser::Scene scene;
  Humanoid humanoid;
  Pose pose;
  bool hadErrors = false;  // the file had errors the reader recovered from
};

// Reads `file` (diagnostics to stderr) and applies `poseFile` when not empty. Returns the exit
// code to stop with (kExitUnreadable, kExitErrors), or -1 to go on.
int loadViewerInput(const std::string& verb, const std::string& file, const std::string& poseFile,
                    ViewerInput& out);

}  // namespace hanim::cli
