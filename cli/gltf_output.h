// glTF / GLB / VRM outputs of `hanim export` and `hanim convert` (gltf/write_gltf.h): the
// output name's extension chooses (.glb, .gltf with its buffers embedded as data: URIs, .vrm =
// VRM 1.0, or VRM 0.x with --vrm0); the first humanoid of the input is written with its clips.
#pragma once

#include <string>
#include <string_view>

#include "cli/output_file.h"

namespace hanim::cli {

// .glb, .gltf or .vrm (any case).
bool isGltfOutputPath(const std::string& path);

struct GltfOutputOptions {
  bool vrm0 = false;  // .vrm as VRM 0.x
  bool json = false;  // print the report as JSON on standard output
};

// Reads `in`, writes `out` atomically (nothing on error); the exit code (kExitOk, kExitErrors
// for input errors and write failures, kExitUnreadable for an unreadable input). `verb` names
// the command in messages.
int writeGltfOutput(const std::string& in, const OutputPath& out, const GltfOutputOptions& options,
                    std::string_view verb);

}  // namespace hanim::cli
