#include "gltf/read_any_scene.h"

#include "parser/file_bytes.h"

namespace hanim::gltf {

parser::ReadResult readAnySceneFromMemory(std::string_view bytes, const std::string& name,
                                          const GltfReadOptions& options) {
  if (isGltf(bytes)) return readGltfFromMemory(bytes, name, options);
  return parser::readSceneFromMemory(bytes, name, options.read);
}

parser::ReadResult readFileWith(const std::string& path, const GltfReadOptions& options,
                                FromMemory fromMemory) {
  std::string bytes, error;
  if (!parser::readFileBytes(path, bytes, options.read.limits.maxFileBytes, error)) {
    parser::ReadResult r;
    r.scene.sourcePath = path;
    r.diagnostics.error("io", path, {}, error);
    return r;
  }
  return fromMemory(bytes, path, options);
}

parser::ReadResult readAnyScene(const std::string& path, const GltfReadOptions& options) {
  return readFileWith(path, options, &readAnySceneFromMemory);
}

}  // namespace hanim::gltf
