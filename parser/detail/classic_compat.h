// Older spellings and types of built-in fields: VRML97 names X3D renamed (from the node table)
// and X3D 3.x fields that X3D 4.0 renamed or retyped (the node table holds 4.x only).
#pragma once

#include <optional>
#include <string_view>

#include "parser/field_type.h"

namespace hanim::parser::detail {

struct FileVersion {
  bool vrml97 = false;
  int major = 4;
};

// The X3D 4 name of `field` as spelled in a file of this version, or empty when unchanged.
std::string_view currentFieldName(std::string_view nodeType, std::string_view field, FileVersion v);
// The field's type in a file of this version when it differs from X3D 4's.
std::optional<FieldType> legacyFieldType(std::string_view nodeType, std::string_view x3dField,
                                         FileVersion v);

}  // namespace hanim::parser::detail
