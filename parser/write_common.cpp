#include "parser/detail/write_common.h"

#include <cmath>
#include <string>
#include <vector>

#include "parser/node_table.h"

namespace hanim::parser::detail::writer {
namespace {

struct RefCounter {
  std::unordered_map<const Node*, int> refs;
  std::vector<const Node*> order;  // first references, so generated names are deterministic
  std::unordered_set<std::string> usedNames;

  void node(const NodePtr& n) {
    if (!n) return;
    if (refs[n.get()]++ > 0) return;  // children were counted at the first reference
    order.push_back(n.get());
    if (!n->def.empty()) usedNames.insert(n->def);
    for (const Field& f : n->fields)
      for (const NodePtr& c : f.value.nodes) node(c);
    for (const FieldDecl& f : n->userFields)
      for (const NodePtr& c : f.value.nodes) node(c);
  }
  void body(const Body& b) {
    for (const Statement& s : b.statements) {
      if (const NodePtr* n = std::get_if<NodePtr>(&s)) node(*n);
      if (const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&s)) {
        if (!*p) continue;
        body((*p)->body);
        for (const FieldDecl& f : (*p)->interface)
          for (const NodePtr& c : f.value.nodes) node(c);
      }
    }
  }
};

}  // namespace

DefNames::DefNames(const Scene& scene) {
  RefCounter counter;
  counter.body(scene.body);
  int next = 1;
  for (const Node* node : counter.order) {
    if (!node->def.empty()) {
      names_[node] = node->def;
    } else if (counter.refs[node] > 1) {
      std::string name;
      do name = "_shared" + std::to_string(next++);
      while (counter.usedNames.count(name));
      counter.usedNames.insert(name);
      names_[node] = name;
    }
  }
}

const std::string& DefNames::of(const Node& n) const {
  static const std::string kNone;
  auto it = names_.find(&n);
  return it == names_.end() ? (n.def.empty() ? kNone : n.def) : it->second;
}

const NodeTypeInfo* typeInfo(const Node& n) {
  if (n.info) return n.info;
  if (n.proto || n.unknownType) return nullptr;
  return findNodeType(n.type);
}

bool isProtoInstance(const Node& n, const Scope& scope) {
  if (n.proto) return true;
  if (n.info || n.unknownType) return false;
  return scope.protoNames.count(n.type) > 0;
}

void WriteContext::checkFinite(const FieldValue& v, std::string_view where, SourceLoc loc) {
  for (double x : v.numbers) {
    if (!std::isfinite(x)) {
      warn("non-finite-number", loc,
           std::string(where) + ": NaN or infinity cannot be written; written as 0");
      return;
    }
  }
}

void appendNumbers(std::string& out, const FieldValue& v, std::size_t first, std::size_t count) {
  for (std::size_t i = 0; i < count && first + i < v.numbers.size(); ++i) {
    if (i) out += ' ';
    out += formatNumber(v.numbers[first + i]);
  }
}

std::string x3dVersionFor(const Scene& scene, const WriteOptions& options) {
  if (!options.x3dVersion.empty()) return options.x3dVersion;
  if (scene.encoding != Encoding::Vrml97 && scene.version.size() >= 3 &&
      (scene.version[0] == '3' || scene.version[0] == '4') && scene.version[1] == '.')
    return scene.version;
  return "3.3";
}

}  // namespace hanim::parser::detail::writer
