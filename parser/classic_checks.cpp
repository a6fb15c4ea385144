// Checks made once a scope is complete: forward USE, ROUTE endpoints, IS connections, PROTO
// instantiation depth.
#include <algorithm>
#include <functional>

#include "parser/detail/classic_parser.h"

namespace hanim::parser::detail {
namespace {

std::string locText(SourceLoc l) { return std::to_string(l.line) + ":" + std::to_string(l.column); }

struct EventField {
  FieldType type = FieldType::Unknown;
  AccessType access = AccessType::InputOutput;
  bool found = false;
};

// A field of a built-in node as ROUTE/IS see it: set_x is inputOnly, x_changed outputOnly.
EventField builtinField(const NodeTypeInfo& info, std::string_view name, FileVersion v) {
  std::string_view prefix, base = name, suffix;
  if (name.starts_with("set_")) {
    prefix = "set_";
    base = name.substr(4);
  } else if (name.ends_with("_changed")) {
    suffix = "_changed";
    base = name.substr(0, name.size() - 8);
  }
  std::string renamed;
  std::string_view r = currentFieldName(info.name, base, v);
  if (!r.empty()) {
    renamed = std::string(prefix) + std::string(r) + std::string(suffix);
    name = renamed;
  }
  const FieldInfo* fi = info.findField(name);
  if (!fi) return {};
  EventField f{legacyFieldType(info.name, fi->name, v).value_or(fi->type), fi->access, true};
  if (fi->name != name) f.access = prefix.empty() ? AccessType::OutputOnly : AccessType::InputOnly;
  return f;
}

// A declared field (PROTO interface, Script field) as ROUTE sees it; set_x / x_changed name
// the events of an inputOutput x.
EventField declaredField(const std::vector<FieldDecl>& decls, std::string_view name) {
  for (const FieldDecl& d : decls)
    if (d.name == name) return {d.type, d.access, true};
  std::string_view base;
  AccessType access;
  if (name.starts_with("set_")) {
    base = name.substr(4);
    access = AccessType::InputOnly;
  } else if (name.ends_with("_changed")) {
    base = name.substr(0, name.size() - 8);
    access = AccessType::OutputOnly;
  } else {
    return {};
  }
  for (const FieldDecl& d : decls)
    if (d.name == base && d.access == AccessType::InputOutput) return {d.type, access, true};
  return {};
}

}  // namespace

void ClassicParser::checkIs(const Token& fieldTok, FieldType type, AccessType access,
                            const Token& protoTok) {
  const ProtoDecl* proto = scope().proto;
  const FieldDecl* fd = proto->findField(protoTok.text);
  if (!fd) {
    error("is-unknown-field", protoTok.loc,
          "PROTO " + proto->name + " has no interface field '" + std::string(protoTok.text) + "'");
    return;
  }
  if (type != FieldType::Unknown && fd->type != FieldType::Unknown && fd->type != type) {
    error("is-type-mismatch", fieldTok.loc,
          "'" + std::string(fieldTok.text) + "' is " + std::string(fieldTypeName(type)) +
              " but the interface field '" + fd->name + "' (" + locText(fd->loc) + ") is " +
              std::string(fieldTypeName(fd->type)));
    return;
  }
  // An inputOutput node field accepts any interface field; otherwise the access must match.
  if (access != AccessType::InputOutput && fd->access != access) {
    auto word = [&](AccessType a) {
      return std::string(x3d_ ? accessTypeName(a) : vrml97AccessTypeName(a));
    };
    error("is-access-mismatch", fieldTok.loc,
          "'" + std::string(fieldTok.text) + "' is " + word(access) +
              " and cannot be connected to the " + word(fd->access) + " interface field '" +
              fd->name + "' (" + locText(fd->loc) + ")");
  }
}

void ClassicParser::finishScope(Scope& s) {
  for (auto& [name, uses] : s.forward) {
    const bool imported = s.imported.count(name) > 0;
    for (ForwardUse& fu : uses) {
      // Kept as the XML reader keeps it, so that nothing is lost: one stand-in per name with no
      // type and the name as DEF, which the writers write back as USE.
      if (&fu != &uses.front()) {
        s.resolved[fu.placeholder.get()] = uses.front().placeholder;
      } else {
        fu.placeholder->type.clear();
        fu.placeholder->def = fu.name;
      }
      if (imported)
        warning("use-imported", fu.loc,
                "USE " + fu.name + " refers to an IMPORTed node, resolved only at run time");
      else
        error("undefined-use", fu.loc,
              "USE " + fu.name + ": no node named '" + fu.name + "' is DEFined" +
                  (s.proto ? " in the body of PROTO " + s.proto->name : std::string()));
    }
  }
  s.forward.clear();
  if (s.hasForward) replacePlaceholders(s);
  for (const PendingRoute& pr : s.routes) checkRoute(s, pr);
}

void ClassicParser::replacePlaceholders(Scope& s) {
  std::unordered_set<const Node*> seen;
  std::vector<Node*> stack;
  // Replaces resolved placeholders, drops unresolved ones, queues the real children.
  auto fix = [&](std::vector<NodePtr>& nodes) {
    for (std::size_t i = 0; i < nodes.size();) {
      if (auto it = s.resolved.find(nodes[i].get()); it != s.resolved.end()) {
        nodes[i] = it->second;
      } else if (s.dropped.count(nodes[i].get())) {
        nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      if (nodes[i] && seen.insert(nodes[i].get()).second) stack.push_back(nodes[i].get());
      ++i;
    }
  };
  auto drain = [&]() {
    while (!stack.empty()) {
      Node* n = stack.back();
      stack.pop_back();
      for (Field& f : n->fields) fix(f.value.nodes);
      for (FieldDecl& f : n->userFields) fix(f.value.nodes);
    }
  };
  auto& st = s.body->statements;
  for (std::size_t i = 0; i < st.size();) {
    if (NodePtr* np = std::get_if<NodePtr>(&st[i])) {
      std::vector<NodePtr> one{*np};
      fix(one);
      if (one.empty()) {
        st.erase(st.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      *np = one[0];
    } else if (auto* pp = std::get_if<std::shared_ptr<ProtoDecl>>(&st[i])) {
      for (FieldDecl& d : (*pp)->interface) fix(d.value.nodes);
    }
    drain();
    ++i;
  }
  if (s.resolved.empty()) return;
  // A forward USE can close a cycle (A contains USE B, B contains A): find and cut it.
  std::unordered_map<const Node*, int> color;  // 1 = on the path, 2 = done
  for (const Node* start : seen) {
    if (color[start]) continue;
    struct Frame {
      Node* node;
      std::size_t field, index;
    };
    std::vector<Frame> path{{const_cast<Node*>(start), 0, 0}};
    color[start] = 1;
    while (!path.empty()) {
      Frame& fr = path.back();
      if (fr.field >= fr.node->fields.size()) {
        color[fr.node] = 2;
        path.pop_back();
        continue;
      }
      auto& nodes = fr.node->fields[fr.field].value.nodes;
      if (fr.index >= nodes.size()) {
        ++fr.field;
        fr.index = 0;
        continue;
      }
      Node* c = nodes[fr.index].get();
      if (!c) {  // a NULL slot of an MFNode list
        ++fr.index;
        continue;
      }
      int& cc = color[c];
      if (cc == 1) {
        error("use-cycle", fr.node->fields[fr.field].loc,
              "a USE here makes " + (c->def.empty() ? c->type : "DEF " + c->def) +
                  " contain itself; the USE is dropped");
        nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(fr.index));
        continue;
      }
      ++fr.index;
      if (cc == 0) {
        cc = 1;
        path.push_back({c, 0, 0});
      }
    }
  }
}

void ClassicParser::checkRoute(Scope& s, const PendingRoute& pr) {
  auto endpoint = [&](const std::string& nodeName, SourceLoc nodeLoc, const std::string& field,
                      SourceLoc fieldLoc, bool from, EventField& out) {
    auto it = s.defs.find(std::string_view(nodeName));
    if (it == s.defs.end()) {
      if (s.imported.count(std::string_view(nodeName))) return;
      // A warning, as in the XML reader: the scene is complete, only this ROUTE cannot connect.
      warning("route-unknown-node", nodeLoc,
              "ROUTE: no node named '" + nodeName + "'" +
                  (s.proto ? " in the body of PROTO " + s.proto->name : std::string()));
      return;
    }
    const Node& n = *it->second;
    if (staticOf_.count(&n)) {
      error("static-group-route", nodeLoc,
            "ROUTE: '" + nodeName +
                "' is inside a StaticGroup, whose content sends and "
                "receives no events");
      return;
    }
    if (n.unknownType) {
      warning("route-unresolved", nodeLoc,
              "ROUTE: '" + nodeName + "' is of the unknown type " + n.type + "; its field '" +
                  field + "' cannot be checked");
      return;
    }
    if (n.proto) {
      out = declaredField(n.proto->interface, field);
    } else if (n.info) {
      out = builtinField(*n.info, field, version());
    }
    if (!out.found) out = declaredField(n.userFields, field);
    if (!out.found) {
      warning("route-unknown-field", fieldLoc,
              "ROUTE: " + n.type + " '" + nodeName + "' has no field '" + field + "'");
      return;
    }
    const bool okAccess = out.access == AccessType::InputOutput ||
                          out.access == (from ? AccessType::OutputOnly : AccessType::InputOnly);
    if (!okAccess) {
      error("route-bad-access", fieldLoc,
            "ROUTE: '" + nodeName + "." + field + "' is " +
                std::string(x3d_ ? accessTypeName(out.access) : vrml97AccessTypeName(out.access)) +
                (from ? " and cannot send events" : " and cannot receive events"));
      out.found = false;
    }
  };
  EventField a, b;
  endpoint(pr.route.fromNode, pr.fromNodeLoc, pr.route.fromField, pr.fromFieldLoc, true, a);
  endpoint(pr.route.toNode, pr.toNodeLoc, pr.route.toField, pr.toFieldLoc, false, b);
  if (a.found && b.found && a.type != b.type && a.type != FieldType::Unknown &&
      b.type != FieldType::Unknown)
    error("route-type-mismatch", pr.toFieldLoc,
          "ROUTE connects " + std::string(fieldTypeName(a.type)) + " '" + pr.route.fromField +
              "' to " + std::string(fieldTypeName(b.type)) + " '" + pr.route.toField + "'");
}

void ClassicParser::checkProtoRecursion() {
  // Declare-before-use makes the PROTO graph acyclic; its depth is still limited.
  std::unordered_map<const ProtoDecl*, int> depth;
  std::function<int(const ProtoDecl*, int)> deepest = [&](const ProtoDecl* p, int guard) {
    if (auto it = depth.find(p); it != depth.end()) return it->second;
    int d = 1;
    if (guard < 256) {
      auto u = protoUses_.find(p);
      if (u != protoUses_.end())
        for (const ProtoDecl* q : u->second)
          if (q != p) d = std::max(d, 1 + deepest(q, guard + 1));
    }
    depth[p] = d;
    return d;
  };
  for (const auto& p : allProtos_) {
    int d = deepest(p.get(), 0);
    if (d > options_.limits.maxProtoDepth) {
      error("proto-too-deep", p->loc,
            "instantiating PROTO " + p->name + " nests " + std::to_string(d) +
                " PROTOs, more than the limit " + std::to_string(options_.limits.maxProtoDepth));
      return;
    }
  }
}

}  // namespace hanim::parser::detail
