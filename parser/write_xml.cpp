// The X3D XML writer: nodes as elements, fields as attributes, SFNode/MFNode values as child
// elements placed by containerField.
#include <string>

#include "parser/detail/utf8.h"
#include "parser/detail/write_common.h"
#include "parser/node_table.h"

namespace hanim::parser::detail::writer {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Attribute values are delimited by '. Line breaks and tabs become character references because
// XML attribute-value normalisation would turn literal ones into spaces. What XML 1.0 cannot
// hold at all, even as a reference (malformed UTF-8, C0 controls but tab, LF and CR, U+FFFE and
// U+FFFF), becomes U+FFFD; returns false when that happened, so the caller can say so.
bool appendEscaped(std::string& out, std::string_view s) {
  bool exact = true;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      const std::size_t len = utf8Length(s, i);
      const bool nonChar = len == 3 && u == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
                           static_cast<unsigned char>(s[i + 2]) >= 0xBE;
      if (len == 0 || nonChar) {
        out += kReplacement;
        exact = false;
        if (nonChar) i += 2;
      } else {
        out.append(s.substr(i, len));
        i += len - 1;
      }
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        if (u < 0x20) {
          out += kReplacement;
          exact = false;
        } else {
          out += c;
        }
    }
  }
  return exact;
}

// `name` as an XML Name: ASCII letters, '_' and ':' anywhere, digits, '-' and '.' after the
// first character, and well-formed UTF-8 beyond ASCII; anything else becomes '_'. False when
// something had to change.
bool appendXmlName(std::string& out, std::string_view name) {
  bool exact = !name.empty();
  if (name.empty()) out += '_';
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto u = static_cast<unsigned char>(name[i]);
    if (u >= 0x80) {
      if (const std::size_t len = utf8Length(name, i); len > 0) {
        out.append(name.substr(i, len));
        i += len - 1;
        continue;
      }
    } else if ((u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' || u == ':' ||
               (i > 0 && ((u >= '0' && u <= '9') || u == '-' || u == '.'))) {
      out += name[i];
      continue;
    }
    out += '_';
    exact = false;
  }
  return exact;
}

// MFString attribute syntax: "a" "b", with \" and \\ inside the quotes.
std::string mfStringText(const std::vector<std::string>& strings) {
  std::string out;
  for (const std::string& s : strings) {
    if (!out.empty()) out += ' ';
    out += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  return out;
}

// The attribute text of a non-node value; tuples of MF values are separated by commas.
std::string valueText(const FieldValue& v) {
  FieldType t = v.type;
  if (t == FieldType::Unknown) return v.raw;
  if (t == FieldType::SFString) return v.strings.empty() ? std::string() : v.strings[0];
  if (t == FieldType::MFString) return mfStringText(v.strings);
  std::string out;
  if (isBoolType(t)) {
    for (std::size_t i = 0; i < v.numbers.size(); ++i)
      out += std::string(i ? " " : "") + (v.numbers[i] != 0 ? "true" : "false");
    return out;
  }
  std::size_t c = static_cast<std::size_t>(componentCount(t));
  // SF values, images and MF values of single numbers: one run; tuples apart by commas.
  if (c <= 1 || !isMultiple(t)) {
    appendNumbers(out, v, 0, v.numbers.size());
    return out;
  }
  for (std::size_t i = 0; i < v.numbers.size(); i += c) {
    if (i) out += ", ";
    appendNumbers(out, v, i, c);
  }
  return out;
}

class XmlWriter {
 public:
  explicit XmlWriter(WriteContext& ctx) : ctx_(ctx) {}

  std::string run() {
    const Scene& s = ctx_.scene;
    std::string version = x3dVersionFor(s, ctx_.options);
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out_ += "<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D " + version +
            "//EN\" \"https://www.web3d.org/specifications/x3d-" + version + ".dtd\">\n";
    out_ += "<X3D";
    attr("profile", s.profile.empty() ? std::string("Immersive") : s.profile);
    attr("version", version);
    attr("xmlns:xsd", "http://www.w3.org/2001/XMLSchema-instance");
    attr("xsd:noNamespaceSchemaLocation",
         "https://www.web3d.org/specifications/x3d-" + version + ".xsd");
    out_ += ">";
    head(1);
    newline(1);
    out_ += "<Scene>";
    Scope scope;
    body(s.body, scope, 2);
    newline(1);
    out_ += "</Scene>\n</X3D>\n";
    return std::move(out_);
  }

 private:
  WriteContext& ctx_;
  std::string out_;

  void newline(int depth) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(depth * ctx_.options.indent), ' ');
  }
  void attr(std::string_view name, std::string_view value) {
    out_ += ' ';
    if (!appendXmlName(out_, name)) cannotExpress("the name '" + std::string(name) + "'");
    out_ += "='";
    if (!appendEscaped(out_, value))
      cannotExpress("characters in the value of '" + std::string(name) + "' (written as U+FFFD)");
    out_ += '\'';
  }
  // Where the last node or field being written came from, for the warnings below.
  SourceLoc where_;
  void cannotExpress(const std::string& what) {
    ctx_.warn("xml-cannot-express", where_,
              "X3D XML cannot hold " + what + ": malformed UTF-8 or a character XML forbids");
  }

  void head(int depth) {
    const Scene& s = ctx_.scene;
    if (s.components.empty() && s.units.empty() && s.metas.empty()) return;
    newline(depth);
    out_ += "<head>";
    for (const Component& c : s.components) {
      newline(depth + 1);
      out_ += "<component";
      attr("name", c.name);
      attr("level", std::to_string(c.level));
      out_ += "/>";
    }
    for (const Unit& u : s.units) {
      newline(depth + 1);
      out_ += "<unit";
      attr("category", u.category);
      attr("name", u.name);
      attr("conversionFactor", formatNumber(u.conversionFactor));
      out_ += "/>";
    }
    for (const Meta& m : s.metas) {
      newline(depth + 1);
      out_ += "<meta";
      if (!m.name.empty()) attr("name", m.name);
      attr("content", m.content);
      for (const auto& [k, v] : m.extra) attr(k, v);
      out_ += "/>";
    }
    newline(depth);
    out_ += "</head>";
  }

  void body(const Body& b, Scope& scope, int depth) {
    for (const Statement& st : b.statements) {
      if (const NodePtr* n = std::get_if<NodePtr>(&st)) {
        if (*n) node(*n, nullptr, scope, depth);  // a NULL root statement means nothing
      } else if (const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&st)) {
        if (*p) proto(**p, scope, depth);
      } else if (const Route* r = std::get_if<Route>(&st)) {
        newline(depth);
        out_ += "<ROUTE";
        attr("fromNode", r->fromNode);
        attr("fromField", r->fromField);
        attr("toNode", r->toNode);
        attr("toField", r->toField);
        out_ += "/>";
      } else if (const Import* im = std::get_if<Import>(&st)) {
        newline(depth);
        out_ += "<IMPORT";
        attr("inlineDEF", im->inlineDef);
        attr("importedDEF", im->exportedName);
        if (!im->as.empty()) attr("AS", im->as);
        out_ += "/>";
      } else if (const Export* ex = std::get_if<Export>(&st)) {
        newline(depth);
        out_ += "<EXPORT";
        attr("localDEF", ex->localDef);
        if (!ex->as.empty()) attr("AS", ex->as);
        out_ += "/>";
      }
    }
  }

  void proto(const ProtoDecl& p, Scope& scope, int depth) {
    newline(depth);
    out_ += p.external ? "<ExternProtoDeclare" : "<ProtoDeclare";
    attr("name", p.name);
    if (p.external) attr("url", mfStringText(p.urls));
    if (!p.appinfo.empty()) attr("appinfo", p.appinfo);
    if (!p.documentation.empty()) attr("documentation", p.documentation);
    out_ += ">";
    scope.protoNames.insert(p.name);
    int fieldDepth = depth + 1;
    if (!p.external) {
      fieldDepth = depth + 2;
      if (!p.interface.empty()) {
        newline(depth + 1);
        out_ += "<ProtoInterface>";
      }
    }
    for (const FieldDecl& f : p.interface) fieldDecl(f, !p.external, scope, fieldDepth);
    if (p.external) {
      newline(depth);
      out_ += "</ExternProtoDeclare>";
      return;
    }
    if (!p.interface.empty()) {
      newline(depth + 1);
      out_ += "</ProtoInterface>";
    }
    newline(depth + 1);
    out_ += "<ProtoBody>";
    Scope inner;
    inner.protoNames = scope.protoNames;
    body(p.body, inner, depth + 2);
    newline(depth + 1);
    out_ += "</ProtoBody>";
    newline(depth);
    out_ += "</ProtoDeclare>";
  }

  // <field name type accessType [value]> with node values as child elements.
  void fieldDecl(const FieldDecl& f, bool withValue, Scope& scope, int depth) {
    where_ = f.loc;
    newline(depth);
    out_ += "<field";
    attr("name", f.name);
    attr("type", f.type == FieldType::Unknown && !f.typeName.empty() ? std::string_view(f.typeName)
                                                                     : fieldTypeName(f.type));
    attr("accessType", accessTypeName(f.access));
    if (!f.appinfo.empty()) attr("appinfo", f.appinfo);
    if (!f.documentation.empty()) attr("documentation", f.documentation);
    withValue = withValue && f.hasValue;
    if (withValue) ctx_.checkFinite(f.value, f.name, f.loc);
    const bool nodes = isNodeType(declValueType(f));
    if (withValue && !nodes) attr("value", valueText(f.value));
    if (!withValue || !nodes || f.value.nodes.empty()) {
      out_ += "/>";
      return;
    }
    out_ += ">";
    for (const NodePtr& c : f.value.nodes) node(c, nullptr, scope, depth + 1);
    newline(depth);
    out_ += "</field>";
  }

  // containerField is written only where the reader could not infer it: when the containing
  // field differs from the child type's default ("children" for PROTO instances), and for
  // unknown types, and for any child of an unknown parent (the reader puts those in 'children'),
  // whenever the field is not "children" or the source spelled one out. A
  // built-in node also keeps one spelled out for the field it is in (HAnimMotion's 'motions',
  // which viewers with an older default need).
  void containerField(const Node& n, bool proto, const std::string* field, bool unknownParent) {
    if (!field) return;
    const NodeTypeInfo* info = proto ? nullptr : typeInfo(n);
    bool needed;
    if (unknownParent)  // the reader puts what is not spelled out in 'children'
      needed = *field != "children" || !n.containerField.empty();
    else if (info)
      needed = *field != info->containerField || n.containerField == *field;
    else if (proto)
      needed = *field != "children";
    else
      needed = *field != "children" || !n.containerField.empty();
    if (needed) attr("containerField", *field);
  }

  // The element name; a reference to an IMPORTed node has no type of its own, and the reader
  // ignores the element name of a USE, so it is named after its type info or as a Group.
  static std::string_view elementName(const Node& n, bool proto) {
    if (proto) return "ProtoInstance";
    if (!n.type.empty()) return n.type;
    return n.info ? n.info->name : std::string_view("Group");
  }
  void open(const Node& n, bool proto) {
    out_ += '<';
    if (!appendXmlName(out_, elementName(n, proto)))
      cannotExpress("the node type name '" + n.type + "' (invalid characters became '_')");
    if (proto) attr("name", n.type);
  }
  void close(const Node& n, bool proto) {
    out_ += "</";
    appendXmlName(out_, elementName(n, proto));
    out_ += '>';
  }

  // `field`: the containing field of a node child, nullptr at the top of a body or inside
  // <field>/<fieldValue>, where no containerField is needed.
  void node(const NodePtr& np, const std::string* field, Scope& scope, int depth,
            bool unknownParent = false) {
    if (!np) {
      // An empty slot of an MFNode list, in X_ITE's spelling (the XML reader accepts it); its
      // containerField is always given since there is no node type to infer it from.
      newline(depth);
      out_ += "<NULL";
      if (field) attr("containerField", *field);
      out_ += "/>";
      return;
    }
    const Node& n = *np;
    where_ = n.loc;
    bool proto = isProtoInstance(n, scope);
    const std::string& def = ctx_.defs.of(n);
    newline(depth);
    open(n, proto);
    if (!def.empty() && (scope.written.count(&n) || isImportedReference(n))) {
      attr("USE", def);
      containerField(n, proto, field, unknownParent);
      out_ += "/>";
      return;
    }
    scope.written.insert(&n);
    if (!def.empty()) attr("DEF", def);
    bool hasChildren = !n.is.empty() || !n.userFields.empty();
    for (const Field& f : n.fields) {
      ctx_.checkFinite(f.value, n.type + "." + f.name, f.loc);
      if (proto || isNodeType(f.value.type)) {
        hasChildren = hasChildren || proto || !f.value.nodes.empty();
        continue;
      }
      attr(f.name, valueText(f.value));
    }
    containerField(n, proto, field, unknownParent);
    if (!hasChildren) {
      out_ += "/>";
      return;
    }
    out_ += '>';
    // The schema's order: <field> (Script, shaders) or <fieldValue> (ProtoInstance), then <IS>,
    // then child nodes.
    for (const FieldDecl& f : n.userFields) fieldDecl(f, true, scope, depth + 1);
    if (proto)
      for (const Field& f : n.fields) fieldValue(f, scope, depth + 1);
    isConnections(n, depth + 1);
    for (const Field& f : n.fields) {
      if (!proto && isNodeType(f.value.type)) {
        const bool unknown = n.unknownType || !typeInfo(n);
        for (const NodePtr& c : f.value.nodes) node(c, &f.name, scope, depth + 1, unknown);
      }
    }
    newline(depth);
    close(n, proto);
  }

  void isConnections(const Node& n, int depth) {
    if (n.is.empty()) return;
    newline(depth);
    out_ += "<IS>";
    for (const IsConnection& c : n.is) {
      newline(depth + 1);
      out_ += "<connect";
      attr("nodeField", c.nodeField);
      attr("protoField", c.protoField);
      out_ += "/>";
    }
    newline(depth);
    out_ += "</IS>";
  }

  void fieldValue(const Field& f, Scope& scope, int depth) {
    newline(depth);
    out_ += "<fieldValue";
    attr("name", f.name);
    if (!isNodeType(f.value.type)) {
      attr("value", valueText(f.value));
      out_ += "/>";
      return;
    }
    if (f.value.nodes.empty()) {
      out_ += "/>";
      return;
    }
    out_ += '>';
    for (const NodePtr& c : f.value.nodes) node(c, nullptr, scope, depth + 1);
    newline(depth);
    out_ += "</fieldValue>";
  }
};

}  // namespace

std::string writeXml(const Scene& scene, Diagnostics& diagnostics, const WriteOptions& options) {
  WriteContext ctx(scene, diagnostics, options);
  return XmlWriter(ctx).run();
}

}  // namespace hanim::parser::detail::writer
