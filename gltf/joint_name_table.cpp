#include "gltf/joint_name_table.h"

#include "hanim/humanoid.h"

namespace hanim::gltf {
namespace {

std::string quoted(const std::string& s) {
  return s.empty() || s.find_first_of(" \t#\"") != std::string::npos ? "\"" + s + "\"" : s;
}

}  // namespace

std::string jointNameTable(const parser::Scene& scene) {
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

}  // namespace hanim::gltf
