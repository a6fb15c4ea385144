// TEMPORARY (branch writer): weak stand-ins for the node table until branch nodetable lands on
// main; the real, strong definitions replace these at link time. Delete when merging it.
#include "parser/node_table.h"

namespace hanim::parser {

__attribute__((weak)) const NodeTypeInfo* findNodeType(std::string_view) { return nullptr; }

__attribute__((weak)) std::string_view vrml97NameOfX3dField(std::string_view nodeType,
                                                            std::string_view x3dField) {
  if (nodeType == "Switch" && x3dField == "children") return "choice";
  if (nodeType == "LOD" && x3dField == "children") return "level";
  if (nodeType == "Collision" && x3dField == "enabled") return "collide";
  return {};
}

}  // namespace hanim::parser
