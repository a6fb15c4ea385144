#include "parser/scene_build.h"

#include "parser/node_table.h"

namespace hanim::parser {

NodePtr makeNode(std::string_view type, std::string def) {
  auto n = std::make_shared<Node>();
  n->type = std::string(type);
  n->def = std::move(def);
  n->info = findNodeType(type);
  return n;
}

Field& addField(Node& n, std::string name, FieldType type) {
  Field f;
  f.name = std::move(name);
  f.value.type = type;
  n.fields.push_back(std::move(f));
  return n.fields.back();
}

void setString(Node& n, std::string name, std::string value) {
  addField(n, std::move(name), FieldType::SFString).value.strings.push_back(std::move(value));
}

void setStrings(Node& n, std::string name, std::vector<std::string> values) {
  addField(n, std::move(name), FieldType::MFString).value.strings = std::move(values);
}

void setNumbers(Node& n, std::string name, FieldType type, std::initializer_list<double> values) {
  addField(n, std::move(name), type).value.numbers = values;
}

void setNumbers(Node& n, std::string name, FieldType type, std::vector<double> values) {
  addField(n, std::move(name), type).value.numbers = std::move(values);
}

void setBool(Node& n, std::string name, bool value) {
  addField(n, std::move(name), FieldType::SFBool).value.numbers.push_back(value ? 1 : 0);
}

void addChild(Node& parent, std::string_view field, NodePtr child) {
  if (Field* f = parent.field(field)) {
    f->value.nodes.push_back(std::move(child));
    return;
  }
  const NodeTypeInfo* info = parent.info;
  const FieldInfo* fi = info ? info->findField(field) : nullptr;
  const FieldType type = fi ? fi->type : FieldType::MFNode;
  addField(parent, std::string(field), type).value.nodes.push_back(std::move(child));
}

}  // namespace hanim::parser
