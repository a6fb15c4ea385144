// The generated tables behind parser/node_table.h (parser/node_table_data.cpp).
#pragma once

#include <span>
#include <string_view>

#include "parser/node_table.h"

namespace hanim::parser::detail {

struct Vrml97Rename {
  std::string_view nodeType, vrml97Field, x3dField;
};

// Sorted by name (byte order); each node's fields are sorted by name too.
std::span<const NodeTypeInfo> builtinNodeTypes();
std::span<const Vrml97Rename> vrml97Renames();

}  // namespace hanim::parser::detail
