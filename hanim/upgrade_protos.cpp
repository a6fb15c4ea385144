// Step 1 of upgradeScene: H-Anim 1.1 / 200x PROTO instances become native X3D HAnim nodes.
#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hanim/detail/upgrade_steps.h"
#include "hanim/detail/x3d4_export_steps.h"
#include "parser/node_table.h"
#include "parser/value_text.h"

namespace hanim::detail {
namespace upgrade_protos_impl {

using parser::Field;
using parser::FieldDecl;
using parser::FieldType;
using parser::FieldValue;
using parser::Node;
using parser::NodePtr;
using parser::ProtoDecl;

const char* nativeName(HAnimKind k) {
  switch (k) {
    case HAnimKind::Humanoid:
      return "HAnimHumanoid";
    case HAnimKind::Joint:
      return "HAnimJoint";
    case HAnimKind::Segment:
      return "HAnimSegment";
    case HAnimKind::Site:
      return "HAnimSite";
    case HAnimKind::Displacer:
      return "HAnimDisplacer";
    case HAnimKind::None:
      break;
  }
  return "";
}

// An H-Anim PROTO, by its name or its interface (node_kind.h).
HAnimKind protoKind(const ProtoDecl& d) { return recogniseHAnimProto(d).kind; }
bool isHAnimDecl(const ProtoDecl& d) { return protoKind(d) != HAnimKind::None; }

// Named like an H-Anim node (`HAnim` prefix optional), whatever its interface.
bool namedLikeHAnim(const std::string& name) {
  Node probe;
  probe.type = name;
  return hanimKind(probe) != HAnimKind::None;
}

// The X3D field of that exact name (not set_X / X_changed) that holds a value.
const parser::FieldInfo* valueField(const parser::NodeTypeInfo& info, std::string_view name) {
  for (const parser::FieldInfo& f : info.fields)
    if (f.name == name)
      return f.access == parser::AccessType::InitializeOnly ||
                     f.access == parser::AccessType::InputOutput
                 ? &f
                 : nullptr;
  return nullptr;
}

// `v` as a value of type `t`, when the numbers / strings / nodes fit (MFFloat "0 0 0" ->
// SFVec3f, SFString -> MFString, ...).
bool retype(FieldValue& v, FieldType t) {
  if (v.type == t) return true;
  if (parser::isNumericType(v.type) && parser::isNumericType(t)) {
    const int c = parser::componentCount(t);
    if (c <= 0) return false;
    const std::size_t n = v.numbers.size(), cs = static_cast<std::size_t>(c);
    if (parser::isMultiple(t) ? n % cs != 0 : n != cs) return false;
    if (parser::isIntegerType(t) || parser::isBoolType(t))
      for (double x : v.numbers)
        if (x != static_cast<double>(static_cast<long long>(x))) return false;
    v.type = t;
    return true;
  }
  if (parser::isStringType(v.type) && parser::isStringType(t)) {
    if (!parser::isMultiple(t) && v.strings.size() > 1) return false;
    v.type = t;
    return true;
  }
  if (parser::isNodeType(v.type) && parser::isNodeType(t)) {
    if (!parser::isMultiple(t) && v.nodes.size() > 1) return false;
    v.type = t;
    return true;
  }
  return false;
}

bool sameValue(const FieldValue& a, const FieldValue& b) {
  return a.numbers == b.numbers && a.strings == b.strings && a.nodes == b.nodes && a.raw == b.raw;
}

NodePtr newNode(const std::string& type) {
  auto n = std::make_shared<Node>();
  n->type = type;
  n->info = parser::findNodeType(type);
  return n;
}

class Converter {
 public:
  Converter(parser::Scene& scene, UpgradeReport& report, parser::Diagnostics& diags)
      : scene_(scene), report_(report), diags_(diags) {}

  void run() {
    forEachBody(scene_.body, [&](parser::Body& b) {
      parser::forEachNode(b, [&](const NodePtr& n) {
        if (n->proto && isHAnimDecl(*n->proto)) convert(*n, *n->proto);
      });
    });
    forEachBody(scene_.body, [&](parser::Body& b) { checkRoutes(b); });
    forEachBody(scene_.body, [&](parser::Body& b) { removeDecls(b); });
  }

 private:
  parser::Scene& scene_;
  UpgradeReport& report_;
  parser::Diagnostics& diags_;
  std::set<std::pair<const ProtoDecl*, std::string>> warnedFields_;
  std::unordered_set<const ProtoDecl*> checkedBodies_;

  static void forEachBody(parser::Body& b, const std::function<void(parser::Body&)>& fn) {
    fn(b);
    for (parser::Statement& s : b.statements)
      if (auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&s); p && *p && !(*p)->external)
        forEachBody((*p)->body, fn);
  }

  void warnOnce(const ProtoDecl& d, const std::string& field, std::string code,
                parser::SourceLoc loc, std::string msg) {
    if (!warnedFields_.insert({&d, field}).second) return;
    diags_.warning(std::move(code), scene_.sourcePath, loc, std::move(msg));
  }

  void convert(Node& n, const ProtoDecl& decl) {
    const HAnimKind kind = protoKind(decl);
    const std::string native = nativeName(kind);
    const parser::NodeTypeInfo* info = parser::findNodeType(native);
    if (!info) return;
    checkBody(decl, native);
    const ProtoDecl* defaults = decl.external ? decl.resolved.get() : &decl;

    std::vector<Field> given = std::move(n.fields);
    std::unordered_set<std::string> givenNames;
    for (const Field& f : given) givenNames.insert(f.name);
    // PROTO defaults that differ from X3D's count as given: the PROTO is going away.
    for (const ProtoDecl* d : {&decl, defaults}) {
      if (!d) continue;
      for (const FieldDecl& fd : d->interface) {
        if (!fd.hasValue || givenNames.count(fd.name)) continue;
        givenNames.insert(fd.name);
        Field f{fd.name, fd.value, fd.loc};
        if (const parser::FieldInfo* fi = valueField(*info, mappedName(kind, fd.name))) {
          FieldValue x3dDefault = parser::valueFromText(fi->defaultValue, fi->type);
          FieldValue v = fd.value;
          if (retype(v, fi->type) && sameValue(v, x3dDefault)) continue;
        }
        if (fd.name == "version" || (fd.value.size() == 0 && parser::isMultiple(fd.type)) ||
            (parser::isNodeType(fd.type) && fd.value.nodes.empty()))
          continue;
        if (fd.type == FieldType::SFString && fd.value.strings.size() == 1 &&
            fd.value.strings[0].empty())
          continue;
        given.push_back(std::move(f));
      }
    }

    n.type = native;
    n.info = info;
    n.proto = nullptr;
    n.unknownType = false;
    n.fields.clear();
    std::vector<NodePtr> extras;
    std::string humanoidVersion;
    for (Field& f : given) {
      // Not an X3D field: X3D 4 spells it as an `info` entry (merged once info is placed).
      if (kind == HAnimKind::Humanoid && f.name == "humanoidVersion") {
        if (!f.value.strings.empty()) humanoidVersion = f.value.strings[0];
        continue;
      }
      place(n, kind, decl, std::move(f), extras);
    }
    if (!humanoidVersion.empty()) addInfo(n, "humanoidVersion", humanoidVersion);
    for (parser::IsConnection& c : n.is)
      if (c.nodeField == "humanoidBody") c.nodeField = "skeleton";
    if (!extras.empty()) {
      NodePtr set = newNode("MetadataSet");
      setStringField(*set, "name", "HAnimProtoFields");
      setStringField(*set, "reference", "PROTO " + decl.name);
      Field* v = setNodesField(*set, "value", FieldType::MFNode);
      if (Field* old = n.field("metadata"); old && !old->value.nodes.empty())
        v->value.nodes.push_back(old->value.nodes.front());
      for (NodePtr& e : extras) v->value.nodes.push_back(std::move(e));
      // First: the XML schema wants the metadata element before the other children.
      std::erase_if(n.fields, [](const Field& f) { return f.name == "metadata"; });
      Field meta{"metadata", {}, {}};
      meta.value.type = FieldType::SFNode;
      meta.value.nodes = {set};
      n.fields.insert(n.fields.begin(), std::move(meta));
    }
    switch (kind) {
      case HAnimKind::Humanoid:
        ++report_.humanoids;
        break;
      case HAnimKind::Joint:
        ++report_.joints;
        break;
      case HAnimKind::Segment:
        ++report_.segments;
        break;
      case HAnimKind::Site:
        ++report_.sites;
        break;
      case HAnimKind::Displacer:
        ++report_.displacers;
        break;
      case HAnimKind::None:
        break;
    }
  }

  static void addInfo(Node& n, const std::string& key, const std::string& value) {
    Field* info = n.field("info");
    if (!info) {
      n.fields.push_back(Field{"info", {}, {}});
      info = &n.fields.back();
      info->value.type = FieldType::MFString;
    }
    for (const std::string& s : info->value.strings)
      if (s.starts_with(key + "=")) return;
    info->value.strings.push_back(key + "=" + value);
  }

  static std::string mappedName(HAnimKind kind, const std::string& name) {
    if (kind == HAnimKind::Humanoid && name == "humanoidBody") return "skeleton";
    return name;
  }

  void place(Node& n, HAnimKind kind, const ProtoDecl& decl, Field f,
             std::vector<NodePtr>& extras) {
    if (kind == HAnimKind::Humanoid && f.name == "version") return;  // set from the content
    const std::string target = mappedName(kind, f.name);
    const parser::FieldInfo* fi = valueField(*n.info, target);
    if (fi && retype(f.value, fi->type)) {
      if (Field* existing = n.field(target);
          existing && parser::isMultiple(fi->type) && parser::isNodeType(fi->type)) {
        for (NodePtr& c : f.value.nodes) existing->value.nodes.push_back(std::move(c));
        return;
      }
      f.name = target;
      n.fields.push_back(std::move(f));
      return;
    }
    const FieldDecl* fd = decl.findField(f.name);
    const parser::SourceLoc loc = fd ? fd->loc : f.loc;
    if (NodePtr m = metadataFor(f.name, f.value)) {
      extras.push_back(std::move(m));
      ++report_.metadataFields;
      warnOnce(decl, f.name, "proto-field-as-metadata", loc,
               "field '" + f.name + "' of PROTO " + decl.name + " has no " + n.type +
                   " counterpart" + (fi ? " of its type" : "") +
                   "; kept as metadata (MetadataSet 'HAnimProtoFields')");
      return;
    }
    warnOnce(decl, f.name, "proto-field-dropped", loc,
             "field '" + f.name + "' of PROTO " + decl.name + " holds nodes that " + n.type +
                 " cannot hold; dropped");
  }

  // A PROTO body does more than lay out its fields when it holds other nodes or ROUTEs; native
  // nodes do not, so that part is lost: say so once per PROTO.
  void checkBody(const ProtoDecl& decl, const std::string& native) {
    if (decl.external || !checkedBodies_.insert(&decl).second) return;
    for (const parser::Statement& s : decl.body.statements)
      if (const parser::Route* r = std::get_if<parser::Route>(&s)) {
        diags_.warning("proto-body-dropped", scene_.sourcePath, r->loc,
                       "PROTO " + decl.name + "'s body has ROUTEs that native " + native +
                           " nodes do not have; they are not carried over");
        break;
      }
    bool warned = false;
    parser::forEachNode(decl.body, [&](const NodePtr& b) {
      if (warned || b->type == "Transform" || b->type == "Group") return;
      warned = true;
      diags_.warning("proto-body-dropped", scene_.sourcePath, b->loc,
                     "PROTO " + decl.name + "'s body holds a " + b->type + " that native " +
                         native + " nodes do not have; it is not carried over");
    });
  }

  // ROUTEs into fields the native node does not have (a PROTO field that became metadata, a
  // vendor extension) cannot work.
  void checkRoutes(parser::Body& b) {
    std::unordered_map<std::string, Node*> defs;
    parser::forEachNode(b, [&](const NodePtr& n) {
      if (!n->def.empty()) defs[n->def] = n.get();
    });
    for (parser::Statement& s : b.statements) {
      parser::Route* r = std::get_if<parser::Route>(&s);
      if (!r) continue;
      for (int side = 0; side < 2; ++side) {
        auto it = defs.find(side == 0 ? r->fromNode : r->toNode);
        if (it == defs.end() || hanimKind(*it->second) == HAnimKind::None || !it->second->info)
          continue;
        std::string& field = side == 0 ? r->fromField : r->toField;
        if (field == "humanoidBody" || field == "set_humanoidBody" ||
            field == "humanoidBody_changed") {
          field.replace(field.find("humanoidBody"), 12, "skeleton");
          ++report_.routesRewritten;
        }
        if (!it->second->info->findField(field))
          diags_.warning("route-unknown-field", scene_.sourcePath, r->loc,
                         "ROUTE " + r->fromNode + "." + r->fromField + " TO " + r->toNode + "." +
                             r->toField + ": " + it->second->type + " has no field '" + field +
                             "'");
      }
    }
  }

  void removeDecls(parser::Body& b) {
    std::unordered_set<const ProtoDecl*> used;
    parser::forEachNode(b, [&](const NodePtr& n) {
      if (n->proto) used.insert(n->proto);
    });
    for (std::size_t i = 0; i < b.statements.size(); ++i) {
      auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&b.statements[i]);
      if (!p || !*p) continue;
      const ProtoDecl& d = **p;
      if (isHAnimDecl(d) && !used.count(&d)) {
        report_.protosRemoved.push_back(d.name);
        b.statements.erase(b.statements.begin() + static_cast<long>(i));
        --i;
        continue;
      }
      if (&b == &scene_.body) {
        report_.protosKept.push_back(d.name);
        if (namedLikeHAnim(d.name) && !isHAnimDecl(d))
          diags_.warning("proto-not-hanim", scene_.sourcePath, d.loc,
                         "PROTO " + d.name +
                             " is named like an H-Anim node but has no 'name' field; kept as "
                             "a PROTO");
      }
    }
  }
};

}  // namespace upgrade_protos_impl

parser::Field* setStringField(parser::Node& n, const std::string& name, const std::string& value) {
  parser::Field* f = n.field(name);
  if (!f) {
    n.fields.push_back(parser::Field{name, {}, {}});
    f = &n.fields.back();
  }
  f->value = parser::FieldValue{};
  f->value.type = parser::FieldType::SFString;
  f->value.strings = {value};
  return f;
}

parser::Field* setNodesField(parser::Node& n, const std::string& name, parser::FieldType type) {
  parser::Field* f = n.field(name);
  if (!f) {
    n.fields.push_back(parser::Field{name, {}, {}});
    f = &n.fields.back();
  }
  f->value.type = type;
  return f;
}

void convertHAnimProtos(parser::Scene& scene, UpgradeReport& report, parser::Diagnostics& diags) {
  upgrade_protos_impl::Converter(scene, report, diags).run();
}

}  // namespace hanim::detail
