#include "cli/read_input.h"

#include <iostream>
#include <optional>

#include "anim/bvh_names.h"
#include "gltf/joint_name_table.h"
#include "gltf/read_any_scene.h"
#include "hanim/humanoid.h"

namespace hanim::cli {

InputOptions& inputOptions() {
  static InputOptions options;
  return options;
}

parser::ReadOptions& inputReadOptions() { return inputOptions().read; }

namespace {

// The --map table, read once per process.
const anim::BvhNameMapResult* userNameMap() {
  static std::optional<anim::BvhNameMapResult> table;
  if (inputOptions().mapFile.empty()) return nullptr;
  if (!table) table = anim::readBvhNameMapFile(inputOptions().mapFile);
  return &*table;
}

}  // namespace

parser::ReadResult readInput(const std::string& path) {
  gltf::GltfReadOptions options;
  options.read = inputReadOptions();
  const anim::BvhNameMapResult* map = userNameMap();
  if (map && map->ok()) options.names = &map->map;
  parser::ReadResult r = gltf::readAnyScene(path, options);
  if (map && !map->diagnostics.empty()) {
    parser::Diagnostics all = map->diagnostics;
    all.append(r.diagnostics);
    r.diagnostics = all;
  }
  if (inputOptions().printMap) std::cout << gltf::jointNameTable(r.scene);
  return r;
}

}  // namespace hanim::cli
