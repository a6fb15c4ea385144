#include "cli/read_input.h"

#include <iostream>
#include <optional>

#include "anim/bvh_names.h"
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

std::string quoted(const std::string& s) {
  return s.empty() || s.find_first_of(" \t#\"") != std::string::npos ? "\"" + s + "\"" : s;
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
  if (inputOptions().printMap) std::cout << gltfNameMapText(r.scene);
  return r;
}

std::string gltfNameMapText(const parser::Scene& scene) {
  std::string out;
  parser::forEachNode(scene.body, [&](const parser::NodePtr& n) {
    if (hanimKind(*n) != HAnimKind::Joint) return;
    const parser::Field* md = n->field("metadata");
    if (!md || md->value.nodes.empty() || !md->value.nodes[0]) return;
    const parser::Node& m = *md->value.nodes[0];
    const parser::Field* name = m.field("name");
    const parser::Field* value = m.field("value");
    if (!name || name->value.strings.empty() || name->value.strings[0] != "gltf-node" || !value ||
        value->value.strings.size() < 3)
      return;
    const auto& v = value->value.strings;
    const parser::Field* jn = n->field("name");
    const std::string hanimName = jn && !jn->value.strings.empty() ? jn->value.strings[0] : "";
    const bool mapped = v[1] != "none";
    out += quoted(v[0]) + " " + (mapped ? hanimName : std::string("-")) + "  # " + v[1] +
           (mapped && v[2] != v[0] ? " " + v[2] : "") + "\n";
  });
  return out;
}

}  // namespace hanim::cli
