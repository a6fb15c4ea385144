// Structural scene equality. What every encoding can say must match exactly; what only some
// encodings can say is normalised away:
// - node fields are a set keyed by name (attribute order differs from classic field order);
// - an SFNode NULL or empty MFNode field equals an absent one (X3D XML cannot spell either);
// - a declared initializeOnly/inputOutput field without a value equals one whose value is the
//   type's empty value (classic syntax needs a value where XML may omit it); values of
//   inputOnly/outputOnly and EXTERNPROTO declarations are ignored;
// - Unknown raw text is compared after collapsing white space and commas;
// - appinfo/documentation, containerField and source locations are not compared.
#include "parser/scene_compare.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "parser/write.h"

namespace hanim::parser {
namespace {

std::string collapse(std::string_view raw) {
  std::string out;
  bool space = false;
  for (char c : raw) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

// A raw value that is one quoted string with nothing else ("TEXTURE") is the same value as the
// bare text an XML attribute carries (TEXTURE): the classic writer adds the quotes.
std::string unquoteSingle(std::string text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
    std::string inner;
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
      if (text[i] == '"') return text;  // several strings
      if (text[i] == '\\' && i + 2 < text.size()) ++i;
      inner += text[i];
    }
    return inner;
  }
  return text;
}

bool sameRaw(std::string_view a, std::string_view b) {
  std::string ca = collapse(a), cb = collapse(b);
  return ca == cb || unquoteSingle(ca) == unquoteSingle(cb);
}

bool sameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::string summary(const FieldValue& v) {
  if (v.type == FieldType::Unknown) return "'" + v.raw + "'";
  if (isNodeType(v.type)) return std::to_string(v.nodes.size()) + " node(s)";
  std::string out;
  if (isStringType(v.type)) {
    for (const std::string& s : v.strings) out += (out.empty() ? "\"" : " \"") + s + "\"";
    return out.empty() ? "[]" : out;
  }
  for (std::size_t i = 0; i < v.numbers.size() && i < 12; ++i)
    out += (i ? " " : "") + formatNumber(v.numbers[i]);
  if (v.numbers.size() > 12) out += " ... (" + std::to_string(v.numbers.size()) + " numbers)";
  return out.empty() ? "[]" : out;
}

// A value equal to "no value given" for a declared field of this type.
bool isEmptyDefault(const FieldValue& v, FieldType t) {
  if (isMultiple(t) || t == FieldType::SFNode)
    return v.numbers.empty() && v.strings.empty() && v.nodes.empty();
  if (t == FieldType::SFString)
    return v.strings.empty() || (v.strings.size() == 1 && v.strings[0].empty());
  if (t == FieldType::Unknown) return collapse(v.raw).empty();
  return std::all_of(v.numbers.begin(), v.numbers.end(), [](double x) { return x == 0; });
}

bool emptyNodeField(const Field& f) { return isNodeType(f.value.type) && f.value.nodes.empty(); }

std::string nodeLabel(const Node& n) {
  return n.def.empty() ? n.type : n.type + "[DEF=" + n.def + "]";
}

class Comparer {
 public:
  explicit Comparer(std::string* why) : why_(why) {}

  bool header(const Scene& a, const Scene& b) {
    if (a.version != b.version) return fail("Scene", "version " + a.version + " vs " + b.version);
    if (a.profile != b.profile) return fail("Scene", "profile " + a.profile + " vs " + b.profile);
    if (a.components.size() != b.components.size()) return fail("Scene", "component count");
    for (std::size_t i = 0; i < a.components.size(); ++i)
      if (a.components[i].name != b.components[i].name ||
          a.components[i].level != b.components[i].level)
        return fail("Scene", "component " + a.components[i].name);
    if (a.units.size() != b.units.size()) return fail("Scene", "unit count");
    for (std::size_t i = 0; i < a.units.size(); ++i)
      if (a.units[i].category != b.units[i].category || a.units[i].name != b.units[i].name ||
          !sameNumber(a.units[i].conversionFactor, b.units[i].conversionFactor))
        return fail("Scene", "unit " + a.units[i].category);
    if (a.metas.size() != b.metas.size()) return fail("Scene", "meta count");
    for (std::size_t i = 0; i < a.metas.size(); ++i)
      if (a.metas[i].name != b.metas[i].name || a.metas[i].content != b.metas[i].content)
        return fail("Scene", "meta " + a.metas[i].name);
    return true;
  }

  // NULL root statements mean nothing (the classic reader drops them, X_ITE's XML keeps them).
  static std::vector<const Statement*> meaningful(const Body& body) {
    std::vector<const Statement*> out;
    for (const Statement& s : body.statements)
      if (const NodePtr* n = std::get_if<NodePtr>(&s); !n || *n) out.push_back(&s);
    return out;
  }

  bool body(const Body& ba, const Body& bb, const std::string& path) {
    std::vector<const Statement*> a = meaningful(ba), b = meaningful(bb);
    if (a.size() != b.size())
      return fail(path, std::to_string(a.size()) + " statements vs " + std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Statement& sa = *a[i];
      const Statement& sb = *b[i];
      if (sa.index() != sb.index())
        return fail(path,
                    "statement " + std::to_string(i + 1) + ": " + kind(sa) + " vs " + kind(sb));
      if (const NodePtr* na = std::get_if<NodePtr>(&sa)) {
        if (!node(*na, std::get<NodePtr>(sb), path)) return false;
      } else if (const auto* pa = std::get_if<std::shared_ptr<ProtoDecl>>(&sa)) {
        if (!proto(**pa, *std::get<std::shared_ptr<ProtoDecl>>(sb), path)) return false;
      } else if (const Route* ra = std::get_if<Route>(&sa)) {
        const Route& rb = std::get<Route>(sb);
        if (ra->fromNode != rb.fromNode || ra->fromField != rb.fromField ||
            ra->toNode != rb.toNode || ra->toField != rb.toField)
          return fail(path, "ROUTE " + route(*ra) + " vs " + route(rb));
      } else if (const Import* ia = std::get_if<Import>(&sa)) {
        const Import& ib = std::get<Import>(sb);
        // An omitted AS names the node by its exported (local) name.
        auto as = [](const Import& x) { return x.as.empty() ? x.exportedName : x.as; };
        if (ia->inlineDef != ib.inlineDef || ia->exportedName != ib.exportedName ||
            as(*ia) != as(ib))
          return fail(path, "IMPORT " + ia->inlineDef + "." + ia->exportedName + " differs");
      } else if (const Export* ea = std::get_if<Export>(&sa)) {
        const Export& eb = std::get<Export>(sb);
        auto as = [](const Export& x) { return x.as.empty() ? x.localDef : x.as; };
        if (ea->localDef != eb.localDef || as(*ea) != as(eb))
          return fail(path, "EXPORT " + ea->localDef + " differs");
      }
    }
    return true;
  }

 private:
  std::string* why_;
  std::unordered_map<const Node*, const Node*> ab_, ba_;  // the DEF/USE bijection so far

  bool fail(const std::string& path, const std::string& message) {
    if (why_) *why_ = path + ": " + message;
    return false;
  }

  static std::string kind(const Statement& s) {
    static const char* kNames[] = {"node", "PROTO", "ROUTE", "IMPORT", "EXPORT"};
    return kNames[s.index()];
  }
  static std::string route(const Route& r) {
    return r.fromNode + "." + r.fromField + " TO " + r.toNode + "." + r.toField;
  }

  bool node(const NodePtr& a, const NodePtr& b, const std::string& parent) {
    if (!a || !b) {
      if (!a && !b) return true;
      return fail(parent, a ? "a node vs NULL" : "NULL vs a node");
    }
    std::string path = parent + "/" + nodeLabel(*a);
    auto ia = ab_.find(a.get());
    auto ib = ba_.find(b.get());
    if (ia != ab_.end() || ib != ba_.end()) {
      if (ia != ab_.end() && ia->second == b.get()) return true;  // same sharing, compared once
      return fail(path, "DEF/USE sharing differs (a node " +
                            std::string(ia != ab_.end() ? "shared in the first scene only"
                                                        : "shared in the second scene only") +
                            ")");
    }
    ab_[a.get()] = b.get();
    ba_[b.get()] = a.get();
    if (a->type != b->type) return fail(path, "node type " + a->type + " vs " + b->type);
    if (a->def != b->def) return fail(path, "DEF '" + a->def + "' vs '" + b->def + "'");

    std::vector<const Field*> fa, fb;
    for (const Field& f : a->fields)
      if (!emptyNodeField(f)) fa.push_back(&f);
    for (const Field& f : b->fields)
      if (!emptyNodeField(f)) fb.push_back(&f);
    // A set keyed by name, with multiplicity: a field given twice (X_ITE's unknown fields)
    // pairs its k-th occurrence with the other scene's k-th one.
    auto nth = [](const std::vector<const Field*>& fields, const std::string& name,
                  std::size_t k) -> const Field* {
      for (const Field* f : fields)
        if (f->name == name && k-- == 0) return f;
      return nullptr;
    };
    auto occurrence = [](const std::vector<const Field*>& fields, std::size_t i) {
      std::size_t k = 0;
      for (std::size_t j = 0; j < i; ++j) k += fields[j]->name == fields[i]->name;
      return k;
    };
    for (std::size_t i = 0; i < fa.size(); ++i) {
      const Field* g = nth(fb, fa[i]->name, occurrence(fa, i));
      if (!g) return fail(path, "field '" + fa[i]->name + "' only in the first scene");
      if (!value(fa[i]->value, g->value, path, fa[i]->name)) return false;
    }
    for (std::size_t i = 0; i < fb.size(); ++i)
      if (!nth(fa, fb[i]->name, occurrence(fb, i)))
        return fail(path, "field '" + fb[i]->name + "' only in the second scene");

    auto connections = [](const Node& n) {
      std::vector<std::pair<std::string, std::string>> out;
      for (const IsConnection& c : n.is) out.emplace_back(c.nodeField, c.protoField);
      std::sort(out.begin(), out.end());
      return out;
    };
    auto ca = connections(*a), cb = connections(*b);
    if (ca != cb) {
      std::string ta, tb;
      for (auto& [n, p] : ca) ta += " " + n + " IS " + p;
      for (auto& [n, p] : cb) tb += " " + n + " IS " + p;
      return fail(path, "IS connections" + ta + " vs" + tb);
    }
    if (a->userFields.size() != b->userFields.size())
      return fail(path, std::to_string(a->userFields.size()) + " user fields vs " +
                            std::to_string(b->userFields.size()));
    // In order: both syntaxes keep declaration order, and a name may be declared twice.
    for (std::size_t i = 0; i < a->userFields.size(); ++i)
      if (!decl(a->userFields[i], b->userFields[i], path, true)) return false;
    return true;
  }

  bool value(const FieldValue& a, const FieldValue& b, const std::string& path,
             const std::string& name) {
    std::string what = "field '" + name + "' ";
    if (a.type != b.type)
      return fail(path, what + "type " + std::string(fieldTypeName(a.type)) + " vs " +
                            std::string(fieldTypeName(b.type)));
    if (a.type == FieldType::Unknown) {
      if (!sameRaw(a.raw, b.raw)) return fail(path, what + summary(a) + " vs " + summary(b));
      return true;
    }
    if (a.numbers.size() != b.numbers.size() || a.strings != b.strings ||
        a.nodes.size() != b.nodes.size())
      return fail(path, what + summary(a) + " vs " + summary(b));
    for (std::size_t i = 0; i < a.numbers.size(); ++i) {
      if (sameNumber(a.numbers[i], b.numbers[i])) continue;
      if (a.numbers.size() <= 12) return fail(path, what + summary(a) + " vs " + summary(b));
      return fail(path, what + "number " + std::to_string(i) + " of " +
                            std::to_string(a.numbers.size()) + ": " + formatNumber(a.numbers[i]) +
                            " vs " + formatNumber(b.numbers[i]));
    }
    bool multiple = a.type == FieldType::MFNode;
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
      std::string sub = path + "/" + name + (multiple ? "[" + std::to_string(i) + "]" : "");
      if (!node(a.nodes[i], b.nodes[i], sub)) return false;
    }
    return true;
  }

  bool decl(const FieldDecl& a, const FieldDecl& b, const std::string& path, bool withValue) {
    std::string what = "declared field '" + a.name + "' ";
    if (a.name != b.name) return fail(path, what + "vs '" + b.name + "'");
    if (a.access != b.access)
      return fail(path, what + std::string(accessTypeName(a.access)) + " vs " +
                            std::string(accessTypeName(b.access)));
    if (a.type != b.type)
      return fail(path, what + std::string(fieldTypeName(a.type)) + " vs " +
                            std::string(fieldTypeName(b.type)));
    if (!withValue || a.access == AccessType::InputOnly || a.access == AccessType::OutputOnly)
      return true;
    if (a.hasValue && b.hasValue) return value(a.value, b.value, path, a.name);
    if (a.hasValue != b.hasValue) {
      const FieldDecl& given = a.hasValue ? a : b;
      if (!isEmptyDefault(given.value, given.type))
        return fail(path, what + (a.hasValue ? summary(a.value) + " vs no value"
                                             : "no value vs " + summary(b.value)));
    }
    return true;
  }

  bool proto(const ProtoDecl& a, const ProtoDecl& b, const std::string& parent) {
    std::string path = parent + "/" + (a.external ? "EXTERNPROTO " : "PROTO ") + a.name;
    if (a.name != b.name) return fail(path, "PROTO name " + a.name + " vs " + b.name);
    if (a.external != b.external) return fail(path, "PROTO vs EXTERNPROTO");
    if (a.interface.size() != b.interface.size())
      return fail(path, std::to_string(a.interface.size()) + " interface fields vs " +
                            std::to_string(b.interface.size()));
    for (std::size_t i = 0; i < a.interface.size(); ++i)
      if (!decl(a.interface[i], b.interface[i], path, !a.external)) return false;
    if (a.external) {
      if (a.urls != b.urls) return fail(path, "url differs");
      return true;
    }
    return body(a.body, b.body, path);
  }
};

}  // namespace

bool scenesEqual(const Scene& a, const Scene& b, std::string* why, const CompareOptions& options) {
  Comparer c(why);
  if (options.compareHeader && !c.header(a, b)) return false;
  if (!c.body(a.body, b.body, "Scene")) return false;
  if (why) why->clear();
  return true;
}

}  // namespace hanim::parser
