// The X3D JSON writer (ISO/IEC 19776-5), in the form X3DJSONLD and X_ITE read: a node is
// {"Type": {...}}, a field "@name": value (numbers, booleans, strings, flat arrays), the nodes of
// a field "-name" (an array for MFNode, an object for SFNode), PROTOs, ROUTEs and IS as the XML
// encoding's elements of the same names. It mirrors the XML writer (parser/write_xml.cpp),
// whose DEF/USE and PROTO rules (parser/detail/write_common.h) it shares.
#include <string>

#include "parser/detail/utf8.h"
#include "parser/detail/write_common.h"
#include "parser/node_table.h"

namespace hanim::parser::detail::writer {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// A JSON string. Malformed UTF-8, which JSON cannot hold, becomes U+FFFD: false when it did.
bool appendString(std::string& out, std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  bool exact = true;
  out += '"';
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      if (const std::size_t len = utf8Length(s, i); len > 0) {
        out.append(s.substr(i, len));
        i += len - 1;
      } else {
        out += kReplacement;
        exact = false;
      }
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (u < 0x20) {
          out += "\\u00";
          out += kHex[u >> 4];
          out += kHex[u & 15];
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return exact;
}

// Whether a value is short enough to keep its node on one line.
bool shortValue(const FieldValue& v) {
  if (v.numbers.size() > 16 || v.strings.size() > 4 || v.raw.size() > 40) return false;
  for (const std::string& s : v.strings)
    if (s.size() > 40) return false;
  return !isNodeType(v.type) || v.nodes.empty();
}

class JsonWriter {
 public:
  explicit JsonWriter(WriteContext& ctx) : ctx_(ctx) {}

  std::string run() {
    const Scene& s = ctx_.scene;
    const std::string version = x3dVersionFor(s, ctx_.options);
    open('{');
    key("X3D");
    open('{');
    member("encoding", "UTF-8");
    member("@profile", s.profile.empty() ? std::string("Immersive") : s.profile);
    member("@version", version);
    member("@xsd:noNamespaceSchemaLocation",
           "https://www.web3d.org/specifications/x3d-" + version + ".xsd");
    member("JSON schema",
           "https://www.web3d.org/specifications/x3d-" + version + "-JSONSchema.json");
    head();
    key("Scene");
    open('{');
    Scope scope;
    body(s.body, scope);
    close('}');
    close('}');
    close('}');
    out_ += '\n';
    return std::move(out_);
  }

 private:
  WriteContext& ctx_;
  std::string out_;
  std::vector<bool> first_;  // per open array / object: nothing written in it yet
  int inline_ = 0;           // > 0: members and elements on the current line
  SourceLoc where_;          // of the node or field being written, for warnings

  // Everything written while one lives stays on one line.
  struct OneLine {
    explicit OneLine(JsonWriter& w, bool on = true) : w_(w), on_(on) { w_.inline_ += on_; }
    ~OneLine() { w_.inline_ -= on_; }
    JsonWriter& w_;
    bool on_;
  };

  void newline() {
    out_ += '\n';
    out_.append(first_.size() * static_cast<std::size_t>(ctx_.options.indent), ' ');
  }
  void open(char c) {
    out_ += c;
    first_.push_back(true);
  }
  void close(char c) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty && !inline_) newline();
    out_ += c;
  }
  // Before an array element or object member: the comma and the line break.
  void item() {
    const bool first = first_.empty() || first_.back();
    if (!first_.empty()) first_.back() = false;
    if (inline_) {
      if (!first) out_ += ", ";
      return;
    }
    if (!first) out_ += ',';
    newline();
  }
  void string(std::string_view s) {
    if (!appendString(out_, s))
      ctx_.warn("json-cannot-express", where_,
                "X3D JSON cannot hold malformed UTF-8 (written as U+FFFD)");
  }
  void key(std::string_view k) {
    item();
    string(k);
    out_ += ": ";
  }
  void member(std::string_view k, std::string_view v) {
    key(k);
    string(v);
  }
  // {"NAME": { — the wrapper object of a node or statement, which adds no indentation of its own.
  void wrapOpen(std::string_view name, bool asElement = true) {
    if (asElement) item();
    out_ += '{';
    string(name);
    out_ += ": ";
    open('{');
  }
  void wrapClose() {
    close('}');
    out_ += '}';
  }

  void number(double d) { out_ += formatNumber(d); }
  // An array on one line: numbers, booleans or strings.
  template <typename Each>
  void inlineArray(std::size_t n, Each each) {
    out_ += '[';
    for (std::size_t i = 0; i < n; ++i) {
      if (i) out_ += ", ";
      each(i);
    }
    out_ += ']';
  }

  void value(const FieldValue& v) {
    const FieldType t = v.type;
    if (t == FieldType::Unknown) return string(v.raw);
    if (t == FieldType::SFString) return string(v.strings.empty() ? std::string() : v.strings[0]);
    if (t == FieldType::MFString)
      return inlineArray(v.strings.size(), [&](std::size_t i) { string(v.strings[i]); });
    if (t == FieldType::SFBool) {
      out_ += !v.numbers.empty() && v.numbers[0] != 0 ? "true" : "false";
      return;
    }
    if (t == FieldType::MFBool)
      return inlineArray(v.numbers.size(),
                         [&](std::size_t i) { out_ += v.numbers[i] != 0 ? "true" : "false"; });
    if (!isMultiple(t) && componentCount(t) == 1)
      return number(v.numbers.empty() ? 0 : v.numbers[0]);
    inlineArray(v.numbers.size(), [&](std::size_t i) { number(v.numbers[i]); });
  }

  // "name": [{...}, ...] with one line per entry.
  template <typename T, typename Each>
  void entries(std::string_view name, const std::vector<T>& list, Each each) {
    if (list.empty()) return;
    key(name);
    open('[');
    for (const T& e : list) {
      item();
      OneLine line(*this);
      open('{');
      each(e);
      close('}');
    }
    close(']');
  }

  void head() {
    const Scene& s = ctx_.scene;
    if (s.components.empty() && s.units.empty() && s.metas.empty()) return;
    key("head");
    open('{');
    entries("component", s.components, [&](const Component& c) {
      member("@name", c.name);
      key("@level");
      out_ += std::to_string(c.level);
    });
    entries("unit", s.units, [&](const Unit& u) {
      member("@category", u.category);
      member("@name", u.name);
      key("@conversionFactor");
      number(u.conversionFactor);
    });
    entries("meta", s.metas, [&](const Meta& m) {
      if (!m.name.empty()) member("@name", m.name);
      member("@content", m.content);
      for (const auto& [k, v] : m.extra) member("@" + k, v);
    });
    close('}');
  }

  // The statements of the scene or a ProtoBody as its "-children" array.
  void body(const Body& b, Scope& scope) {
    key("-children");
    open('[');
    for (const Statement& st : b.statements) {
      if (const NodePtr* n = std::get_if<NodePtr>(&st)) {
        if (*n) node(*n, scope);  // a NULL root statement means nothing
      } else if (const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&st)) {
        if (*p) proto(**p, scope);
      } else if (const Route* r = std::get_if<Route>(&st)) {
        statement("ROUTE", {{"@fromNode", r->fromNode},
                            {"@fromField", r->fromField},
                            {"@toNode", r->toNode},
                            {"@toField", r->toField}});
      } else if (const Import* im = std::get_if<Import>(&st)) {
        std::vector<std::pair<std::string, std::string>> attrs{{"@inlineDEF", im->inlineDef},
                                                               {"@importedDEF", im->exportedName}};
        if (!im->as.empty()) attrs.emplace_back("@AS", im->as);
        statement("IMPORT", attrs);
      } else if (const Export* ex = std::get_if<Export>(&st)) {
        std::vector<std::pair<std::string, std::string>> attrs{{"@localDEF", ex->localDef}};
        if (!ex->as.empty()) attrs.emplace_back("@AS", ex->as);
        statement("EXPORT", attrs);
      }
    }
    close(']');
  }

  // {"NAME": {"@a": "v", ...}} as an array element, on one line.
  void statement(std::string_view name,
                 const std::vector<std::pair<std::string, std::string>>& attrs) {
    item();
    OneLine line(*this);
    wrapOpen(name, false);
    for (const auto& [k, v] : attrs) member(k, v);
    wrapClose();
  }

  void proto(const ProtoDecl& p, Scope& scope) {
    where_ = p.loc;
    wrapOpen(p.external ? "ExternProtoDeclare" : "ProtoDeclare");
    member("@name", p.name);
    if (p.external) {
      key("@url");
      inlineArray(p.urls.size(), [&](std::size_t i) { string(p.urls[i]); });
    }
    if (!p.appinfo.empty()) member("@appinfo", p.appinfo);
    if (!p.documentation.empty()) member("@documentation", p.documentation);
    scope.protoNames.insert(p.name);
    if (p.external) {
      fieldDecls(p.interface, false, scope);
    } else {
      if (!p.interface.empty()) {
        key("ProtoInterface");
        open('{');
        fieldDecls(p.interface, true, scope);
        close('}');
      }
      key("ProtoBody");
      open('{');
      Scope inner;
      inner.protoNames = scope.protoNames;
      body(p.body, inner);
      close('}');
    }
    wrapClose();
  }

  // "field": [{"@name", "@type", "@accessType", "@value" or "-children"}], one line each unless
  // it holds nodes.
  void fieldDecls(const std::vector<FieldDecl>& fields, bool withValues, Scope& scope) {
    if (fields.empty()) return;
    key("field");
    open('[');
    for (const FieldDecl& f : fields) {
      where_ = f.loc;
      const bool withValue = withValues && f.hasValue;
      const bool nodes = withValue && isNodeType(declValueType(f)) && !f.value.nodes.empty();
      item();
      OneLine line(*this, !nodes);
      open('{');
      member("@name", f.name);
      member("@type", f.type == FieldType::Unknown && !f.typeName.empty()
                          ? std::string_view(f.typeName)
                          : fieldTypeName(f.type));
      member("@accessType", accessTypeName(f.access));
      if (!f.appinfo.empty()) member("@appinfo", f.appinfo);
      if (!f.documentation.empty()) member("@documentation", f.documentation);
      if (withValue) ctx_.checkFinite(f.value, f.name, f.loc);
      if (withValue && !isNodeType(declValueType(f))) {
        key("@value");
        value(f.value);
      } else if (nodes) {
        nodeList(f.value.nodes, "children", scope, false);
      }
      close('}');
    }
    close(']');
  }

  // "-name": the nodes as an array, or one node object for an SFNode field.
  void nodeList(const std::vector<NodePtr>& nodes, const std::string& name, Scope& scope,
                bool single) {
    key("-" + name);
    if (single && nodes.size() == 1 && nodes[0]) {
      node(nodes[0], scope, false);
      return;
    }
    open('[');
    for (const NodePtr& c : nodes) node(c, scope);
    close(']');
  }

  static std::string_view typeName(const Node& n, bool proto) {
    if (proto) return "ProtoInstance";
    if (!n.type.empty()) return n.type;
    return n.info ? n.info->name : std::string_view("Group");
  }

  // A node with a few short values and nothing nested is written on one line.
  static bool oneLine(const Node& n, bool proto) {
    if (proto || !n.is.empty() || !n.userFields.empty()) return false;
    int written = 0;
    for (const Field& f : n.fields) {
      if (!shortValue(f.value)) return false;
      written += !isNodeType(f.value.type);  // empty node fields are not written
    }
    return written <= 4;
  }

  // A node as an array element ({"Type": {...}}), or, `asElement` false, as the value of the
  // key just written. The containing field is the key above it, so no containerField is needed.
  void node(const NodePtr& np, Scope& scope, bool asElement = true) {
    if (!np) {
      if (asElement) item();
      out_ += "null";  // an empty slot of an MFNode list
      return;
    }
    const Node& n = *np;
    where_ = n.loc;
    const bool proto = isProtoInstance(n, scope);
    const std::string& def = ctx_.defs.of(n);
    const bool use = !def.empty() && (scope.written.count(&n) || isImportedReference(n));
    if (asElement) item();
    OneLine line(*this, use || oneLine(n, proto));
    wrapOpen(typeName(n, proto), false);
    if (proto) member("@name", n.type);
    if (use) {
      member("@USE", def);
      wrapClose();
      return;
    }
    scope.written.insert(&n);
    if (!def.empty()) member("@DEF", def);
    for (const Field& f : n.fields) {
      ctx_.checkFinite(f.value, n.type + "." + f.name, f.loc);
      if (proto || isNodeType(f.value.type)) continue;
      key("@" + f.name);
      value(f.value);
    }
    fieldDecls(n.userFields, true, scope);
    if (!n.is.empty()) {
      key("IS");
      open('{');
      entries("connect", n.is, [&](const IsConnection& c) {
        member("@nodeField", c.nodeField);
        member("@protoField", c.protoField);
      });
      close('}');
    }
    if (proto) {
      fieldValues(n, scope);
    } else {
      for (const Field& f : n.fields)
        if (isNodeType(f.value.type) && !f.value.nodes.empty())
          nodeList(f.value.nodes, f.name, scope, f.value.type == FieldType::SFNode);
    }
    wrapClose();
  }

  void fieldValues(const Node& n, Scope& scope) {
    if (n.fields.empty()) return;
    key("fieldValue");
    open('[');
    for (const Field& f : n.fields) {
      const bool nodes = isNodeType(f.value.type) && !f.value.nodes.empty();
      item();
      OneLine line(*this, !nodes);
      open('{');
      member("@name", f.name);
      if (!isNodeType(f.value.type)) {
        key("@value");
        value(f.value);
      } else if (nodes) {
        nodeList(f.value.nodes, "children", scope, false);
      }
      close('}');
    }
    close(']');
  }
};

}  // namespace

std::string writeJson(const Scene& scene, Diagnostics& diagnostics, const WriteOptions& options) {
  WriteContext ctx(scene, diagnostics, options);
  return JsonWriter(ctx).run();
}

}  // namespace hanim::parser::detail::writer
