// The classic writers: X3D classic (.x3dv) and VRML97 (.wrl) share the syntax; VRML97 differs in
// its header, access-type keywords, a few field names, and in what it cannot express (warned).
#include <string>
#include <vector>

#include "parser/classic_lexer.h"
#include "parser/detail/write_common.h"
#include "parser/node_table.h"

namespace hanim::parser::detail::writer {
namespace {

constexpr std::size_t kWrapColumn = 100;

bool inVrml97(FieldType t) {
  switch (t) {
    case FieldType::SFBool:
    case FieldType::SFInt32:
    case FieldType::MFInt32:
    case FieldType::SFFloat:
    case FieldType::MFFloat:
    case FieldType::SFTime:
    case FieldType::MFTime:
    case FieldType::SFString:
    case FieldType::MFString:
    case FieldType::SFVec2f:
    case FieldType::MFVec2f:
    case FieldType::SFVec3f:
    case FieldType::MFVec3f:
    case FieldType::SFRotation:
    case FieldType::MFRotation:
    case FieldType::SFColor:
    case FieldType::MFColor:
    case FieldType::SFImage:
    case FieldType::SFNode:
    case FieldType::MFNode:
    case FieldType::Unknown:
      return true;
    default:
      return false;
  }
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

// Raw text of an unknown node's field. Text kept from an XML attribute may not be classic
// syntax (a bare word would end the field early), so it is quoted unless it already looks like
// a classic value.
bool looksLikeClassicValue(std::string_view raw) {
  std::size_t i = raw.find_first_not_of(" \t\r\n,");
  if (i == std::string_view::npos) return false;
  char c = raw[i];
  if (c == '"' || c == '[' || c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9'))
    return true;
  std::string_view word = raw.substr(i);
  for (std::string_view w : {"TRUE", "FALSE", "NULL", "true", "false"})
    if (word == w) return true;
  return false;
}

class ClassicWriter {
 public:
  ClassicWriter(WriteContext& ctx, bool vrml97) : ctx_(ctx), vrml97_(vrml97) {}

  std::string run() {
    header();
    Scope scope;
    body(ctx_.scene.body, scope, 0);
    return std::move(out_);
  }

 private:
  WriteContext& ctx_;
  bool vrml97_;
  std::string out_;
  std::size_t lineStart_ = 0;

  void newline(int depth) {
    out_ += '\n';
    lineStart_ = out_.size();
    out_.append(static_cast<std::size_t>(depth * ctx_.options.indent), ' ');
  }
  // Breaks long MF values over lines, indented one level deeper than the field.
  void separator(int depth) {
    if (out_.size() - lineStart_ > kWrapColumn)
      newline(depth + 1);
    else
      out_ += ' ';
  }
  void cannot(SourceLoc loc, const std::string& what) {
    ctx_.warn("vrml97-cannot-express", loc, "VRML97 cannot express " + what);
  }
  // XML allows names that this syntax cannot spell (a space in a field name, ':' in X3D): they
  // are written as they are, with a warning that they will not read back.
  void checkSpelling(SourceLoc loc, const std::string& what, const std::string& name) {
    if (!isClassicIdentifier(name, !vrml97_))
      ctx_.warn("classic-cannot-express", loc,
                what + " '" + name + "' is not a classic identifier: it will not read back");
  }

  void header() {
    const Scene& s = ctx_.scene;
    if (vrml97_) {
      out_ = "#VRML V2.0 utf8\n";
      bool fromX3d = s.encoding != Encoding::Vrml97;
      // The X3D header statements are kept as comments, for the human reader.
      if (fromX3d && !s.profile.empty()) {
        cannot({}, "the profile '" + s.profile + "'");
        out_ += "# PROFILE " + s.profile + "\n";
      }
      for (const Component& c : s.components) {
        cannot(c.loc, "COMPONENT " + c.name);
        out_ += "# COMPONENT " + c.name + ":" + std::to_string(c.level) + "\n";
      }
      for (const Unit& u : s.units) {
        cannot(u.loc, "UNIT " + u.category);
        out_ +=
            "# UNIT " + u.category + " " + u.name + " " + formatNumber(u.conversionFactor) + "\n";
      }
      for (const Meta& m : s.metas) {
        cannot(m.loc, "META " + quoted(m.name));
        std::string content = m.content;
        for (char& c : content)
          if (c == '\n' || c == '\r') c = ' ';  // a comment ends at the line break
        out_ += "# META " + quoted(m.name) + " " + quoted(content) + "\n";
      }
    } else {
      out_ = "#X3D V" + x3dVersionFor(s, ctx_.options) + " utf8\n";
      out_ += "PROFILE " + (s.profile.empty() ? std::string("Immersive") : s.profile) + "\n";
      for (const Component& c : s.components)
        out_ += "COMPONENT " + c.name + ":" + std::to_string(c.level) + "\n";
      for (const Unit& u : s.units)
        out_ += "UNIT " + u.category + " " + u.name + " " + formatNumber(u.conversionFactor) + "\n";
      for (const Meta& m : s.metas) {
        out_ += "META " + quoted(m.name) + " " + quoted(m.content) + "\n";
        if (!m.extra.empty())
          ctx_.warn("classic-cannot-express", m.loc,
                    "X3D classic cannot express the META attributes beyond name and content");
      }
    }
    lineStart_ = out_.size();
  }

  void body(const Body& b, Scope& scope, int depth) {
    bool first = true;
    for (const Statement& st : b.statements) {
      // A NULL root statement means nothing (readers drop it): not written.
      if (const NodePtr* n = std::get_if<NodePtr>(&st); n && !*n) continue;
      if (!first || depth > 0) newline(depth);
      first = false;
      if (const NodePtr* n = std::get_if<NodePtr>(&st)) {
        node(*n, scope, depth);
      } else if (const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&st)) {
        if (*p) proto(**p, scope, depth);
      } else if (const Route* r = std::get_if<Route>(&st)) {
        out_ += "ROUTE " + r->fromNode + "." + r->fromField + " TO " + r->toNode + "." + r->toField;
      } else if (const Import* im = std::get_if<Import>(&st)) {
        // Written as in X3D even in VRML97 (with a warning): ROUTEs and USEs may name the
        // imported node, and a reader that accepts X3D statements then reads the same scene.
        if (vrml97_) cannot(im->loc, "IMPORT " + im->inlineDef + "." + im->exportedName);
        // AS is required by the classic grammar; an omitted one means the exported name.
        out_ += "IMPORT " + im->inlineDef + "." + im->exportedName + " AS " +
                (im->as.empty() ? im->exportedName : im->as);
      } else if (const Export* ex = std::get_if<Export>(&st)) {
        if (vrml97_) cannot(ex->loc, "EXPORT " + ex->localDef);
        out_ += "EXPORT " + ex->localDef;
        if (!ex->as.empty()) out_ += " AS " + ex->as;
      }
    }
    if (depth == 0) out_ += '\n';
  }

  std::string accessName(AccessType a) const {
    return std::string(vrml97_ ? vrml97AccessTypeName(a) : accessTypeName(a));
  }

  void proto(const ProtoDecl& p, Scope& scope, int depth) {
    if (vrml97_)
      for (const FieldDecl& f : p.interface)
        if (!inVrml97(f.type))
          cannot(f.loc, "the field type " + std::string(fieldTypeName(f.type)) + " of " + p.name +
                            "." + f.name);
    out_ += (p.external ? "EXTERNPROTO " : "PROTO ") + p.name + " [";
    for (const FieldDecl& f : p.interface) {
      if (unknownType(f, p.name)) continue;
      newline(depth + 1);
      fieldDecl(f, !p.external, nullptr, scope, depth + 1);
    }
    newline(depth);
    out_ += "]";
    scope.protoNames.insert(p.name);
    if (p.external) {
      out_ += " [";
      for (const std::string& u : p.urls) out_ += " " + quoted(u);
      out_ += " ]";
      return;
    }
    newline(depth);
    out_ += "{";
    Scope inner;
    inner.protoNames = scope.protoNames;
    body(p.body, inner, depth + 1);
    newline(depth);
    out_ += "}";
  }

  // A declaration whose type the reader did not know (an extension such as SFQuaternion) is
  // written with the type name it had; one without a name, or with a name that is no classic
  // identifier (XML allows any text), cannot be declared: left out, warned.
  bool unknownType(const FieldDecl& f, const std::string& owner) {
    if (f.type != FieldType::Unknown) return false;
    if (isClassicIdentifier(f.typeName, !vrml97_)) return false;
    ctx_.warn(
        "classic-cannot-express", f.loc,
        "the field " + owner + "." + f.name +
            (f.typeName.empty() ? " has an unknown type" : " has the type '" + f.typeName + "'") +
            ", which this encoding cannot spell; it is not written");
    return true;
  }

  // `access type name value` (or `... IS protoField`). A declaration that must have a value in
  // this syntax but carries none gets the type's empty value.
  void fieldDecl(const FieldDecl& f, bool valueAllowed, const std::string* isTarget, Scope& scope,
                 int depth) {
    out_ += accessName(f.access) + " " +
            (f.type == FieldType::Unknown ? f.typeName : std::string(fieldTypeName(f.type))) + " " +
            f.name;
    if (isTarget) {
      out_ += " IS " + *isTarget;
      return;
    }
    bool needsValue = f.access == AccessType::InitializeOnly || f.access == AccessType::InputOutput;
    if (!valueAllowed || !needsValue) return;
    out_ += ' ';
    if (f.hasValue) {
      ctx_.checkFinite(f.value, f.name, f.loc);
      value(f.value, declValueType(f), scope, depth);
    } else {
      emptyValue(f.type);
    }
  }

  void emptyValue(FieldType t) {
    if (isMultiple(t)) {
      out_ += "[ ]";
    } else if (t == FieldType::SFNode) {
      out_ += "NULL";
    } else if (t == FieldType::SFString) {
      out_ += "\"\"";
    } else if (t == FieldType::SFBool) {
      out_ += "FALSE";
    } else if (t == FieldType::SFImage) {
      out_ += "0 0 0";
    } else {
      int n = componentCount(t);
      for (int i = 0; i < n; ++i) out_ += i ? " 0" : "0";
    }
  }

  void element(const FieldValue& v, FieldType t, std::size_t first, std::size_t count) {
    if (isBoolType(t)) {
      for (std::size_t i = 0; i < count && first + i < v.numbers.size(); ++i)
        out_ += std::string(i ? " " : "") + (v.numbers[first + i] != 0 ? "TRUE" : "FALSE");
    } else {
      appendNumbers(out_, v, first, count);
    }
  }

  void value(const FieldValue& v, FieldType t, Scope& scope, int depth) {
    if (t == FieldType::Unknown) {
      if ((ctx_.scene.encoding == Encoding::Xml || ctx_.scene.encoding == Encoding::Json) &&
          !looksLikeClassicValue(v.raw))
        out_ += quoted(v.raw);
      else
        out_ += v.raw;
      return;
    }
    if (t == FieldType::SFNode) {
      if (v.nodes.empty() || !v.nodes[0])
        out_ += "NULL";
      else
        node(v.nodes[0], scope, depth);
      return;
    }
    if (t == FieldType::MFNode) {
      out_ += '[';
      for (const NodePtr& n : v.nodes) {
        newline(depth + 1);
        node(n, scope, depth + 1);
      }
      if (!v.nodes.empty()) newline(depth);
      out_ += v.nodes.empty() ? " ]" : "]";
      return;
    }
    if (t == FieldType::SFString) {
      out_ += quoted(v.strings.empty() ? std::string() : v.strings[0]);
      return;
    }
    if (t == FieldType::MFString) {
      out_ += '[';
      for (const std::string& s : v.strings) {
        separator(depth);
        out_ += quoted(s);
      }
      out_ += " ]";
      return;
    }
    if (singleOf(t) == FieldType::SFImage) {
      imageValue(v, isMultiple(t), depth);
      return;
    }
    std::size_t c = static_cast<std::size_t>(componentCount(t));
    if (!isMultiple(t)) {
      element(v, t, 0, c);
      return;
    }
    out_ += '[';
    // A trailing partial tuple (not from a valid read) is still written, not dropped.
    for (std::size_t i = 0; i < v.numbers.size(); i += c) {
      if (i && c > 1) out_ += ',';  // commas only where they group tuples
      separator(depth);
      element(v, t, i, c);
    }
    out_ += " ]";
  }

  // SFImage: width height components, then width*height pixels.
  void imageValue(const FieldValue& v, bool multiple, int depth) {
    if (multiple) out_ += '[';
    std::size_t i = 0;
    bool first = true;
    while (i + 3 <= v.numbers.size()) {
      std::size_t pixels = static_cast<std::size_t>(v.numbers[i] * v.numbers[i + 1]);
      std::size_t end = std::min(v.numbers.size(), i + 3 + pixels);
      if (multiple) {
        if (!first) out_ += ',';
        out_ += ' ';
      }
      first = false;
      for (std::size_t k = i; k < end; ++k) {
        if (k > i) separator(depth);
        out_ += formatNumber(v.numbers[k]);
      }
      i = end;
      if (!multiple) break;
    }
    if (!multiple && v.numbers.size() < 3) out_ += "0 0 0";
    if (multiple) out_ += " ]";
  }

  std::string fieldName(const Node& n, bool proto, const std::string& name) const {
    if (!vrml97_ || proto) return name;
    std::string_view renamed = vrml97NameOfX3dField(n.type, name);
    return renamed.empty() ? name : std::string(renamed);
  }

  void node(const NodePtr& np, Scope& scope, int depth) {
    if (!np) {
      out_ += "NULL";
      return;
    }
    const Node& n = *np;
    const std::string& def = ctx_.defs.of(n);
    if (!def.empty() && (scope.written.count(&n) || isImportedReference(n))) {
      out_ += "USE " + def;
      return;
    }
    scope.written.insert(&n);
    bool proto = isProtoInstance(n, scope);
    const NodeTypeInfo* info = proto ? nullptr : typeInfo(n);
    if (vrml97_ && info && !info->inVrml97)
      cannot(n.loc, "the X3D node type " + n.type + (def.empty() ? "" : " (DEF " + def + ")"));
    checkSpelling(n.loc, "the node type", n.type);
    if (!def.empty()) out_ += "DEF " + def + " ";
    out_ += n.type + " {";
    bool empty = true;
    for (const Field& f : n.fields) {
      newline(depth + 1);
      empty = false;
      out_ += fieldName(n, proto, f.name) + " ";
      ctx_.checkFinite(f.value, n.type + "." + f.name, f.loc);
      value(f.value, f.value.type, scope, depth + 1);
    }
    // Classic syntax puts a user field's IS in its declaration. Each connection goes to one
    // declaration of that name, preferring one without a value: X_ITE declares an inputOutput
    // field twice, once with IS and once with its initial value.
    std::vector<const IsConnection*> declIs(n.userFields.size(), nullptr);
    std::vector<bool> connectionDone(n.is.size(), false);
    for (std::size_t c = 0; c < n.is.size(); ++c) {
      std::size_t pick = n.userFields.size();
      for (std::size_t i = 0; i < n.userFields.size(); ++i) {
        const FieldDecl& f = n.userFields[i];
        if (f.name != n.is[c].nodeField || declIs[i]) continue;
        if (pick == n.userFields.size() || (n.userFields[pick].hasValue && !f.hasValue)) pick = i;
      }
      if (pick == n.userFields.size()) continue;
      declIs[pick] = &n.is[c];
      connectionDone[c] = true;
    }
    for (std::size_t i = 0; i < n.userFields.size(); ++i) {
      const FieldDecl& f = n.userFields[i];
      if (unknownType(f, n.type)) continue;  // its IS connection, if any, goes with it
      checkSpelling(f.loc, "the field name", f.name);
      if (vrml97_) {
        if (!inVrml97(f.type))
          cannot(f.loc, "the field type " + std::string(fieldTypeName(f.type)) + " of " + n.type +
                            "." + f.name);
        if (f.access == AccessType::InputOutput && n.type == "Script")
          cannot(f.loc, "the inputOutput Script field " + f.name);
      }
      newline(depth + 1);
      empty = false;
      fieldDecl(f, true, declIs[i] ? &declIs[i]->protoField : nullptr, scope, depth + 1);
    }
    for (std::size_t c = 0; c < n.is.size(); ++c) {
      if (connectionDone[c]) continue;
      newline(depth + 1);
      empty = false;
      out_ += fieldName(n, proto, n.is[c].nodeField) + " IS " + n.is[c].protoField;
    }
    if (empty) {
      out_ += " }";
    } else {
      newline(depth);
      out_ += "}";
    }
  }
};

}  // namespace

std::string writeClassic(const Scene& scene, bool vrml97, Diagnostics& diagnostics,
                         const WriteOptions& options) {
  WriteContext ctx(scene, diagnostics, options);
  return ClassicWriter(ctx, vrml97).run();
}

}  // namespace hanim::parser::detail::writer
