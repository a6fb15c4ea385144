// Builds generic scenes by hand for the hanim tests (no reader needed).
#pragma once

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "parser/scene.h"

namespace hanim::test {

using parser::FieldType;
using parser::NodePtr;

// N("HAnimJoint").def("j").str("name", "l_hip").num("center", FieldType::SFVec3f, {0, 1, 0})
struct N {
  NodePtr node;
  explicit N(std::string type, std::uint32_t line = 0) : node(std::make_shared<parser::Node>()) {
    node->type = std::move(type);
    node->loc = {line, 1};
  }
  N& def(std::string d) {
    node->def = std::move(d);
    return *this;
  }
  N& str(std::string name, std::string value) {
    parser::Field f{std::move(name), {}, {}};
    f.value.type = FieldType::SFString;
    f.value.strings.push_back(std::move(value));
    node->fields.push_back(std::move(f));
    return *this;
  }
  N& num(std::string name, FieldType t, std::initializer_list<double> v) {
    parser::Field f{std::move(name), {}, {}};
    f.value.type = t;
    f.value.numbers = v;
    node->fields.push_back(std::move(f));
    return *this;
  }
  N& vec(std::string name, double x, double y, double z) {
    return num(std::move(name), FieldType::SFVec3f, {x, y, z});
  }
  N& rot(std::string name, double x, double y, double z, double a) {
    return num(std::move(name), FieldType::SFRotation, {x, y, z, a});
  }
  N& kids(std::string name, std::vector<NodePtr> nodes) {
    parser::Field f{std::move(name), {}, {}};
    f.value.type = FieldType::MFNode;
    f.value.nodes = std::move(nodes);
    node->fields.push_back(std::move(f));
    return *this;
  }
  N& children(std::vector<NodePtr> nodes) { return kids("children", std::move(nodes)); }
  operator NodePtr() const { return node; }  // NOLINT: convenient in braced lists
};

inline parser::Scene sceneOf(std::vector<NodePtr> roots, std::string path = "test.x3d") {
  parser::Scene s;
  s.sourcePath = std::move(path);
  for (NodePtr& r : roots) s.body.statements.emplace_back(std::move(r));
  return s;
}

}  // namespace hanim::test
