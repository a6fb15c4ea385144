// Building scenes by hand in tests: nodes, typed field values, PROTOs. Node type info comes
// from the node table when it knows the type, else from a small stand-in with the default
// containerField the test names.
#pragma once

#include <deque>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "parser/node_table.h"
#include "parser/scene.h"

namespace hanim::test {

using parser::FieldType;
using parser::FieldValue;
using parser::NodePtr;

inline std::string_view defaultContainer(std::string_view type) {
  if (type == "Box" || type == "Sphere" || type == "IndexedFaceSet") return "geometry";
  if (type == "Appearance") return "appearance";
  if (type == "Material") return "material";
  if (type == "Coordinate") return "coord";
  if (type == "MetadataString") return "metadata";
  if (type == "HAnimJoint") return "children";
  if (type == "HAnimSegment") return "children";
  return "children";
}

inline const parser::NodeTypeInfo* infoFor(std::string_view type, bool vrml97) {
  if (const parser::NodeTypeInfo* real = parser::findNodeType(type)) return real;
  static std::deque<std::string> names;
  static std::deque<parser::NodeTypeInfo> infos;
  for (const parser::NodeTypeInfo& i : infos)
    if (i.name == type) return &i;
  names.emplace_back(type);
  infos.push_back(
      parser::NodeTypeInfo{names.back(), "Test", 1, defaultContainer(type), {}, vrml97});
  return &infos.back();
}

// A built-in node. `vrml97` says whether the type exists in VRML97 (only used when the node
// table does not know the type).
inline NodePtr node(const std::string& type, const std::string& def = {}, bool vrml97 = true) {
  auto n = std::make_shared<parser::Node>();
  n->type = type;
  n->def = def;
  n->info = infoFor(type, vrml97);
  return n;
}

inline NodePtr unknownNode(const std::string& type, const std::string& def = {}) {
  auto n = std::make_shared<parser::Node>();
  n->type = type;
  n->def = def;
  n->unknownType = true;
  return n;
}

inline NodePtr instance(const parser::ProtoDecl& p, const std::string& def = {}) {
  auto n = std::make_shared<parser::Node>();
  n->type = p.name;
  n->def = def;
  n->proto = &p;
  return n;
}

inline FieldValue nums(FieldType t, std::initializer_list<double> v) {
  FieldValue f;
  f.type = t;
  f.numbers = v;
  return f;
}
inline FieldValue strs(FieldType t, std::initializer_list<std::string> v) {
  FieldValue f;
  f.type = t;
  f.strings = v;
  return f;
}
inline FieldValue kids(FieldType t, std::initializer_list<NodePtr> v) {
  FieldValue f;
  f.type = t;
  f.nodes = v;
  return f;
}
inline FieldValue raw(const std::string& text) {
  FieldValue f;
  f.type = FieldType::Unknown;
  f.raw = text;
  return f;
}

inline NodePtr set(NodePtr n, const std::string& name, FieldValue v) {
  n->fields.push_back(parser::Field{name, std::move(v), {}});
  return n;
}

inline parser::FieldDecl decl(parser::AccessType a, FieldType t, const std::string& name,
                              std::optional<FieldValue> v = std::nullopt) {
  parser::FieldDecl d;
  d.access = a;
  d.type = t;
  d.name = name;
  d.hasValue = v.has_value();
  if (v)
    d.value = std::move(*v);
  else
    d.value.type = t;
  return d;
}

inline void add(parser::Scene& s, parser::Statement st) {
  s.body.statements.push_back(std::move(st));
}

}  // namespace hanim::test
