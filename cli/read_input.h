// How every verb reads its input files: VRML97 / X3D / glTF / GLB / VRM by content
// (gltf/read_any_scene.h) with the options the global flags set (`--allow-outside-folder`), so a
// flag given once applies to whatever the verb reads.
#pragma once

#include <string>

#include "gltf/read_gltf.h"
#include "parser/read.h"

namespace hanim::cli {

// The process's read options; main() sets them from the command line before any verb runs.
parser::ReadOptions& inputReadOptions();

parser::ReadResult readInput(const std::string& path);

}  // namespace hanim::cli
