// jsonToXmlTree: X3D JSON objects to the XmlTree of the equivalent X3D XML document.
#include "parser/detail/json_to_xml.h"

#include <charconv>
#include <unordered_map>
#include <unordered_set>

#include "parser/detail/classic_compat.h"
#include "parser/node_table.h"
#include "parser/write.h"

namespace hanim::parser::detail {
namespace {

using Kind = JsonValue::Kind;

std::string_view kindName(const JsonValue& v) {
  switch (v.kind) {
    case Kind::Null:
      return "null";
    case Kind::Bool:
      return "a boolean";
    case Kind::Number:
      return "a number";
    case Kind::String:
      return "a string";
    case Kind::Array:
      return "an array";
    case Kind::Object:
      return "an object";
  }
  return "?";
}

bool allItems(const JsonValue& v, Kind k) {
  for (const JsonValue& i : v.items)
    if (i.kind != k) return false;
  return true;
}

// The JSON shape a field type is written in, and whether `v` has it.
std::string_view expectedShape(FieldType t) {
  if (t == FieldType::SFBool) return "true or false";
  if (t == FieldType::MFBool) return "an array of booleans";
  if (t == FieldType::SFString) return "a string";
  if (t == FieldType::MFString) return "an array of strings";
  if (isNodeType(t)) return "nodes (a \"-name\" member)";
  if (!isMultiple(t) && componentCount(t) == 1) return "a number";
  return "an array of numbers";
}
bool hasShape(const JsonValue& v, FieldType t) {
  if (t == FieldType::Unknown) return true;
  if (t == FieldType::SFBool) return v.kind == Kind::Bool;
  if (t == FieldType::MFBool) return v.isArray() && v.numbers.empty() && allItems(v, Kind::Bool);
  if (t == FieldType::SFString) return v.kind == Kind::String;
  if (t == FieldType::MFString)
    return v.isArray() && v.numbers.empty() && allItems(v, Kind::String);
  if (isNodeType(t)) return false;
  if (!isMultiple(t) && componentCount(t) == 1) return v.kind == Kind::Number;
  return v.isArray() && allItems(v, Kind::Number);
}

void appendQuoted(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

void appendScalar(std::string& out, const JsonValue& v) {
  if (v.kind == Kind::Number) out += formatNumber(v.number);
  if (v.kind == Kind::Bool) out += v.boolean ? "true" : "false";
  if (v.kind == Kind::String) out += v.string;
}

bool isHanimAlias(std::string_view n) {
  return n == "Humanoid" || n == "Joint" || n == "Segment" || n == "Site" || n == "Displacer";
}

class Converter {
 public:
  Converter(const JsonDocument& doc, const std::string& file, Diagnostics& d, XmlTree& tree,
            XmlTreeLocations& locs)
      : doc_(doc), file_(file), diags_(d), tree_(tree), locs_(locs) {}

  bool run() {
    const JsonValue& root = doc_.root;
    const JsonValue* x3d = root.isObject() ? member(root, "X3D") : nullptr;
    if (!x3d || !x3d->isObject()) {
      const bool gltf = root.isObject() && member(root, "asset");
      diags_.error("not-x3d", file_, doc_.at(x3d ? x3d->offset : root.offset),
                   x3d ? "\"X3D\" is " + std::string(kindName(*x3d)) + ", not an object"
                   : gltf
                       ? std::string("JSON with an \"asset\" member is glTF, not X3D JSON")
                       : std::string("not X3D JSON: the top-level object has no \"X3D\" member"));
      return false;
    }
    XmlNode* el = element("X3D", x3d->keyOffset);
    std::vector<Attr> attrs;
    Children kids;
    checkDuplicates(*x3d);
    if (const JsonValue* v = member(*x3d, "@version")) versionMajor_ = majorOf(*v);
    for (const JsonValue& m : x3d->items) {
      if (m.key == "head") {
        kids.add(head(m));
      } else if (m.key == "Scene") {
        kids.add(sceneElement(m));
      } else if (m.key.starts_with("@")) {
        attrs.push_back(attribute(m, FieldType::SFString, "X3D"));
      } else if (m.key != "encoding" && m.key != "JSON schema" && m.key != "#comment") {
        unexpected(m, "X3D");
      }
    }
    finish(el, attrs, kids);
    tree_.root = el;
    return true;
  }

 private:
  struct Attr {
    std::string name, value;
    SourceLoc loc;
  };
  struct Children {
    XmlNode* first = nullptr;
    XmlNode* last = nullptr;
    void add(XmlNode* n) {
      if (!n) return;
      if (last)
        last->next = n;
      else
        first = n;
      last = n;
    }
  };

  static const JsonValue* member(const JsonValue& obj, std::string_view key) {
    for (const JsonValue& m : obj.items)
      if (m.key == key) return &m;
    return nullptr;
  }
  static int majorOf(const JsonValue& v) {
    int major = 4;
    if (v.kind == Kind::String)
      std::from_chars(v.string.data(), v.string.data() + v.string.size(), major);
    if (v.kind == Kind::Number) major = static_cast<int>(v.number);
    return major;
  }

  void error(const char* code, std::size_t offset, std::string msg) {
    diags_.error(code, file_, doc_.at(offset), std::move(msg));
  }
  void warning(const char* code, std::size_t offset, std::string msg) {
    diags_.warning(code, file_, doc_.at(offset), std::move(msg));
  }
  void unexpected(const JsonValue& m, std::string_view where) {
    warning("unknown-member", m.keyOffset,
            "member \"" + m.key + "\" of " + std::string(where) + " is not X3D JSON; ignored");
  }
  // A key given twice in one object: nlohmann_json and browsers keep the last; the scene would
  // silently lose the first, so it is an error (both are read, in order).
  void checkDuplicates(const JsonValue& obj) {
    if (obj.items.size() < 2) return;
    std::unordered_set<std::string_view> seen;
    for (const JsonValue& m : obj.items)
      if (!seen.insert(m.key).second)
        error("duplicate-key", m.keyOffset, "\"" + m.key + "\" appears twice in this object");
  }

  XmlNode* element(std::string_view name, std::size_t offset) {
    XmlNode* n = tree_.arena.make<XmlNode>();
    n->name = tree_.arena.copy(name);
    SourceLoc loc = doc_.at(offset);
    n->line = loc.line;
    locs_.elements[n] = loc;
    return n;
  }
  void finish(XmlNode* el, const std::vector<Attr>& attrs, const Children& kids) {
    el->attrCount = static_cast<std::uint32_t>(attrs.size());
    if (!attrs.empty()) {
      XmlAttr* a = tree_.arena.makeArray<XmlAttr>(attrs.size());
      for (std::size_t i = 0; i < attrs.size(); ++i) {
        // "@xml:lang", "@xsd:noNamespaceSchemaLocation": a name-space prefix, as in XML.
        const std::string_view n = attrs[i].name;
        const std::size_t colon = n.find(':');
        if (colon != std::string_view::npos && colon > 0 && colon + 1 < n.size()) {
          a[i].prefix = tree_.arena.copy(n.substr(0, colon));
          a[i].name = tree_.arena.copy(n.substr(colon + 1));
        } else {
          a[i].name = tree_.arena.copy(n);
        }
        a[i].value = tree_.arena.copy(attrs[i].value);
        locs_.attributes[&a[i]] = attrs[i].loc;
      }
      el->attrs = a;
    }
    el->children = kids.first;
  }

  // The XML attribute text of a JSON value; `type` (Unknown when not known) is checked.
  Attr attribute(const JsonValue& m, FieldType type, std::string_view owner) {
    Attr a{m.key.substr(1), {}, doc_.at(m.keyOffset)};
    if (!hasShape(m, type))
      error("wrong-json-type", m.offset,
            std::string(owner) + " '" + a.name + "' is " + std::string(fieldTypeName(type)) +
                ": expected " + std::string(expectedShape(type)) + ", not " +
                std::string(kindName(m)));
    if (m.isArray()) {
      for (double d : m.numbers) {
        if (!a.value.empty()) a.value += ' ';
        a.value += formatNumber(d);
      }
      const bool strings = !m.items.empty() && allItems(m, Kind::String) && m.numbers.empty();
      for (const JsonValue& i : m.items) {
        if (!a.value.empty() || (strings && &i != &m.items.front())) a.value += ' ';
        if (strings) {
          appendQuoted(a.value, i.string);
        } else if (i.isArray() || i.isObject() || i.kind == Kind::Null) {
          error("wrong-json-type", i.offset,
                std::string(owner) + " '" + a.name + "': " + std::string(kindName(i)) +
                    " inside a field value");
        } else {
          appendScalar(a.value, i);
        }
      }
    } else if (m.isObject() || m.kind == Kind::Null) {
      if (hasShape(m, type))  // not reported yet (a field of unknown type)
        error("wrong-json-type", m.offset,
              std::string(owner) + " '" + a.name + "' is " + std::string(kindName(m)) +
                  ": expected a value");
    } else {
      appendScalar(a.value, m);
    }
    return a;
  }

  XmlNode* head(const JsonValue& h) {
    XmlNode* el = element("head", h.keyOffset);
    Children kids;
    if (!h.isObject()) {
      error("wrong-json-type", h.offset, "\"head\" must be an object");
      finish(el, {}, kids);
      return el;
    }
    checkDuplicates(h);
    for (const JsonValue& m : h.items) {
      if (m.key == "#comment") continue;
      if (m.key != "meta" && m.key != "component" && m.key != "unit") {
        unexpected(m, "head");
        continue;
      }
      if (!m.isArray()) {
        error("wrong-json-type", m.offset, "\"" + m.key + "\" must be an array of objects");
        continue;
      }
      for (const JsonValue& item : m.items) kids.add(plainElement(m.key, item, m.key));
    }
    finish(el, {}, kids);
    return el;
  }

  // An element whose members are all attributes (meta, ROUTE, connect, ...).
  XmlNode* plainElement(std::string_view name, const JsonValue& obj, std::string_view where) {
    if (!obj.isObject()) {
      error("wrong-json-type", obj.offset,
            "\"" + std::string(where) + "\" entries must be objects, not " +
                std::string(kindName(obj)));
      return nullptr;
    }
    checkDuplicates(obj);
    XmlNode* el = element(name, obj.keyOffset ? obj.keyOffset : obj.offset);
    std::vector<Attr> attrs;
    for (const JsonValue& m : obj.items) {
      if (m.key.starts_with("@"))
        attrs.push_back(attribute(m, FieldType::Unknown, name));
      else if (m.key != "#comment")
        unexpected(m, name);
    }
    finish(el, attrs, {});
    return el;
  }

  XmlNode* sceneElement(const JsonValue& s) {
    XmlNode* el = element("Scene", s.keyOffset);
    Children kids;
    if (!s.isObject()) {
      error("wrong-json-type", s.offset, "\"Scene\" must be an object");
    } else {
      checkDuplicates(s);
      for (const JsonValue& m : s.items) {
        if (m.key == "-children")
          statements(m, kids, "children");
        else if (m.key != "#comment")
          unexpected(m, "Scene");
      }
    }
    finish(el, {}, kids);
    return el;
  }

  // The nodes and statements of a "-name" member: an array of {"Type": {...}} objects, or one.
  // `parent`: the built-in type holding them (nullptr at the top, in fields, unknown parents).
  void statements(const JsonValue& list, Children& kids, std::string_view field,
                  const NodeTypeInfo* parent = nullptr, bool parentUnknown = false) {
    auto one = [&](const JsonValue& item) {
      if (item.kind == Kind::Null) {
        XmlNode* n = element("NULL", item.offset);
        std::vector<Attr> attrs{{"containerField", std::string(field), doc_.at(item.offset)}};
        finish(n, attrs, {});
        kids.add(n);
        return;
      }
      if (!item.isObject()) {
        error("wrong-json-type", item.offset,
              "expected a node or statement object in \"-" + std::string(field) + "\", not " +
                  std::string(kindName(item)));
        return;
      }
      for (const JsonValue& m : item.items) {
        if (m.key == "#comment") continue;
        kids.add(statement(m, field, parent, parentUnknown));
      }
    };
    if (list.isArray()) {
      if (!list.numbers.empty())
        error("wrong-json-type", list.offset,
              "\"-" + std::string(field) + "\" holds numbers; expected node objects");
      for (const JsonValue& item : list.items) one(item);
    } else {
      one(list);
    }
  }

  XmlNode* statement(const JsonValue& m, std::string_view field, const NodeTypeInfo* parent,
                     bool parentUnknown) {
    const std::string& k = m.key;
    if (k == "ROUTE" || k == "IMPORT" || k == "EXPORT") return plainElement(k, m, k);
    if (k == "ProtoDeclare") return protoDeclare(m);
    if (k == "ExternProtoDeclare") return externProtoDeclare(m);
    if (k.empty()) {
      // The scene model reads a node without a type as a reference to an IMPORTed name.
      error("unknown-node", m.keyOffset, "a node type name cannot be empty; the node is skipped");
      return nullptr;
    }
    if (!m.isObject()) {
      error("wrong-json-type", m.offset,
            "node \"" + k + "\" must be an object, not " + std::string(kindName(m)));
      return nullptr;
    }
    return node(m, field, parent, parentUnknown);
  }

  // Whether the child's containerField must be explicit for the reader to put it in `field`:
  // exactly when the XML writer would spell it out (parser/write_xml.cpp), so both encodings
  // read to the same scene.
  static bool explicitContainer(std::string_view type, std::string_view field,
                                const NodeTypeInfo* parent, bool parentUnknown) {
    if (parentUnknown) return field != "children";
    const NodeTypeInfo* info = type == "ProtoInstance" ? nullptr : findNodeType(type);
    if (!info && isHanimAlias(type)) info = findNodeType("HAnim" + std::string(type));
    if (!info) return field != "children";
    if (field != info->containerField) return true;
    if (!parent) return false;
    const FieldInfo* fi = parent->findField(field);
    return !fi || fi->name != field || !isNodeType(fi->type);
  }

  XmlNode* node(const JsonValue& m, std::string_view field, const NodeTypeInfo* parent,
                bool parentUnknown) {
    checkDuplicates(m);
    const bool instance = m.key == "ProtoInstance";
    XmlNode* el = element(m.key, m.keyOffset);
    const NodeTypeInfo* info = instance ? nullptr : findNodeType(m.key);
    if (!info && isHanimAlias(m.key)) info = findNodeType("HAnim" + m.key);
    std::vector<Attr> attrs;
    Children kids;
    const std::string instanceOf =
        instance && member(m, "@name") && member(m, "@name")->kind == Kind::String
            ? member(m, "@name")->string
            : std::string();
    if (!field.empty() && !member(m, "@containerField") &&
        explicitContainer(m.key, field, parent, parentUnknown))
      attrs.push_back({"containerField", std::string(field), doc_.at(m.keyOffset)});
    for (const JsonValue& f : m.items) {
      const std::string& k = f.key;
      if (k.starts_with("@")) {
        FieldType type = FieldType::Unknown;
        std::string_view name = std::string_view(k).substr(1);
        if (name == "DEF" || name == "USE" || name == "containerField" || name == "name") {
          type = FieldType::SFString;
        } else if (info) {
          std::string_view renamed = currentFieldName(info->name, name, {false, versionMajor_});
          const FieldInfo* fi = info->findField(renamed.empty() ? name : renamed);
          if (fi && fi->name == (renamed.empty() ? name : renamed))
            type = legacyFieldType(info->name, fi->name, {false, versionMajor_}).value_or(fi->type);
        }
        attrs.push_back(attribute(f, type, m.key));
      } else if (k.starts_with("-")) {
        const bool unknownHere = !info && !instance;
        statements(f, kids, std::string_view(k).substr(1), info, unknownHere);
      } else if (k == "IS") {
        kids.add(isElement(f));
      } else if (k == "field") {
        fieldList(f, kids, "field", m.key);
      } else if (k == "fieldValue" && instance) {
        fieldList(f, kids, "fieldValue", instanceOf);
      } else if (k == "#sourceCode" || k == "#sourceText") {
        kids.add(sourceCode(f));
      } else if (k != "#comment") {
        unexpected(f, m.key);
      }
    }
    finish(el, attrs, kids);
    return el;
  }

  XmlNode* sourceCode(const JsonValue& f) {
    std::string text;
    if (f.kind == Kind::String) {
      text = f.string;
    } else if (f.isArray() && f.numbers.empty() && allItems(f, Kind::String)) {
      for (std::size_t i = 0; i < f.items.size(); ++i) text += (i ? "\n" : "") + f.items[i].string;
    } else {
      error("wrong-json-type", f.offset, "\"" + f.key + "\" must be an array of strings");
      return nullptr;
    }
    XmlNode* c = tree_.arena.make<XmlNode>();
    c->kind = XmlKind::Cdata;
    c->line = doc_.at(f.keyOffset).line;
    c->text = tree_.arena.copy(text);
    return c;
  }

  XmlNode* isElement(const JsonValue& f) {
    XmlNode* el = element("IS", f.keyOffset);
    Children kids;
    const JsonValue* connects = f.isObject() ? member(f, "connect") : nullptr;
    if (!connects || !connects->isArray()) {
      error("wrong-json-type", f.offset, "\"IS\" must be {\"connect\": [ ... ]}");
    } else {
      for (const JsonValue& c : connects->items) kids.add(plainElement("connect", c, "connect"));
    }
    finish(el, {}, kids);
    return el;
  }

  // "field" declarations (interfaces, Script fields) or a ProtoInstance's "fieldValue"s.
  void fieldList(const JsonValue& f, Children& kids, std::string_view name,
                 const std::string& proto) {
    if (!f.isArray()) {
      error("wrong-json-type", f.offset, "\"" + f.key + "\" must be an array of objects");
      return;
    }
    for (const JsonValue& d : f.items) kids.add(fieldElement(name, d, proto));
  }

  XmlNode* fieldElement(std::string_view name, const JsonValue& obj, const std::string& proto) {
    if (!obj.isObject()) {
      error("wrong-json-type", obj.offset,
            "\"" + std::string(name) + "\" entries must be objects, not " +
                std::string(kindName(obj)));
      return nullptr;
    }
    checkDuplicates(obj);
    XmlNode* el = element(name, obj.offset);
    std::vector<Attr> attrs;
    Children kids;
    const JsonValue* n = member(obj, "@name");
    const std::string fieldName = n && n->kind == Kind::String ? n->string : std::string();
    FieldType type = FieldType::Unknown;
    if (name == "field") {
      const JsonValue* t = member(obj, "@type");
      if (t && t->kind == Kind::String) type = fieldTypeFromName(t->string).value_or(type);
    } else if (auto it = protoTypes_.find(proto); it != protoTypes_.end()) {
      if (auto ft = it->second.find(fieldName); ft != it->second.end()) type = ft->second;
    }
    for (const JsonValue& m : obj.items) {
      if (m.key == "@value") {
        attrs.push_back(attribute(m, type, std::string(name) + " '" + fieldName + "'"));
      } else if (m.key.starts_with("@")) {
        attrs.push_back(attribute(m, FieldType::Unknown, name));
      } else if (m.key.starts_with("-")) {
        statements(m, kids, {});
      } else if (m.key != "#comment") {
        unexpected(m, name);
      }
    }
    if (name == "field" && !interfaceOf_.empty()) protoTypes_[interfaceOf_][fieldName] = type;
    finish(el, attrs, kids);
    return el;
  }

  XmlNode* protoDeclare(const JsonValue& m) {
    if (!m.isObject()) return plainElement("ProtoDeclare", m, "ProtoDeclare");
    checkDuplicates(m);
    XmlNode* el = element("ProtoDeclare", m.keyOffset);
    std::vector<Attr> attrs;
    Children kids;
    const JsonValue* n = member(m, "@name");
    const std::string name = n && n->kind == Kind::String ? n->string : std::string();
    for (const JsonValue& f : m.items) {
      if (f.key.starts_with("@")) {
        attrs.push_back(attribute(f, FieldType::SFString, "ProtoDeclare"));
      } else if (f.key == "ProtoInterface") {
        XmlNode* pi = element("ProtoInterface", f.keyOffset);
        Children fields;
        const JsonValue* list = f.isObject() ? member(f, "field") : nullptr;
        if (f.isObject() && list) {
          interfaceOf_ = name;
          fieldList(*list, fields, "field", name);
          interfaceOf_.clear();
        } else if (!f.isObject() || !f.items.empty()) {
          error("wrong-json-type", f.offset, "\"ProtoInterface\" must be {\"field\": [ ... ]}");
        }
        finish(pi, {}, fields);
        kids.add(pi);
      } else if (f.key == "ProtoBody") {
        XmlNode* pb = element("ProtoBody", f.keyOffset);
        Children body;
        const JsonValue* list = f.isObject() ? member(f, "-children") : nullptr;
        if (list)
          statements(*list, body, "children");
        else
          error("wrong-json-type", f.offset, "\"ProtoBody\" must be {\"-children\": [ ... ]}");
        finish(pb, {}, body);
        kids.add(pb);
      } else if (f.key != "#comment") {
        unexpected(f, "ProtoDeclare");
      }
    }
    finish(el, attrs, kids);
    return el;
  }

  XmlNode* externProtoDeclare(const JsonValue& m) {
    if (!m.isObject()) return plainElement("ExternProtoDeclare", m, "ExternProtoDeclare");
    checkDuplicates(m);
    XmlNode* el = element("ExternProtoDeclare", m.keyOffset);
    std::vector<Attr> attrs;
    Children kids;
    for (const JsonValue& f : m.items) {
      if (f.key == "@url")
        attrs.push_back(attribute(f, FieldType::MFString, "ExternProtoDeclare"));
      else if (f.key.starts_with("@"))
        attrs.push_back(attribute(f, FieldType::SFString, "ExternProtoDeclare"));
      else if (f.key == "field")
        fieldList(f, kids, "field", {});
      else if (f.key != "#comment")
        unexpected(f, "ExternProtoDeclare");
    }
    finish(el, attrs, kids);
    return el;
  }

  const JsonDocument& doc_;
  const std::string& file_;
  Diagnostics& diags_;
  XmlTree& tree_;
  XmlTreeLocations& locs_;
  int versionMajor_ = 4;
  std::string interfaceOf_;  // the ProtoDeclare whose interface is being read
  std::unordered_map<std::string, std::unordered_map<std::string, FieldType>> protoTypes_;
};

}  // namespace

bool jsonToXmlTree(const JsonDocument& doc, const std::string& file, Diagnostics& diagnostics,
                   XmlTree& tree, XmlTreeLocations& locations) {
  return Converter(doc, file, diagnostics, tree, locations).run();
}

}  // namespace hanim::parser::detail
