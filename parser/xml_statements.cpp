// Statements of the X3D XML encoding: bodies, ProtoDeclare / ExternProtoDeclare /
// ProtoInstance / fieldValue / IS, ROUTE (hoisted to the enclosing body), IMPORT, EXPORT, and
// DEF/USE resolution per scope.
#include <algorithm>

#include "parser/detail/xml_reader.h"
#include "parser/value_text.h"

namespace hanim::parser::detail {

void XmlReader::readBody(const XmlNode* parent, Body& body, int depth) {
  // One statement per child element at least (ROUTEs inside nodes come on top): growing the
  // vector would move every statement, ROUTE strings and all, a few times over.
  std::size_t elements = 0;
  for (const XmlNode* c = parent->children; c; c = c->next) elements += c->isElement();
  body.statements.reserve(body.statements.size() + elements);
  for (const XmlNode* c = parent->children; c; c = c->next) {
    if (!c->isElement()) {
      if (c->kind == XmlKind::Text || c->kind == XmlKind::Cdata) {
        for (char p : c->text)
          if (p != ' ' && p != '\n' && p != '\t' && p != '\r') {
            warning("stray-text", {c->line, 0}, "text content is ignored");
            break;
          }
      }
      continue;
    }
    if (readStatement(c, depth)) continue;
    // The slot is taken before the node's content is read, so ROUTEs nested in it follow it.
    std::size_t slot = body.statements.size();
    body.statements.emplace_back(NodePtr{});
    NodePtr node;
    std::string cf;
    bool explicitCf = false;
    if (readNodeElement(c, depth, node, cf, explicitCf))
      body.statements[slot] = std::move(node);
    else
      body.statements.erase(body.statements.begin() + static_cast<std::ptrdiff_t>(slot));
  }
}

bool XmlReader::readStatement(const XmlNode* el, int depth) {
  std::string_view n = xmlName(el);
  XmlScope& scope = scopes_.back();
  if (n == "ROUTE") {
    Route r{attrString(el, "fromNode"), attrString(el, "fromField"), attrString(el, "toNode"),
            attrString(el, "toField"), locate(el)};
    for (const char* a : {"fromNode", "fromField", "toNode", "toField"})
      if (!findAttr(el, a))
        error("missing-attribute", r.loc, std::string("ROUTE has no '") + a + "' attribute");
    skipSubtree(el);
    scope.routes.push_back(scope.body->statements.size());
    scope.body->statements.emplace_back(std::move(r));
    return true;
  }
  if (n == "IMPORT") {
    Import im{attrString(el, "inlineDEF"), attrString(el, "importedDEF"), attrString(el, "AS"),
              locate(el)};
    if (im.exportedName.empty()) im.exportedName = attrString(el, "exportedDEF");  // X3D 3.0
    scope.imported[im.as.empty() ? im.exportedName : im.as] = true;
    skipSubtree(el);
    scope.body->statements.emplace_back(std::move(im));
    return true;
  }
  if (n == "EXPORT") {
    Export ex{attrString(el, "localDEF"), attrString(el, "AS"), locate(el)};
    if (scope.proto) error("export-in-proto", ex.loc, "EXPORT is not allowed in a ProtoBody");
    skipSubtree(el);
    scope.body->statements.emplace_back(std::move(ex));
    return true;
  }
  if (n == "ProtoDeclare" || n == "ExternProtoDeclare") {
    SourceLoc loc = locate(el);
    if (tooDeep(depth, loc)) {
      skipSubtree(el);
      return true;
    }
    if (n == "ProtoDeclare")
      readProtoDeclare(el, loc, depth);
    else
      readExternProtoDeclare(el, loc, depth);
    return true;
  }
  return false;
}

void XmlReader::readFieldDecl(const XmlNode* el, SourceLoc loc, FieldDecl& d, bool external,
                              int depth) {
  d.loc = loc;
  d.name = attrString(el, "name");
  d.appinfo = attrString(el, "appinfo");
  d.documentation = attrString(el, "documentation");
  if (d.name.empty()) error("missing-attribute", loc, "<field> has no 'name'");
  std::string typeName = attrString(el, "type");
  if (auto t = fieldTypeFromName(typeName)) {
    d.type = *t;
  } else {
    d.type = FieldType::Unknown;  // kept as written (X_ITE's SFQuaternion, typos)
    d.typeName = typeName;
    warning("unknown-field-type", attrLoc("type", loc),
            "unknown field type '" + typeName + "' for field '" + d.name + "'");
  }
  const XmlAttr* acc = findAttr(el, "accessType");
  if (!acc) {
    warning("missing-attribute", loc,
            "<field> '" + d.name + "' has no 'accessType'; assuming initializeOnly");
  } else if (auto a = accessTypeFromName(attrString(el, "accessType"))) {
    d.access = *a;
  } else {
    error("bad-access-type", attrLoc("accessType", loc),
          "unknown accessType '" + attrString(el, "accessType") + "'");
  }
  const bool mayHaveValue =
      d.access == AccessType::InitializeOnly || d.access == AccessType::InputOutput;
  if (const XmlAttr* v = findAttr(el, "value")) {
    std::string_view text = attrValue(v);
    SourceLoc vl = attrLoc("value", loc);
    if (external)
      warning("value-ignored", vl, "ExternProtoDeclare fields take no value");
    else if (!mayHaveValue)
      warning("value-ignored", vl,
              std::string(accessTypeName(d.access)) + " field '" + d.name + "' takes no value");
    parseValue(text, d.type, d.value, vl, "field", d.name);
    d.hasValue = true;
  } else {
    d.value.type = d.type;
    d.hasValue = isNodeType(d.type) && mayHaveValue && !external;
  }
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (!c->isElement()) continue;
    if (readStatement(c, depth + 1)) continue;
    NodePtr child;
    std::string cf;
    bool explicitCf = false;
    if (!readNodeElement(c, depth + 1, child, cf, explicitCf)) continue;
    if (!isNodeType(d.type)) {
      error("unexpected-element", child ? child->loc : loc,
            "field '" + d.name + "' of type " + typeName + " cannot hold a node");
      continue;
    }
    if (d.type == FieldType::SFNode && !d.value.nodes.empty()) {
      error("sfnode-twice", child ? child->loc : loc,
            "SFNode field '" + d.name + "' already has a node");
      continue;
    }
    d.value.nodes.push_back(std::move(child));
    d.hasValue = true;
  }
}

void XmlReader::readProtoDeclare(const XmlNode* el, SourceLoc loc, int depth) {
  auto p = std::make_shared<ProtoDecl>();
  p->name = attrString(el, "name");
  p->appinfo = attrString(el, "appinfo");
  p->documentation = attrString(el, "documentation");
  p->loc = loc;
  if (p->name.empty()) error("missing-attribute", loc, "<ProtoDeclare> has no 'name'");
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (!c->isElement()) continue;
    std::string_view cn = xmlName(c);
    SourceLoc cl = locate(c);
    if (cn == "ProtoInterface") {
      readInterfaceFields(c, "ProtoInterface", *p, depth + 2);
    } else if (cn == "ProtoBody") {
      scopes_.emplace_back();
      scopes_.back().body = &p->body;
      scopes_.back().proto = p.get();
      readBody(c, p->body, depth + 1);
      closeScope();
      scopes_.pop_back();
    } else {
      error("unexpected-element", cl, "<" + std::string(cn) + "> in <ProtoDeclare>");
      skipSubtree(c);
    }
  }
  scopes_.back().protos[p->name] = p;  // a later declaration of the name wins (X_ITE)
  scopes_.back().body->statements.emplace_back(std::move(p));
}

// The <field> children of a ProtoInterface or ExternProtoDeclare, into the PROTO's interface
// (an EXTERNPROTO's fields carry no values).
void XmlReader::readInterfaceFields(const XmlNode* parent, const char* where, ProtoDecl& p,
                                    int depth) {
  for (const XmlNode* f = parent->children; f; f = f->next) {
    if (!f->isElement()) continue;
    SourceLoc fl = locate(f);
    if (xmlName(f) != "field") {
      error("unexpected-element", fl,
            "<" + std::string(xmlName(f)) + "> in <" + where + ">; expected <field>");
      skipSubtree(f);
      continue;
    }
    FieldDecl d;
    readFieldDecl(f, fl, d, p.external, depth);
    p.interface.push_back(std::move(d));
  }
}

void XmlReader::readExternProtoDeclare(const XmlNode* el, SourceLoc loc, int depth) {
  auto p = std::make_shared<ProtoDecl>();
  p->external = true;
  p->name = attrString(el, "name");
  p->appinfo = attrString(el, "appinfo");
  p->documentation = attrString(el, "documentation");
  p->loc = loc;
  if (p->name.empty()) error("missing-attribute", loc, "<ExternProtoDeclare> has no 'name'");
  if (const XmlAttr* u = findAttr(el, "url")) {
    FieldValue v;
    parseValue(attrValue(u), FieldType::MFString, v, attrLoc("url", loc),
               "ExternProtoDeclare 'url'");
    p->urls = std::move(v.strings);
  }
  readInterfaceFields(el, "ExternProtoDeclare", *p, depth + 1);
  scopes_.back().protos[p->name] = p;
  scopes_.back().body->statements.emplace_back(std::move(p));
}

const ProtoDecl* XmlReader::findProto(std::string_view name) const {
  std::string key(name);
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
    auto f = it->protos.find(key);
    if (f != it->protos.end()) return f->second.get();
  }
  return nullptr;
}

NodePtr XmlReader::readProtoInstance(const XmlNode* el, SourceLoc loc, int depth) {
  std::string name = attrString(el, "name");
  if (findAttr(el, "USE")) {
    NodePtr n = useNode(attrString(el, "USE"), attrLoc("USE", loc));
    skipSubtree(el);
    return n;
  }
  const ProtoDecl* proto = findProto(name);
  std::string def = attrString(el, "DEF");
  NodePtr node = def.empty() ? std::make_shared<Node>() : defineNode(def, attrLoc("DEF", loc));
  node->type = name;
  node->def = std::move(def);
  node->loc = loc;
  node->proto = proto;
  if (findAttr(el, "containerField")) node->containerField = attrString(el, "containerField");
  if (!proto) {
    node->unknownType = true;
    error("unknown-proto", findAttr(el, "name") ? attrLoc("name", loc) : loc,
          name.empty() ? std::string("<ProtoInstance> has no 'name'")
                       : "ProtoInstance of undeclared prototype '" + name + "'");
  }
  for (const XmlAttr* a = el->attrs; a != el->attrs + el->attrCount; ++a) {
    std::string_view an = xmlName(a);
    if (an == "name" || an == "DEF" || an == "containerField") continue;
    if (an != "class" && an != "id" && an != "style")
      warning("unknown-attribute", attrLoc(an, loc),
              "attribute '" + std::string(an) + "' of <ProtoInstance> is kept but not a field");
    Field f{std::string(an), {}, attrLoc(an, loc)};
    f.value.raw.assign(attrValue(a));
    node->fields.push_back(std::move(f));
  }
  open_.push_back(node.get());
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (!c->isElement()) continue;
    std::string_view cn = xmlName(c);
    if (cn == "fieldValue") {
      SourceLoc fl = locate(c);
      if (!tooDeep(depth + 1, fl))
        readFieldValue(c, fl, *node, depth + 1);
      else
        skipSubtree(c);
    } else if (cn == "IS") {
      readIs(c, *node, depth + 1);
    } else if (!readStatement(c, depth + 1)) {
      NodePtr child;
      std::string cf;
      bool explicitCf = false;
      if (!readNodeElement(c, depth + 1, child, cf, explicitCf)) continue;
      if (!explicitCf) cf = defaultContainerField(child);
      addChild(*node, std::move(child), cf, explicitCf, {});
    }
  }
  open_.pop_back();
  return node;
}

void XmlReader::readFieldValue(const XmlNode* el, SourceLoc loc, Node& node, int depth) {
  Field f;
  f.loc = loc;
  f.name = attrString(el, "name");
  const FieldDecl* fd = node.proto ? node.proto->findField(f.name) : nullptr;
  // As X3D browsers do (and as the classic reader does for X3D), a warning: the value is kept
  // as written so that writing the scene loses nothing.
  if (node.proto && !fd)
    warning("unknown-field", findAttr(el, "name") ? attrLoc("name", loc) : loc,
            "prototype '" + node.type + "' has no field '" + f.name + "': kept as written");
  if (fd && (fd->access == AccessType::InputOnly || fd->access == AccessType::OutputOnly))
    error("not-initializable", loc,
          "cannot give a value to " + std::string(accessTypeName(fd->access)) + " field '" +
              f.name + "' of prototype '" + node.type + "'");
  FieldType type = fd ? fd->type : FieldType::Unknown;
  if (const XmlAttr* v = findAttr(el, "value")) {
    parseValue(attrValue(v), type, f.value, attrLoc("value", loc), "fieldValue", f.name);
  } else {
    f.value.type = type;
  }
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (!c->isElement()) continue;
    if (readStatement(c, depth + 1)) continue;
    NodePtr child;
    std::string cf;
    bool explicitCf = false;
    if (!readNodeElement(c, depth + 1, child, cf, explicitCf)) continue;
    if (f.value.type == FieldType::Unknown && f.value.raw.empty()) f.value.type = FieldType::MFNode;
    if (!isNodeType(f.value.type)) {
      error("unexpected-element", child ? child->loc : loc,
            "fieldValue '" + f.name + "' is not a node field");
      continue;
    }
    if (f.value.type == FieldType::SFNode && !f.value.nodes.empty()) {
      error("sfnode-twice", child ? child->loc : loc,
            "SFNode fieldValue '" + f.name + "' already has a node");
      continue;
    }
    f.value.nodes.push_back(std::move(child));
  }
  node.fields.push_back(std::move(f));
}

void XmlReader::readIs(const XmlNode* el, Node& node, int depth) {
  SourceLoc loc = locate(el);
  const ProtoDecl* proto = scopes_.back().proto;
  if (!proto) error("is-outside-proto", loc, "<IS> outside a ProtoBody");
  if (tooDeep(depth, loc)) return skipSubtree(el);
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (!c->isElement()) continue;
    SourceLoc cl = locate(c);
    if (xmlName(c) != "connect") {
      error("unexpected-element", cl,
            "<" + std::string(xmlName(c)) + "> in <IS>; expected <connect>");
      skipSubtree(c);
      continue;
    }
    IsConnection is{attrString(c, "nodeField"), attrString(c, "protoField"), cl};
    if (proto && !proto->findField(is.protoField))
      error("unknown-field", attrLoc("protoField", cl),
            "prototype '" + proto->name + "' has no field '" + is.protoField + "'");
    if (node.info && !node.unknownType && !node.info->findField(is.nodeField) &&
        !std::any_of(node.userFields.begin(), node.userFields.end(),
                     [&](const FieldDecl& d) { return d.name == is.nodeField; }) &&
        !(node.type == "Script" || node.type == "ComposedShader" || node.type == "ShaderProgram" ||
          node.type == "PackagedShader"))
      error("unknown-field", attrLoc("nodeField", cl),
            node.type + " has no field '" + is.nodeField + "'");
    if (node.proto && !node.proto->findField(is.nodeField))
      error("unknown-field", attrLoc("nodeField", cl),
            "prototype '" + node.type + "' has no field '" + is.nodeField + "'");
    node.is.push_back(std::move(is));
  }
}

NodePtr XmlReader::defineNode(const std::string& def, SourceLoc loc) {
  XmlScope& s = scopes_.back();
  NodePtr n;
  auto fw = s.forward.find(def);
  if (fw != s.forward.end()) {
    n = std::move(fw->second.placeholder);  // earlier USEs already point at this node
    s.resolvedForward = true;
    if (!forwardUseAllowed_)
      warning("use-before-def", fw->second.loc,
              "USE '" + def + "' before its DEF at " + std::to_string(loc.line) + ":" +
                  std::to_string(loc.column) + " (allowed only from X3D 4.1)");
    s.forward.erase(fw);
  } else {
    n = std::make_shared<Node>();
  }
  auto [it, inserted] = s.defs.try_emplace(def, n);
  if (!inserted) {
    warning("duplicate-def", loc,
            "DEF '" + def + "' is defined again; later USEs refer to this definition");
    it->second = n;
  }
  return n;
}

NodePtr XmlReader::useNode(const std::string& use, SourceLoc loc) {
  XmlScope& s = scopes_.back();
  auto it = s.defs.find(use);
  if (it != s.defs.end()) {
    if (std::find(open_.begin(), open_.end(), it->second.get()) != open_.end()) {
      error("use-cycle", loc, "USE '" + use + "' inside the node it names");
      return nullptr;
    }
    uses_.push_back({open_.empty() ? nullptr : open_.back(), it->second.get(), loc});
    return it->second;
  }
  // Not (yet) defined: a placeholder that the next DEF of the name fills in, or that stays
  // a reference to an IMPORTed node (empty type, def = the name), or is an error at the end.
  const Node* parent = open_.empty() ? nullptr : open_.back();
  auto fw = s.forward.find(use);
  if (fw != s.forward.end()) {
    uses_.push_back({parent, fw->second.placeholder.get(), loc});
    return fw->second.placeholder;
  }
  auto n = std::make_shared<Node>();
  n->def = use;
  n->loc = loc;
  s.forward.emplace(use, XmlScope::Forward{n, loc});
  uses_.push_back({parent, n.get(), loc});
  return n;
}

void XmlReader::cutUseCycles(XmlScope& s) {
  std::unordered_map<const Node*, int> color;  // 1 = on the current path, 2 = done
  struct Frame {
    Node* node;
    std::size_t field = 0, index = 0;  // fields first, then userFields
  };
  auto nodesAt = [](Node& n, std::size_t f) -> std::vector<NodePtr>* {
    if (f < n.fields.size()) return &n.fields[f].value.nodes;
    f -= n.fields.size();
    return f < n.userFields.size() ? &n.userFields[f].value.nodes : nullptr;
  };
  auto visit = [&](Node* root) {
    if (!root || color[root]) return;
    color[root] = 1;
    std::vector<Frame> path{{root}};
    while (!path.empty()) {
      Frame& fr = path.back();
      std::vector<NodePtr>* nodes = nodesAt(*fr.node, fr.field);
      if (!nodes) {
        color[fr.node] = 2;
        path.pop_back();
        continue;
      }
      if (fr.index >= nodes->size()) {
        ++fr.field;
        fr.index = 0;
        continue;
      }
      Node* c = (*nodes)[fr.index].get();
      int& cc = color[c];
      if (c && cc == 1) {
        SourceLoc loc = fr.node->loc;
        for (const UseSite& u : uses_)
          if (u.parent == fr.node && u.used == c) loc = u.loc;
        error("use-cycle", loc,
              "this USE makes " + (c->def.empty() ? c->type : "DEF '" + c->def + "'") +
                  " contain itself (through a USE before its DEF); the USE is dropped");
        nodes->erase(nodes->begin() + static_cast<std::ptrdiff_t>(fr.index));
        continue;
      }
      ++fr.index;
      if (c && cc == 0) {
        cc = 1;
        path.push_back({c});
      }
    }
  };
  for (Statement& st : s.body->statements) {
    if (NodePtr* n = std::get_if<NodePtr>(&st)) {
      visit(n->get());
    } else if (auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&st)) {
      for (FieldDecl& d : (*p)->interface)
        for (NodePtr& v : d.value.nodes) visit(v.get());
    }
  }
}

namespace {

// `field` names a field of the PROTO's interface, or the set_X / X_changed event of an
// inputOutput field X.
bool protoHasEvent(const ProtoDecl& p, std::string_view field) {
  if (p.findField(field)) return true;
  auto inputOutput = [&](std::string_view base) {
    const FieldDecl* d = p.findField(base);
    return d && d->access == AccessType::InputOutput;
  };
  if (field.starts_with("set_") && inputOutput(field.substr(4))) return true;
  if (field.ends_with("_changed") && inputOutput(field.substr(0, field.size() - 8))) return true;
  return false;
}

}  // namespace

void XmlReader::closeScope() {
  XmlScope& s = scopes_.back();
  if (s.resolvedForward) cutUseCycles(s);
  std::vector<std::pair<SourceLoc, std::string>> undefined;
  for (auto& [name, fw] : s.forward)
    if (!s.imported.count(name)) undefined.emplace_back(fw.loc, name);
  std::sort(undefined.begin(), undefined.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line
                                        : a.first.column < b.first.column;
  });
  for (const auto& [loc, name] : undefined)
    error("undefined-use", loc, "USE of undefined name '" + name + "'");
  auto checkEnd = [&](const std::string& node, const std::string& field, SourceLoc loc,
                      const char* side) {
    auto it = s.defs.find(node);
    if (it == s.defs.end()) {
      // A warning: the scene itself is complete, only this ROUTE cannot connect.
      if (!s.imported.count(node))
        warning("route-unknown-node", loc,
                std::string("ROUTE ") + side + " node '" + node + "' is not defined");
      return;
    }
    const Node& n = *it->second;
    bool known = true;
    if (n.info && !n.unknownType)
      known = n.info->findField(field) != nullptr ||
              std::any_of(n.userFields.begin(), n.userFields.end(),
                          [&](const FieldDecl& d) { return d.name == field; });
    else if (n.proto)
      known = protoHasEvent(*n.proto, field);
    // A warning, as in the classic reader: browsers add fields of their own (Castle's
    // HAnimSegment set_translation) and the scene itself is complete.
    if (!known)
      warning("route-unknown-field", loc,
              std::string("ROUTE ") + side + " field '" + field + "' is not a field of " + n.type +
                  " '" + node + "'");
  };
  for (std::size_t i : s.routes) {
    const Route& r = std::get<Route>(s.body->statements[i]);
    checkEnd(r.fromNode, r.fromField, r.loc, "from");
    checkEnd(r.toNode, r.toField, r.loc, "to");
  }
}

}  // namespace hanim::parser::detail
