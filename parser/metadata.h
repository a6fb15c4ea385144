// X3D metadata nodes on a node's `metadata` field, looked up by their `name`.
#pragma once

#include <string_view>

#include "parser/scene.h"

namespace hanim::parser {

// The `value` of the Metadata* node in `n`'s metadata field whose name is `name` (the node
// itself, or a direct member of a MetadataSet there); nullptr when there is none.
const FieldValue* metadataValue(const Node& n, std::string_view name);

}  // namespace hanim::parser
