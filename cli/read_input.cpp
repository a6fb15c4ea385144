#include "cli/read_input.h"

#include "gltf/read_any_scene.h"

namespace hanim::cli {

parser::ReadOptions& inputReadOptions() {
  static parser::ReadOptions options;
  return options;
}

parser::ReadResult readInput(const std::string& path) {
  gltf::GltfReadOptions options;
  options.read = inputReadOptions();
  return gltf::readAnyScene(path, options);
}

}  // namespace hanim::cli
