#include "gltf/joint_name_table.h"

#include "hanim/humanoid.h"
#include "parser/metadata.h"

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
    const parser::FieldValue* value = parser::metadataValue(*n, "gltf-node");
    if (!value || value->strings.size() < 3) return;
    const auto& v = value->strings;
    const parser::Field* jn = n->field("name");
    const std::string hanimName = jn && !jn->value.strings.empty() ? jn->value.strings[0] : "";
    const bool mapped = v[1] != "none";
    out += quoted(v[0]) + " " + (mapped ? hanimName : std::string("-")) + "  # " + v[1] +
           (mapped && v[2] != v[0] ? " " + v[2] : "") + "\n";
  });
  return out;
}

}  // namespace hanim::gltf
