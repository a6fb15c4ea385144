// Node elements of the X3D XML encoding: attributes as typed fields, child elements placed in
// the parent's fields by containerField, Script/shader user fields and CDATA.
#include <cstring>

#include "parser/detail/classic_compat.h"
#include "parser/detail/xml_reader.h"
#include "parser/value_text.h"

namespace hanim::parser::detail {
namespace {

bool hasUserFields(std::string_view type) {
  return type == "Script" || type == "ComposedShader" || type == "ShaderProgram" ||
         type == "PackagedShader";
}

// Nodes whose source code may be written as CDATA content, which X3D reads as `url` entries.
bool takesCdataUrl(std::string_view type) {
  return type == "Script" || type == "ShaderPart" || type == "ShaderProgram";
}

bool isBlank(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\n' && c != '\t' && c != '\r') return false;
  return true;
}

// Un-prefixed H-Anim 1.x element names read as the X3D node types.
const NodeTypeInfo* hanimAlias(std::string_view name) {
  static constexpr std::string_view kNames[] = {"Humanoid", "Joint", "Segment", "Site",
                                                "Displacer"};
  for (std::string_view n : kNames)
    if (n == name) return findNodeType(std::string("HAnim") + std::string(name));
  return nullptr;
}

bool isNonFieldAttr(std::string_view n) {
  return n == "DEF" || n == "USE" || n == "containerField";
}
bool isHtmlAttr(std::string_view n) { return n == "class" || n == "id" || n == "style"; }

}  // namespace

bool XmlReader::parseValue(std::string_view text, FieldType type, FieldValue& out, SourceLoc loc,
                           std::string_view what, std::string_view what2) {
  std::vector<ValueTextIssue> issues;  // allocates only when there is something to say
  bool ok = parseValueText(text, type, out, &issues);
  for (const ValueTextIssue& i : issues) {
    // The field's description is built only here: this runs for every attribute.
    std::string desc(what);
    if (!what2.empty()) desc += " '" + std::string(what2) + "'";
    std::string msg =
        i.severity == Severity::Error
            ? "bad " + std::string(fieldTypeName(type)) + " value for " + desc + ": " + i.message
            : std::string(fieldTypeName(type)) + " " + desc + ": " + i.message;
    out_.diagnostics.add(i.severity, i.code, name_, loc, std::move(msg));
  }
  return ok;
}

bool XmlReader::readNodeElement(const XmlNode* el, int depth, NodePtr& node,
                                std::string& containerField, bool& explicitContainer) {
  std::string_view name = xmlName(el);
  SourceLoc loc = locate(el);
  if (tooDeep(depth, loc)) {
    skipSubtree(el);
    return false;
  }
  const XmlAttr* cfAttr = findAttr(el, "containerField");
  containerField.assign(cfAttr ? cfAttr->value : std::string_view());
  explicitContainer = cfAttr != nullptr;
  if (name == "NULL") {
    // X_ITE's extension: an explicit empty slot in an MFNode list.
    warning("null-element", loc, "<NULL/> is not an X3D element; read as a NULL node");
    node = nullptr;
    skipSubtree(el);
    return true;
  }
  if (name == "ProtoInstance") {
    node = readProtoInstance(el, loc, depth);
    return true;
  }
  static constexpr std::string_view kMisplaced[] = {
      "connect", "IS",   "field", "ProtoInterface", "ProtoBody",
      "Scene",   "head", "X3D",   "meta",           "component"};
  for (std::string_view m : kMisplaced)
    if (name == m) {
      error("unexpected-element", loc, "<" + std::string(name) + "> is not allowed here");
      skipSubtree(el);
      return false;
    }

  const NodeTypeInfo* info = findNodeType(name);
  bool aliased = false;
  if (!info && !findProto(name)) {
    info = hanimAlias(name);
    aliased = info != nullptr;
  }
  if (const XmlAttr* useAttr = findAttr(el, "USE")) {
    node = useNode(std::string(useAttr->value), attrLoc("USE", loc));
    for (const XmlAttr* a = el->attrs; a != el->attrs + el->attrCount; ++a) {
      std::string_view an = xmlName(a);
      if (an != "USE" && an != "containerField" && !isHtmlAttr(an)) {
        warning("use-with-fields", attrLoc(an, loc),
                "attribute '" + std::string(an) + "' next to USE is ignored");
        break;
      }
    }
    bool warned = false;
    for (const XmlNode* c = el->children; c; c = c->next)
      if (c->isElement() && !warned) {
        warning("use-with-fields", loc, "child elements of a USE element are ignored");
        warned = true;
      }
    skipSubtree(el);
    if (node && node->type.empty() && info) node->info = info;  // forward USE: type known
    return true;
  }
  std::string def = attrString(el, "DEF");
  node = def.empty() ? std::make_shared<Node>() : defineNode(def, attrLoc("DEF", loc));
  node->type.assign(name);
  node->def = std::move(def);
  node->loc = loc;
  node->info = info;
  if (explicitContainer) node->containerField = containerField;
  if (!info) {
    node->unknownType = true;
    warning("unknown-node", loc, "unknown node type '" + std::string(name) + "'");
  } else if (aliased) {
    warning("hanim-unprefixed", loc,
            "<" + std::string(name) + "> read as " + std::string(info->name) +
                " (H-Anim 1.x name without a PROTO)");
  }
  open_.push_back(node.get());
  readNodeContent(el, *node, loc, depth);
  open_.pop_back();
  return true;
}

void XmlReader::readFieldAttribute(const XmlAttr* a, Node& node, SourceLoc elLoc) {
  std::string_view an = xmlName(a);
  std::string_view value = attrValue(a);
  SourceLoc loc = attrLoc(an, elLoc);
  Field f;
  f.loc = loc;
  if (!a->prefix.empty()) {
    f.name = std::string(a->prefix) + ":" + std::string(an);
  } else {
    f.name.assign(an);
  }
  const FieldInfo* fi = nullptr;
  if (node.info && a->prefix.empty()) {
    // X3D 3.x spellings that 4.0 renamed (the node table holds 4.x names).
    std::string_view renamed =
        detail::currentFieldName(node.info->name, an, {false, majorVersion_});
    fi = node.info->findField(renamed.empty() ? an : renamed);
    if (fi && !renamed.empty()) an = fi->name;
  }
  if (!fi || fi->name != an || isHtmlAttr(an)) {
    if (node.info && !isHtmlAttr(an) && a->prefix.empty()) {
      if (fi) {
        error("not-initializable", loc,
              "cannot give a value to '" + std::string(an) + "' of " + node.type +
                  ": it names an event of '" + std::string(fi->name) + "'");
      } else {
        std::string msg = node.type + " has no field '" + std::string(an) + "'";
        std::string_view x3d = x3dNameOfVrml97Field(node.info->name, an);
        if (!x3d.empty()) msg += "; did you mean '" + std::string(x3d) + "' (VRML97 name)?";
        if (isVendorField(node.info->name, an))
          warning("vendor-field", loc, msg + " (a browser extension; kept as written)");
        else
          error("unknown-field", loc, std::move(msg));
      }
    }
    // Kept as written (FieldType::Unknown) so a round trip loses nothing.
    f.value.type = FieldType::Unknown;
    f.value.raw.assign(value);
    node.fields.push_back(std::move(f));
    return;
  }
  if (fi->access == AccessType::InputOnly || fi->access == AccessType::OutputOnly) {
    error("not-initializable", loc,
          "cannot give a value to " + std::string(accessTypeName(fi->access)) + " field '" +
              std::string(an) + "' of " + node.type);
    f.value.type = FieldType::Unknown;
    f.value.raw.assign(value);
    node.fields.push_back(std::move(f));
    return;
  }
  f.name.assign(fi->name);
  FieldType type =
      detail::legacyFieldType(node.info->name, fi->name, {false, majorVersion_}).value_or(fi->type);
  parseValue(value, type, f.value, loc, node.type, an);
  node.fields.push_back(std::move(f));
}

// Xj3D's older form <Coordinate><fieldValue name='point'>0 0 0, ...</fieldValue>: a field of a
// built-in node given by a child element, its value in `value` or in the text content.
void XmlReader::readBuiltinFieldValue(const XmlNode* el, Node& node) {
  SourceLoc loc = locate(el);
  std::string name = attrString(el, "name");
  const FieldInfo* fi = node.info->findField(name);
  std::string text;
  if (findAttr(el, "value")) {
    text = attrString(el, "value");
  } else {
    for (const XmlNode* c = el->children; c; c = c->next)
      if (c->kind == XmlKind::Text || c->kind == XmlKind::Cdata) text += c->text;
  }
  skipSubtree(el);
  Field f{name, {}, loc};
  if (!fi || fi->name != name) {
    error("unknown-field", attrLoc("name", loc), node.type + " has no field '" + name + "'");
    f.value.type = FieldType::Unknown;
    f.value.raw = std::move(text);
  } else {
    parseValue(text, fi->type, f.value, loc, node.type, name);
  }
  node.fields.push_back(std::move(f));
}

void XmlReader::readNodeContent(const XmlNode* el, Node& node, SourceLoc loc, int depth) {
  std::size_t attrCount = 0;
  for (const XmlAttr* a = el->attrs; a != el->attrs + el->attrCount; ++a) ++attrCount;
  node.fields.reserve(attrCount + 1);
  for (const XmlAttr* a = el->attrs; a != el->attrs + el->attrCount; ++a) {
    std::string_view an = xmlName(a);
    if (isNonFieldAttr(an) && a->prefix.empty()) continue;
    readFieldAttribute(a, node, loc);
  }
  const bool userFields = node.info && hasUserFields(node.type);
  const bool cdataUrl = node.info && takesCdataUrl(node.type);
  for (const XmlNode* c = el->children; c; c = c->next) {
    if (c->kind == XmlKind::Cdata || c->kind == XmlKind::Text) {
      if (cdataUrl && (c->kind == XmlKind::Cdata || !isBlank(c->text))) {
        Field* url = node.field("url");
        if (!url) {
          node.fields.push_back({"url", {}, loc});
          url = &node.fields.back();
          url->value.type = FieldType::MFString;
        }
        if (url->value.type == FieldType::MFString) url->value.strings.emplace_back(c->text);
      } else if (!isBlank(c->text)) {
        warning("stray-text", {c->line, 0}, "text content in <" + node.type + "> is ignored");
      }
      continue;
    }
    if (c->kind == XmlKind::EntityRef) {
      warning("entity-reference", {c->line, 0},
              "entity reference &" + std::string(xmlName(c)) + "; is not expanded");
      continue;
    }
    if (!c->isElement()) continue;
    std::string_view cn = xmlName(c);
    if (cn == "IS") {
      readIs(c, node, depth + 1);
      continue;
    }
    if (cn == "field" && (userFields || node.unknownType)) {
      FieldDecl d;
      SourceLoc fl = locate(c);
      readFieldDecl(c, fl, d, false, depth + 1);
      node.userFields.push_back(std::move(d));
      continue;
    }
    if (cn == "fieldValue" && node.info && !node.unknownType) {
      readBuiltinFieldValue(c, node);
      continue;
    }
    if (readStatement(c, depth + 1)) continue;
    NodePtr child;
    std::string cf;
    bool explicitCf = false;
    if (!readNodeElement(c, depth + 1, child, cf, explicitCf)) continue;
    if (!explicitCf) cf = defaultContainerField(child);
    addChild(node, std::move(child), cf, explicitCf, {});
  }
}

std::string XmlReader::defaultContainerField(const NodePtr& child) const {
  if (!child) return "children";
  if (child->info) return std::string(child->info->containerField);
  if (child->proto && !child->proto->external) {
    // A ProtoInstance stands for its body's first node, so it goes where that node would.
    for (const Statement& s : child->proto->body.statements)
      if (const NodePtr* n = std::get_if<NodePtr>(&s)) {
        if (*n && (*n)->info) return std::string((*n)->info->containerField);
        break;
      }
  }
  return "children";
}

void XmlReader::addChild(Node& parent, NodePtr child, std::string_view cf, bool explicitCf,
                         SourceLoc) {
  SourceLoc loc = child ? child->loc : SourceLoc{};
  std::string fieldName(cf);
  FieldType type = FieldType::MFNode;
  // Unknown parents: nothing says where a child goes, so 'children' unless written.
  if ((parent.unknownType || !parent.info) && !parent.proto && !explicitCf) fieldName = "children";
  if (parent.proto) {
    const FieldDecl* fd = parent.proto->findField(cf);
    if (fd && isNodeType(fd->type)) {
      type = fd->type;
    } else {
      error("bad-container-field", loc,
            "node inside ProtoInstance '" + parent.type + "' must be in a <fieldValue>" +
                (fd ? "" : ", and the prototype has no node field '" + fieldName + "'"));
    }
  } else if (parent.info && !parent.unknownType) {
    auto nodeField = [&](std::string_view n) -> const FieldInfo* {
      const FieldInfo* fi = parent.info->findField(n);
      return fi && fi->name == n && isNodeType(fi->type) && fi->access != AccessType::InputOnly &&
                     fi->access != AccessType::OutputOnly
                 ? fi
                 : nullptr;
    };
    const FieldInfo* fi = nodeField(cf);
    if (!fi && !explicitCf) {
      // The child type's default field is not in this parent (HAnimMotion in a Group): try
      // 'children', then the parent's only node field.
      fi = nodeField("children");
      if (!fi) {
        const FieldInfo* only = nullptr;
        int count = 0;
        for (const FieldInfo& f : parent.info->fields)
          if (isNodeType(f.type) && f.name != "metadata" && f.access != AccessType::InputOnly &&
              f.access != AccessType::OutputOnly) {
            only = &f;
            ++count;
          }
        if (count == 1) fi = only;
      }
    }
    if (fi) {
      fieldName.assign(fi->name);
      type = fi->type;
    } else {
      error("bad-container-field", loc,
            parent.type + " has no node field '" + fieldName + "' for " +
                (child ? "a " + child->type : std::string("NULL")) +
                (explicitCf ? " (containerField)" : " (its default containerField)"));
    }
  }
  Field* f = nullptr;
  if (!parent.fields.empty() && parent.fields.back().name == fieldName) {
    f = &parent.fields.back();  // the common case: siblings going to the same field
  } else {
    f = parent.field(fieldName);
  }
  if (!f) {
    parent.fields.push_back({fieldName, {}, loc});
    f = &parent.fields.back();
    f->value.type = type;
  }
  if (f->value.type == FieldType::SFNode && !f->value.nodes.empty()) {
    error("sfnode-twice", loc,
          "SFNode field '" + fieldName + "' of " + parent.type + " already has a node");
    return;
  }
  if (f->value.type != FieldType::SFNode && f->value.type != FieldType::MFNode) {
    error("bad-container-field", loc,
          "field '" + fieldName + "' of " + parent.type + " is also given as an attribute");
    return;
  }
  f->value.nodes.push_back(std::move(child));
}

}  // namespace hanim::parser::detail
