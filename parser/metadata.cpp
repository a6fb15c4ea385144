#include "parser/metadata.h"

namespace hanim::parser {
namespace {

const FieldValue* namedValue(const Node& md, std::string_view name) {
  const Field* nm = md.field("name");
  const Field* v = md.field("value");
  if (!nm || nm->value.strings.size() != 1 || nm->value.strings[0] != name || !v) return nullptr;
  return &v->value;
}

}  // namespace

const FieldValue* metadataValue(const Node& n, std::string_view name) {
  const Field* md = n.field("metadata");
  if (!md || md->value.nodes.empty() || !md->value.nodes[0]) return nullptr;
  const Node& m = *md->value.nodes[0];
  if (m.type == "MetadataSet") {
    if (const Field* members = m.field("value"))
      for (const NodePtr& e : members->value.nodes)
        if (e)
          if (const FieldValue* v = namedValue(*e, name)) return v;
    return nullptr;
  }
  return namedValue(m, name);
}

}  // namespace hanim::parser
