// Built-in node types: every X3D 4.0 node (plus the 4.1 additions) with its fields, generated
// from the X3D Unified Object Model by scripts/gen_node_table.py into node_table_data.cpp.
#pragma once

#include <span>
#include <string_view>

#include "parser/field_type.h"

namespace hanim::parser {

struct FieldInfo {
  std::string_view name;
  FieldType type;
  AccessType access;
  std::string_view defaultValue;  // X3D XML attribute syntax; empty when the UOM gives none
};

struct NodeTypeInfo {
  std::string_view name;
  std::string_view component;       // "HAnim"
  int level;                        // component level
  std::string_view containerField;  // default containerField ("children", "geometry", ...)
  std::span<const FieldInfo> fields;
  bool inVrml97;  // the node type exists in VRML97

  // Field by its X3D name, or nullptr. Also matches set_X / X_changed for inputOutput X.
  const FieldInfo* findField(std::string_view fieldName) const;
};

// nullptr when the name is not a built-in node type.
const NodeTypeInfo* findNodeType(std::string_view name);
std::span<const NodeTypeInfo> allNodeTypes();

// VRML97 spellings of fields X3D renamed (Switch.choice -> children, LOD.level -> children,
// Collision.collide -> enabled). Returns the X3D name, or empty when not renamed.
std::string_view x3dNameOfVrml97Field(std::string_view nodeType, std::string_view vrmlField);
// The reverse, for the VRML97 writer; empty when not renamed.
std::string_view vrml97NameOfX3dField(std::string_view nodeType, std::string_view x3dField);

// Fields that browsers added to standard nodes and that real files use (H3D's
// FontStyle.renderType in BoxMan.x3d): unknown to X3D, so readers keep them raw with a warning
// instead of the unknown-field error.
bool isVendorField(std::string_view nodeType, std::string_view field);

}  // namespace hanim::parser
