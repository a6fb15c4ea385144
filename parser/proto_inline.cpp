#include "parser/proto_inline.h"

#include <unordered_set>

#include "parser/node_table.h"

namespace hanim::parser {
namespace proto_inline_impl {

const ProtoDecl* bodyOf(const ProtoDecl* p) {
  if (!p) return nullptr;
  return p->external ? p->resolved.get() : p;
}

// The interface field a ROUTE names: the exact name, else set_X / X_changed as X.
const FieldDecl* routedField(const ProtoDecl& decl, std::string_view field) {
  if (const FieldDecl* f = decl.findField(field)) return f;
  if (field.starts_with("set_")) field.remove_prefix(4);
  if (field.ends_with("_changed")) field.remove_suffix(8);
  return decl.findField(field);
}

bool hasInitialValue(AccessType a) {
  return a == AccessType::InitializeOnly || a == AccessType::InputOutput;
}

// Gives `node` the value `v` for `name`: a Script / shader user field, else a field.
void setField(Node& node, const std::string& name, const FieldValue& v, SourceLoc loc) {
  for (FieldDecl& f : node.userFields)
    if (f.name == name) {
      f.value = v;
      f.hasValue = true;
      return;
    }
  if (Field* f = node.field(name)) {
    f->value = v;
    return;
  }
  node.fields.push_back(Field{name, v, loc});
}

class Inliner {
 public:
  Inliner(Scene& scene, Diagnostics& diags) : scene_(scene), diags_(diags) {}

  InlineReport run() {
    forEachNode(scene_.body, [&](const NodePtr& n) {
      if (!n->def.empty()) defs_.insert(n->def);
    });
    for (std::size_t i = 0; i < scene_.body.statements.size(); ++i) {
      const NodePtr* slot = std::get_if<NodePtr>(&scene_.body.statements[i]);
      if (!slot || !*slot) continue;
      // A copy: inlining appends ROUTEs to the statements, which may move them.
      NodePtr node = *slot;
      const bool wasInstance = node->proto != nullptr;
      process(node, 0);
      scene_.body.statements[i] = node;
      if (!node && wasInstance) {
        scene_.body.statements.erase(scene_.body.statements.begin() + static_cast<long>(i));
        --i;
      }
    }
    placeHidden();
    removeUnusedDecls();
    return std::move(report_);
  }

 private:
  Scene& scene_;
  Diagnostics& diags_;
  InlineReport report_;
  std::unordered_set<std::string> defs_;
  std::unordered_map<const Node*, NodePtr> replaced_;  // instance -> first body node
  std::unordered_set<const Node*> done_;
  std::vector<NodePtr> hidden_;  // body nodes after the first
  std::unordered_set<const ProtoDecl*> inlined_;
  std::unordered_map<std::string, int> counters_;

  std::string uniqueDef(const std::string& base) {
    std::string name = base;
    for (int k = 2; defs_.count(name); ++k) name = base + "_" + std::to_string(k);
    defs_.insert(name);
    return name;
  }

  void warn(std::string code, const Node& n, std::string msg) {
    diags_.warning(std::move(code), scene_.sourcePath, n.loc, std::move(msg));
  }

  void processList(std::vector<NodePtr>& nodes, int depth) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!nodes[i]) continue;
      const bool wasInstance = nodes[i]->proto != nullptr;
      process(nodes[i], depth);
      if (!nodes[i] && wasInstance) {
        nodes.erase(nodes.begin() + static_cast<long>(i));
        --i;
      }
    }
  }

  void process(NodePtr& slot, int depth) {
    if (!slot) return;
    Node* n = slot.get();
    if (auto it = replaced_.find(n); it != replaced_.end()) {
      slot = it->second;
      return;
    }
    if (!done_.insert(n).second) return;
    // The instance's own field values first: they are copied into the body.
    for (Field& f : n->fields) processList(f.value.nodes, depth);
    for (FieldDecl& f : n->userFields) processList(f.value.nodes, depth);
    if (!n->proto) return;
    const ProtoDecl* body = bodyOf(n->proto);
    if (!body) {
      warn("proto-not-inlined", *n,
           "EXTERNPROTO " + n->proto->name +
               " was not read from a local file, so its instance stays a PROTO instance");
      return;
    }
    if (depth >= 64) {
      warn("proto-inline-depth", *n,
           "PROTO " + n->proto->name + " is nested more than 64 levels deep; not inlined");
      return;
    }
    NodePtr first = instantiate(slot, *n->proto, *body, depth);
    replaced_[n] = first;
    slot = first;
  }

  NodePtr instantiate(const NodePtr& instPtr, const ProtoDecl& decl, const ProtoDecl& body,
                      int depth) {
    const Node& inst = *instPtr;
    if (inlined_.insert(&decl).second) report_.protos.push_back(decl.name);
    ++report_.instances;
    const std::string prefix =
        inst.def.empty() ? decl.name + std::to_string(++counters_[decl.name]) : inst.def;

    std::unordered_map<const Node*, NodePtr> copies;
    std::vector<NodePtr> roots;
    for (const Statement& s : body.body.statements)
      if (const NodePtr* n = std::get_if<NodePtr>(&s); n && *n)
        roots.push_back(cloneNode(*n, copies));

    // New DEF names, in document order so that a name used twice maps to its first node.
    std::unordered_map<std::string, std::string> defMap;
    std::vector<Node*> order;
    std::unordered_set<const Node*> seenCopies;
    for (const NodePtr& r : roots)
      forEachNode(Body{std::vector<Statement>{r}}, [&](const NodePtr& c) {
        if (seenCopies.insert(c.get()).second) order.push_back(c.get());
      });
    for (Node* c : order)
      if (!c->def.empty()) {
        std::string fresh = uniqueDef(prefix + "_" + c->def);
        defMap.emplace(c->def, fresh);
        c->def = fresh;
      }

    // IS: values in, and which body fields each interface field reaches.
    std::unordered_map<std::string, std::vector<std::pair<Node*, std::string>>> conn;
    for (Node* c : order) {
      for (const IsConnection& is : c->is) {
        const FieldDecl* fd = decl.findField(is.protoField);
        const FieldDecl* bd = body.findField(is.protoField);
        if (!fd) fd = bd;
        if (!fd) continue;
        conn[fd->name].push_back({c, is.nodeField});
        if (!hasInitialValue(fd->access)) continue;
        if (const Field* given = inst.field(fd->name))
          setField(*c, is.nodeField, given->value, is.loc);
        else if (fd->hasValue)
          setField(*c, is.nodeField, fd->value, is.loc);
        else if (bd && bd->hasValue)
          setField(*c, is.nodeField, bd->value, is.loc);
      }
      c->is.clear();
    }

    // The body's ROUTEs, renamed.
    for (const Statement& s : body.body.statements)
      if (const Route* r = std::get_if<Route>(&s)) {
        auto from = defMap.find(r->fromNode), to = defMap.find(r->toNode);
        if (from == defMap.end() || to == defMap.end()) continue;
        Route copy = *r;
        copy.fromNode = from->second;
        copy.toNode = to->second;
        scene_.body.statements.emplace_back(std::move(copy));
      }

    if (roots.empty()) {
      warn("proto-empty-body", inst, "PROTO " + decl.name + " has an empty body");
    } else if (!inst.def.empty() && roots.front()->def.empty()) {
      roots.front()->def = inst.def;
    }
    redirectRoutes(inst, decl, conn, prefix);

    for (std::size_t i = 1; i < roots.size(); ++i) hidden_.push_back(roots[i]);
    // Instances inside the copy: one level deeper.
    for (NodePtr& r : roots) process(r, depth + 1);
    return roots.empty() ? nullptr : roots.front();
  }

  // Scene ROUTEs from / to an interface field of the instance go to the connected body fields.
  void redirectRoutes(
      const Node& inst, const ProtoDecl& decl,
      std::unordered_map<std::string, std::vector<std::pair<Node*, std::string>>>& conn,
      const std::string& prefix) {
    if (inst.def.empty()) return;
    auto& st = scene_.body.statements;
    for (int side = 0; side < 2; ++side)
      for (std::size_t i = 0; i < st.size(); ++i) {
        Route* r = std::get_if<Route>(&st[i]);
        if (!r) continue;
        std::string& nodeName = side == 0 ? r->fromNode : r->toNode;
        std::string& fieldName = side == 0 ? r->fromField : r->toField;
        if (nodeName != inst.def) continue;
        // After the first body node took the instance's DEF, only interface fields redirect.
        const FieldDecl* fd = routedField(decl, fieldName);
        if (!fd && bodyOf(&decl)) fd = routedField(*bodyOf(&decl), fieldName);
        if (!fd) continue;
        auto it = conn.find(fd->name);
        if (it == conn.end() || it->second.empty()) {
          diags_.warning("proto-route-unconnected", scene_.sourcePath, r->loc,
                         "ROUTE " + r->fromNode + "." + r->fromField + " TO " + r->toNode + "." +
                             r->toField + ": no node of PROTO " + decl.name + "'s body is IS '" +
                             fd->name + "'; the ROUTE is dropped");
          st.erase(st.begin() + static_cast<long>(i));
          --i;
          continue;
        }
        Route base = *r;
        std::vector<Route> out;
        for (auto& [node, field] : it->second) {
          if (node->def.empty()) node->def = uniqueDef(prefix + "_" + node->type);
          Route copy = base;
          (side == 0 ? copy.fromNode : copy.toNode) = node->def;
          (side == 0 ? copy.fromField : copy.toField) = field;
          out.push_back(std::move(copy));
        }
        st[i] = std::move(out.front());
        for (std::size_t k = 1; k < out.size(); ++k)
          st.insert(st.begin() + static_cast<long>(i + k), std::move(out[k]));
        i += out.size() - 1;
      }
  }

  // Body nodes after the first run but are not rendered: a Switch choosing none of them. ROUTEs
  // naming them move after it (a ROUTE names a DEF written before it).
  void placeHidden() {
    if (hidden_.empty()) return;
    std::unordered_set<std::string> names;
    for (const NodePtr& h : hidden_)
      forEachNode(Body{std::vector<Statement>{h}}, [&](const NodePtr& n) {
        if (!n->def.empty()) names.insert(n->def);
      });
    auto sw = std::make_shared<Node>();
    sw->type = "Switch";
    sw->info = findNodeType("Switch");
    Field children{"children", {}, {}};
    children.value.type = FieldType::MFNode;
    children.value.nodes = hidden_;
    sw->fields.push_back(std::move(children));
    auto& st = scene_.body.statements;
    std::vector<Statement> moved;
    for (std::size_t i = 0; i < st.size(); ++i)
      if (const Route* r = std::get_if<Route>(&st[i]);
          r && (names.count(r->fromNode) || names.count(r->toNode))) {
        moved.push_back(std::move(st[i]));
        st.erase(st.begin() + static_cast<long>(i));
        --i;
      }
    st.emplace_back(sw);
    for (Statement& s : moved) st.push_back(std::move(s));
  }

  void removeUnusedDecls() {
    std::unordered_set<const ProtoDecl*> used;
    forEachNode(scene_.body, [&](const NodePtr& n) {
      if (n->proto) used.insert(n->proto);
    });
    auto& st = scene_.body.statements;
    for (std::size_t i = 0; i < st.size(); ++i) {
      const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&st[i]);
      if (!p || !*p || !inlined_.count(p->get()) || used.count(p->get())) continue;
      report_.declsRemoved.push_back((*p)->name);
      st.erase(st.begin() + static_cast<long>(i));
      --i;
    }
  }
};

}  // namespace proto_inline_impl

NodePtr cloneNode(const NodePtr& node, std::unordered_map<const Node*, NodePtr>& copies) {
  if (!node) return nullptr;
  if (auto it = copies.find(node.get()); it != copies.end()) return it->second;
  auto copy = std::make_shared<Node>(*node);
  copies.emplace(node.get(), copy);
  for (Field& f : copy->fields)
    for (NodePtr& c : f.value.nodes) c = cloneNode(c, copies);
  for (FieldDecl& f : copy->userFields)
    for (NodePtr& c : f.value.nodes) c = cloneNode(c, copies);
  return copy;
}

InlineReport inlineProtoInstances(Scene& scene, Diagnostics& diagnostics) {
  return proto_inline_impl::Inliner(scene, diagnostics).run();
}

}  // namespace hanim::parser
