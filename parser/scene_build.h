// Building scene nodes in code (readers of other formats, generators, writers that add nodes):
// a node of a built-in type, typed fields, children.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "parser/scene.h"

namespace hanim::parser {

// A node of `type` (its NodeTypeInfo looked up) with an optional DEF.
NodePtr makeNode(std::string_view type, std::string def = {});

// Appends a field of `type` with an empty value and returns it.
Field& addField(Node& n, std::string name, FieldType type);

void setString(Node& n, std::string name, std::string value);
void setStrings(Node& n, std::string name, std::vector<std::string> values);
void setNumbers(Node& n, std::string name, FieldType type, std::initializer_list<double> values);
void setNumbers(Node& n, std::string name, FieldType type, std::vector<double> values);
void setBool(Node& n, std::string name, bool value);

// Appends `child` to the MFNode / SFNode field `field`, adding the field when absent.
void addChild(Node& parent, std::string_view field, NodePtr child);

}  // namespace hanim::parser
