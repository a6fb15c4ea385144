#include "hanim/node_kind.h"

#include <span>

#include "parser/node_table.h"

namespace hanim {
namespace {

using parser::FieldDecl;
using parser::ProtoDecl;

enum class Want : std::uint8_t { String, Nodes, Numbers };

struct Wanted {
  std::string_view name;
  Want want;
};

// One interface rule of node_kind.h: every field of `all`, at least `someCount` of `some`, and
// when `only` is not empty no field outside all + some + only.
struct InterfaceRule {
  HAnimKind kind;
  std::span<const Wanted> all;
  std::span<const Wanted> some;
  int someCount;
  std::span<const std::string_view> only;
};

constexpr Wanted kHumanoidAll[] = {{"name", Want::String}, {"joints", Want::Nodes}};
constexpr Wanted kHumanoidSome[] = {{"humanoidBody", Want::Nodes}, {"skeleton", Want::Nodes}};
constexpr Wanted kJointAll[] = {{"name", Want::String},
                                {"center", Want::Numbers},
                                {"children", Want::Nodes},
                                {"rotation", Want::Numbers},
                                {"translation", Want::Numbers}};
constexpr Wanted kJointSome[] = {
    {"llimit", Want::Numbers},           {"ulimit", Want::Numbers},
    {"limitOrientation", Want::Numbers}, {"stiffness", Want::Numbers},
    {"skinCoordIndex", Want::Numbers},   {"skinCoordWeight", Want::Numbers}};
constexpr Wanted kSegmentAll[] = {{"name", Want::String}, {"children", Want::Nodes}};
constexpr Wanted kSegmentSome[] = {
    {"mass", Want::Numbers}, {"centerOfMass", Want::Numbers}, {"momentsOfInertia", Want::Numbers}};
constexpr Wanted kDisplacerAll[] = {
    {"name", Want::String}, {"coordIndex", Want::Numbers}, {"displacements", Want::Numbers}};
constexpr Wanted kSiteAll[] = {{"name", Want::String},         {"children", Want::Nodes},
                               {"translation", Want::Numbers}, {"rotation", Want::Numbers},
                               {"scale", Want::Numbers},       {"scaleOrientation", Want::Numbers}};
constexpr std::string_view kSiteOnly[] = {"center",      "bboxCenter",     "bboxSize",
                                          "addChildren", "removeChildren", "metadata",
                                          "description", "visible",        "bboxDisplay"};

constexpr InterfaceRule kRules[] = {
    {HAnimKind::Humanoid, kHumanoidAll, kHumanoidSome, 1, {}},
    {HAnimKind::Joint, kJointAll, kJointSome, 1, {}},
    {HAnimKind::Segment, kSegmentAll, kSegmentSome, 2, {}},
    {HAnimKind::Displacer, kDisplacerAll, {}, 0, {}},
    {HAnimKind::Site, kSiteAll, {}, 0, kSiteOnly},
};

bool fits(const FieldDecl& d, Want w) {
  switch (w) {
    case Want::String:
      return parser::isStringType(d.type);
    case Want::Nodes:
      return parser::isNodeType(d.type);
    case Want::Numbers:
      return parser::isNumericType(d.type);
  }
  return false;
}

bool has(const ProtoDecl& d, const Wanted& w) {
  const FieldDecl* f = d.findField(w.name);
  return f && fits(*f, w.want);
}

bool listed(std::span<const Wanted> ws, std::string_view name) {
  for (const Wanted& w : ws)
    if (w.name == name) return true;
  return false;
}

bool onlyAllowed(const ProtoDecl& d, const InterfaceRule& r) {
  if (r.only.empty()) return true;
  for (const FieldDecl& f : d.interface) {
    if (listed(r.all, f.name) || listed(r.some, f.name)) continue;
    bool ok = false;
    for (std::string_view o : r.only) ok = ok || o == f.name;
    if (!ok) return false;
  }
  return true;
}

// Whether the rule holds; the fields that matched go to `found` when given (hanimKind, called
// for every node of every walk, does not ask).
bool match(const ProtoDecl& d, const InterfaceRule& r, std::vector<std::string_view>* found) {
  for (const Wanted& w : r.all)
    if (!has(d, w)) return false;
  int some = 0;
  for (const Wanted& w : r.some) some += has(d, w) ? 1 : 0;
  if (some < r.someCount || !onlyAllowed(d, r)) return false;
  if (found) {
    for (const Wanted& w : r.all) found->push_back(w.name);
    for (const Wanted& w : r.some)
      if (has(d, w)) found->push_back(w.name);
  }
  return true;
}

// Humanoid, Joint, ... by the type name as written, `HAnim` prefix optional.
HAnimKind kindOfTypeName(std::string_view t) {
  if (t.starts_with("HAnim")) t.remove_prefix(5);
  if (t == "Humanoid") return HAnimKind::Humanoid;
  if (t == "Joint") return HAnimKind::Joint;
  if (t == "Segment") return HAnimKind::Segment;
  if (t == "Site") return HAnimKind::Site;
  if (t == "Displacer") return HAnimKind::Displacer;
  return HAnimKind::None;
}

HAnimRecognition recognise(const ProtoDecl& decl, bool wantFields) {
  HAnimRecognition r;
  const HAnimKind byName = kindOfTypeName(decl.name);
  if (byName != HAnimKind::None && decl.findField("name")) {
    r = {byName, HAnimRule::ProtoName, &decl, {}};
    return r;
  }
  for (const InterfaceRule& rule : kRules)
    if (match(decl, rule, wantFields ? &r.fields : nullptr)) {
      r.kind = rule.kind;
      r.rule = HAnimRule::ProtoInterface;
      r.proto = &decl;
      return r;
    }
  return r;
}

}  // namespace

HAnimRecognition recogniseHAnimProto(const ProtoDecl& decl) { return recognise(decl, true); }

HAnimRecognition recogniseHAnim(const parser::Node& node) {
  if (node.proto) return recogniseHAnimProto(*node.proto);
  HAnimRecognition r;
  r.kind = kindOfTypeName(node.type);
  if (r.kind == HAnimKind::None) return r;
  // The readers give an undeclared `Joint` the HAnimJoint type info: still the type-name rule.
  r.rule = node.info && node.info->name == node.type ? HAnimRule::Native : HAnimRule::TypeName;
  return r;
}

HAnimKind hanimKind(const parser::Node& node) {
  if (!node.proto) return kindOfTypeName(node.type);
  return recognise(*node.proto, false).kind;
}

std::string_view hanimKindName(HAnimKind kind) {
  switch (kind) {
    case HAnimKind::Humanoid:
      return "Humanoid";
    case HAnimKind::Joint:
      return "Joint";
    case HAnimKind::Segment:
      return "Segment";
    case HAnimKind::Site:
      return "Site";
    case HAnimKind::Displacer:
      return "Displacer";
    case HAnimKind::None:
      break;
  }
  return {};
}

std::string_view hanimRuleName(HAnimRule rule) {
  switch (rule) {
    case HAnimRule::Native:
      return "native";
    case HAnimRule::TypeName:
      return "type-name";
    case HAnimRule::ProtoName:
      return "proto-name";
    case HAnimRule::ProtoInterface:
      return "proto-interface";
    case HAnimRule::None:
      break;
  }
  return "none";
}

std::string describeRecognition(const HAnimRecognition& r) {
  const std::string kind(hanimKindName(r.kind));
  const std::string proto =
      r.proto ? std::string(r.proto->external ? "EXTERNPROTO '" : "PROTO '") + r.proto->name + "'"
              : std::string();
  switch (r.rule) {
    case HAnimRule::Native:
      return "native HAnim" + kind;
    case HAnimRule::TypeName:
      return "node type " + kind + " without a PROTO, read as HAnim" + kind;
    case HAnimRule::ProtoName:
      return "H-Anim " + kind + " " + proto + ", by its name";
    case HAnimRule::ProtoInterface: {
      std::string fields;
      for (std::string_view f : r.fields) fields += (fields.empty() ? "" : ", ") + std::string(f);
      return "H-Anim " + kind + " " + proto + ", by its interface (" + fields + ")";
    }
    case HAnimRule::None:
      break;
  }
  return "not an H-Anim node";
}

}  // namespace hanim
