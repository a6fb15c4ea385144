// prepareForX3d4: the scene rewrites that make our X3D 4.0 exports load cleanly in X_ITE and
// X3DOM and validate against the X3D 4.0 schema (see x3d4_export.h for the list).
#include "hanim/x3d4_export.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hanim/detail/x3d4_export_steps.h"
#include "hanim/humanoid.h"
#include "hanim/x3d4_export_components.h"
#include "parser/node_table.h"
#include "parser/value_text.h"

namespace hanim {
namespace x3d4_export_detail {

using parser::Body;
using parser::Field;
using parser::FieldType;
using parser::FieldValue;
using parser::Node;
using parser::NodePtr;
using parser::NodeTypeInfo;
using parser::Scene;
using parser::Statement;

const NodeTypeInfo* builtIn(const Node& n) {
  if (n.info) return n.info;
  if (n.proto || n.unknownType || n.type.empty()) return nullptr;
  return parser::findNodeType(n.type);
}

bool isNative(const Node& n, std::string_view type) {
  const NodeTypeInfo* info = builtIn(n);
  return info && info->name == type;
}

// The node-valued fields of a node: its own fields and user fields (Script, shaders).
template <typename Fn>
void forEachNodeList(Node& n, Fn&& fn) {
  for (Field& f : n.fields)
    if (parser::isNodeType(f.value.type)) fn(f.name, f.value.nodes);
  for (parser::FieldDecl& f : n.userFields)
    if (parser::isNodeType(f.type)) fn(f.name, f.value.nodes);
}

Field& ensureNodeField(Node& n, const std::string& name, FieldType type) {
  if (Field* f = n.field(name)) return *f;
  Field f;
  f.name = name;
  f.value.type = type;
  n.fields.push_back(std::move(f));
  return n.fields.back();
}

// ---------------------------------------------------------------------------------------------
// DEF names

bool ncNameStart(unsigned char c) { return std::isalpha(c) || c == '_' || c >= 0x80; }
bool ncNameChar(unsigned char c) {
  return ncNameStart(c) || std::isdigit(c) || c == '-' || c == '.';
}

// The name as an XML NCName (what the X3D schema's xs:ID asks of DEF).
std::string asNcName(std::string_view s) {
  std::string out;
  for (char ch : s) out += ncNameChar(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || !ncNameStart(static_cast<unsigned char>(out[0]))) out.insert(0, "_");
  return out;
}

struct DefRegistry {
  std::unordered_set<std::string> reserved;  // every name the file spells
  std::unordered_set<std::string> taken;     // names given out so far

  // `base`, else `base_2`, `base_3`, …: the first that is neither given out nor another node's
  // name in the file (`own`, the node's name as written, may be kept).
  std::string unique(const std::string& base, const std::string& own = {}) {
    for (int i = 1;; ++i) {
      std::string name = i == 1 ? base : base + "_" + std::to_string(i);
      if (taken.count(name) || (reserved.count(name) && name != own)) continue;
      taken.insert(name);
      return name;
    }
  }
};

class DefRenamer {
 public:
  DefRenamer(Scene& scene, parser::Diagnostics& d, X3d4ExportReport& r)
      : scene_(scene), diags_(d), report_(r) {}

  void run() {
    // Every name the file spells, PROTO bodies included (an XML document has one ID space), is
    // reserved first, so a generated `_2` never takes a name that a later node owns.
    detail::forEachBody(scene_.body, [&](Body& b) {
      parser::forEachNode(b, [&](const NodePtr& n) {
        if (!n->def.empty()) registry.reserved.insert(n->def);
      });
    });
    body(scene_.body);
  }

  DefRegistry registry;

 private:
  Scene& scene_;
  parser::Diagnostics& diags_;
  X3d4ExportReport& report_;
  std::unordered_map<std::string, std::string> current_;
  std::unordered_set<const Node*> seen_;

  // One name scope: the scene, or a PROTO body (whose ROUTEs name its own nodes).
  void body(Body& b) {
    std::unordered_map<std::string, std::string> outer = std::move(current_);
    current_.clear();
    for (Statement& s : b.statements) {
      if (NodePtr* n = std::get_if<NodePtr>(&s)) {
        node(*n);
      } else if (auto* p = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&s)) {
        if (*p && !(*p)->external) body((*p)->body);
      } else if (parser::Route* r = std::get_if<parser::Route>(&s)) {
        r->fromNode = current(r->fromNode);
        r->toNode = current(r->toNode);
      } else if (parser::Export* e = std::get_if<parser::Export>(&s)) {
        e->localDef = current(e->localDef);
      } else if (parser::Import* im = std::get_if<parser::Import>(&s)) {
        registry.taken.insert(im->as.empty() ? im->exportedName : im->as);
      }
    }
    current_ = std::move(outer);
  }

  std::string current(const std::string& name) const {
    auto it = current_.find(name);
    return it == current_.end() ? name : it->second;
  }

  void node(const NodePtr& n) {
    if (!n || !seen_.insert(n.get()).second) return;
    if (!n->def.empty() && !n->type.empty()) {  // (an IMPORTed reference keeps its name)
      std::string base = asNcName(n->def);
      std::string name = registry.unique(base, n->def);
      if (name != n->def) {
        diags_.add(parser::Severity::Note, "def-renamed", scene_.sourcePath, n->loc,
                   "DEF '" + n->def + "' written as '" + name + "' (" +
                       (base != n->def ? "not an XML name" : "used before") + ")");
        ++report_.defsRenamed;
      }
      current_[n->def] = name;
      n->def = name;
    }
    forEachNodeList(*n, [&](const std::string&, std::vector<NodePtr>& nodes) {
      for (const NodePtr& c : nodes) node(c);
    });
  }
};

// ---------------------------------------------------------------------------------------------
// Humanoids

struct HumanoidParts {
  std::vector<NodePtr> joints, segments, sites;
};

// Joints, segments and sites under `n` in document order, not entering nested humanoids.
void collectParts(const NodePtr& n, std::unordered_set<const Node*>& seen, HumanoidParts& out) {
  if (!n || !seen.insert(n.get()).second) return;
  if (isNative(*n, "HAnimHumanoid")) return;
  if (isNative(*n, "HAnimJoint")) out.joints.push_back(n);
  if (isNative(*n, "HAnimSegment")) out.segments.push_back(n);
  if (isNative(*n, "HAnimSite")) out.sites.push_back(n);
  forEachNodeList(*n, [&](const std::string&, std::vector<NodePtr>& nodes) {
    for (const NodePtr& c : nodes) collectParts(c, seen, out);
  });
}

std::string nameOf(const Node& n) {
  const Field* f = n.field("name");
  return f && !f->value.strings.empty() ? f->value.strings[0] : std::string();
}

// HAnimSite children of an HAnimJoint move into an HAnimSegment child of that joint: the first
// one it has, else a new one named `<joint>_sites` (the X3D 4.0 schema allows only joints,
// segments and displacers in a joint, and sites in segments). A segment has no transform of
// its own, so no site moves in the world, and the `sites` list (filled afterwards) keeps them.
class SiteMover {
 public:
  SiteMover(const Scene& scene, parser::Diagnostics& d, X3d4ExportReport& r)
      : scene_(scene), diags_(d), report_(r) {
    parser::forEachNode(scene.body, [&](const NodePtr& n) {
      if (isNative(*n, "HAnimSegment")) segmentNames_.insert(nameOf(*n));
    });
  }

  void visit(const NodePtr& n) {
    if (!n || !seen_.insert(n.get()).second) return;
    if (isNative(*n, "HAnimJoint")) moveSites(*n);
    forEachNodeList(*n, [&](const std::string&, std::vector<NodePtr>& nodes) {
      for (const NodePtr& c : nodes) visit(c);
    });
  }

 private:
  const Scene& scene_;
  parser::Diagnostics& diags_;
  X3d4ExportReport& report_;
  std::unordered_set<const Node*> seen_;
  std::unordered_set<std::string> segmentNames_;

  void moveSites(Node& joint) {
    Field* children = joint.field("children");
    if (!children) return;
    std::vector<NodePtr>& kids = children->value.nodes;
    auto isSite = [](const NodePtr& c) { return c && isNative(*c, "HAnimSite"); };
    auto firstSite = std::find_if(kids.begin(), kids.end(), isSite);
    if (firstSite == kids.end()) return;
    auto found = std::find_if(kids.begin(), kids.end(),
                              [](const NodePtr& c) { return c && isNative(*c, "HAnimSegment"); });
    NodePtr segment = found == kids.end() ? nullptr : *found;
    bool created = !segment;
    if (created) segment = newSegment(joint, (*firstSite)->loc);
    std::string jointName = nameOf(joint).empty() ? joint.def : nameOf(joint);
    std::vector<NodePtr> sites;
    std::vector<NodePtr> rest;
    for (const NodePtr& c : kids) {
      if (isSite(c)) {
        if (created && sites.empty()) rest.push_back(segment);  // where the first site was
        sites.push_back(c);
      } else {
        rest.push_back(c);
      }
    }
    kids = std::move(rest);
    Field& segKids = ensureNodeField(*segment, "children", FieldType::MFNode);
    for (const NodePtr& site : sites) {
      segKids.value.nodes.push_back(site);
      std::string siteName = nameOf(*site).empty() ? site->def : nameOf(*site);
      diags_.warning("site-under-joint", scene_.sourcePath, site->loc,
                     "HAnimSite '" + siteName + "' directly under HAnimJoint '" + jointName +
                         "' (the X3D 4.0 schema allows sites only in segments): moved into " +
                         (created ? "the new" : "the joint's") + " HAnimSegment '" +
                         nameOf(*segment) + "' (a segment has no transform: the site stays " +
                         "where it is)");
      ++report_.sitesMoved;
    }
    if (created) ++report_.segmentsAdded;
  }

  NodePtr newSegment(const Node& joint, parser::SourceLoc loc) {
    std::string base = nameOf(joint).empty() ? joint.def : nameOf(joint);
    base = asNcName((base.empty() ? std::string("joint") : base) + "_sites");
    std::string name = base;
    for (int i = 2; segmentNames_.count(name); ++i) name = base + "_" + std::to_string(i);
    segmentNames_.insert(name);
    auto seg = std::make_shared<Node>();
    seg->type = "HAnimSegment";
    seg->info = parser::findNodeType("HAnimSegment");
    seg->loc = loc;
    Field f;
    f.name = "name";
    f.value.type = FieldType::SFString;
    f.value.strings = {name};
    f.loc = loc;
    seg->fields.push_back(std::move(f));
    return seg;
  }
};

std::string defaultDefFor(const Node& n, std::string_view kind) {
  const Field* name = n.field("name");
  if (name && !name->value.strings.empty() && !name->value.strings[0].empty())
    return asNcName("hanim_" + name->value.strings[0]);
  return "hanim_" + std::string(kind);
}

// One of the lists: existing entries of the right kind kept in order, the rest appended.
void fillList(Node& humanoid, const std::string& fieldName, std::string_view type,
              const std::vector<NodePtr>& found, DefRegistry& defs, const Scene& scene,
              parser::Diagnostics& d, X3d4ExportReport& r) {
  Field& f = ensureNodeField(humanoid, fieldName, FieldType::MFNode);
  std::vector<NodePtr> list;
  std::unordered_set<const Node*> inList;
  for (const NodePtr& n : f.value.nodes) {
    if (!n || !isNative(*n, type)) {
      d.warning("list-entry-dropped", scene.sourcePath, n ? n->loc : f.loc,
                "HAnimHumanoid." + fieldName + ": " + (n ? n->type : std::string("NULL")) +
                    " entry dropped (the list holds " + std::string(type) + " nodes)");
      ++r.listEntriesDropped;
      continue;
    }
    if (inList.insert(n.get()).second) list.push_back(n);
  }
  for (const NodePtr& n : found) {
    if (inList.insert(n.get()).second) {
      list.push_back(n);
      ++r.listEntriesAdded;
    }
  }
  std::string_view kind = type.substr(5);  // "Joint"
  std::string lowerKind(kind);
  lowerKind[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lowerKind[0])));
  for (const NodePtr& n : list) {
    if (!n->def.empty()) continue;
    n->def = defs.unique(defaultDefFor(*n, lowerKind));
    ++r.defsAdded;
  }
  f.value.nodes = std::move(list);
}

// Field order of HAnimHumanoid: plain fields, then node fields so that every DEF comes before
// its USEs (the lists hold only USEs of skeleton nodes) and skinCoord comes before the skin.
int humanoidFieldRank(const Field& f) {
  static const std::map<std::string, int, std::less<>> kRank = {{"metadata", 1},
                                                                {"skeleton", 2},
                                                                {"viewpoints", 3},
                                                                {"skinBindingCoords", 4},
                                                                {"skinBindingNormals", 5},
                                                                {"skinCoord", 6},
                                                                {"skinNormal", 7},
                                                                {"skin", 8},
                                                                {"joints", 9},
                                                                {"segments", 10},
                                                                {"sites", 11},
                                                                {"motions", 12}};
  if (!parser::isNodeType(f.value.type)) return 0;
  auto it = kRank.find(f.name);
  return it == kRank.end() ? 13 : it->second;
}

// Node types whose X3D 4.0 schema content is a fixed sequence of child elements (HAnimHumanoid
// above is the other): their node fields in that order, which need not be the file's.
// ParticleSystem: X3DShapeNode's metadata, appearance, geometry, then color, emitter, physics,
// texCoord (x3d-4.0.xsd).
const std::vector<std::string_view>* schemaChildOrder(std::string_view type) {
  static const std::map<std::string_view, std::vector<std::string_view>, std::less<>> kOrder = {
      {"ParticleSystem",
       {"metadata", "appearance", "geometry", "color", "emitter", "physics", "texCoord"}},
  };
  auto it = kOrder.find(type);
  return it == kOrder.end() ? nullptr : &it->second;
}

void orderChildrenForSchema(Node& n) {
  const NodeTypeInfo* info = builtIn(n);
  const std::vector<std::string_view>* order = info ? schemaChildOrder(info->name) : nullptr;
  if (!order) return;
  auto rank = [&](const Field& f) {
    if (!parser::isNodeType(f.value.type)) return -1;
    auto it = std::find(order->begin(), order->end(), f.name);
    return static_cast<int>(it - order->begin());
  };
  std::stable_sort(n.fields.begin(), n.fields.end(),
                   [&](const Field& a, const Field& b) { return rank(a) < rank(b); });
}

// ---------------------------------------------------------------------------------------------
// Motions

struct MotionPlace {
  NodePtr motion;
  std::vector<NodePtr>* list;  // the parent's field (or nullptr for a root statement)
};

void findStrayMotions(const NodePtr& n, std::unordered_set<const Node*>& seen,
                      std::vector<MotionPlace>& out) {
  if (!n || !seen.insert(n.get()).second) return;
  forEachNodeList(*n, [&](const std::string& field, std::vector<NodePtr>& nodes) {
    bool inMotions = isNative(*n, "HAnimHumanoid") && field == "motions";
    for (const NodePtr& c : nodes) {
      if (c && !inMotions && isNative(*c, "HAnimMotion")) out.push_back({c, &nodes});
      findStrayMotions(c, seen, out);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Defaults

bool sameValue(const FieldValue& a, const FieldValue& b) {
  return a.numbers == b.numbers && a.strings == b.strings;
}

int removeDefaults(Node& n) {
  const NodeTypeInfo* info = builtIn(n);
  if (!info) return 0;
  bool humanoid = info->name == "HAnimHumanoid";
  std::size_t before = n.fields.size();
  std::erase_if(n.fields, [&](const Field& f) {
    if (humanoid && f.name == "version") return true;  // X3D 4 allows only HAnim "2.0"
    // "0 0 0" is X3D 4.0's llimit/ulimit default, but readers following X3D 3.3 (ours:
    // hanim/humanoid.h, X_ITE) read an absent limit as "no limit", so a locked axis would open.
    if (info->name == "HAnimJoint" && (f.name == "llimit" || f.name == "ulimit")) return false;
    const parser::FieldInfo* fi = info->findField(f.name);
    if (!fi || fi->name != f.name || f.value.type != fi->type) return false;
    if (parser::isNodeType(fi->type)) return f.value.nodes.empty();
    if (fi->defaultValue.empty() && !parser::isMultiple(fi->type) &&
        fi->type != FieldType::SFString)
      return false;  // no default known
    return sameValue(f.value, parser::valueFromText(fi->defaultValue, fi->type));
  });
  return static_cast<int>(before - n.fields.size());
}

// ROUTEs whose node is never named in the scene, or whose field the node type does not have
// (Castle's HAnimSegment.set_translation), are dropped: X_ITE warns about each and ignores it.
void dropBrokenRoutes(Scene& scene, parser::Diagnostics& d) {
  std::unordered_map<std::string, const Node*> named;
  parser::forEachNode(scene.body, [&](const NodePtr& n) {
    if (!n->def.empty()) named.emplace(n->def, n.get());
  });
  for (const Statement& s : scene.body.statements)
    if (const parser::Import* im = std::get_if<parser::Import>(&s))
      named.emplace(im->as.empty() ? im->exportedName : im->as, nullptr);
  auto problem = [&](const std::string& node, const std::string& field) -> std::string {
    auto it = named.find(node);
    if (it == named.end()) return "no node is named '" + node + "'";
    if (!it->second) return {};
    if (const NodeTypeInfo* info = builtIn(*it->second)) {
      if (!info->findField(field)) return std::string(info->name) + " has no field '" + field + "'";
    } else if (const parser::ProtoDecl* p = it->second->proto) {
      std::string_view f = field;
      if (!p->findField(f) && f.starts_with("set_")) f.remove_prefix(4);
      if (!p->findField(f) && f.ends_with("_changed")) f.remove_suffix(8);
      if (!p->findField(f)) return "PROTO " + p->name + " has no field '" + field + "'";
    }
    return {};
  };
  std::erase_if(scene.body.statements, [&](const Statement& s) {
    const parser::Route* r = std::get_if<parser::Route>(&s);
    if (!r) return false;
    std::string why = problem(r->fromNode, r->fromField);
    if (why.empty()) why = problem(r->toNode, r->toField);
    if (why.empty()) return false;
    d.warning("route-dropped", scene.sourcePath, r->loc,
              "ROUTE " + r->fromNode + "." + r->fromField + " TO " + r->toNode + "." + r->toField +
                  " dropped: " + why);
    return true;
  });
}

}  // namespace x3d4_export_detail

const parser::Node* findProtoHumanoid(const parser::Scene& scene) {
  const parser::Node* found = nullptr;
  parser::forEachNode(scene.body, [&](const parser::NodePtr& n) {
    if (!found && hanimKind(*n) == HAnimKind::Humanoid &&
        !x3d4_export_detail::isNative(*n, "HAnimHumanoid"))
      found = n.get();
  });
  return found;
}

X3d4ExportReport prepareForX3d4(parser::Scene& scene, parser::Diagnostics& diagnostics) {
  using namespace x3d4_export_detail;
  X3d4ExportReport report;

  if (const Node* p = findProtoHumanoid(scene)) {
    diagnostics.error("proto-humanoid", scene.sourcePath, p->loc,
                      "humanoid '" + p->type +
                          "' is a PROTO instance (H-Anim 1.1): run `hanim upgrade` first to "
                          "make native X3D HAnim nodes");
    return report;
  }
  std::vector<NodePtr> humanoids;
  parser::forEachNode(scene.body, [&](const NodePtr& n) {
    if (isNative(*n, "HAnimHumanoid")) humanoids.push_back(n);
  });
  report.humanoids = static_cast<int>(humanoids.size());

  DefRenamer renamer(scene, diagnostics, report);
  renamer.run();
  DefRegistry& defs = renamer.registry;
  detail::fieldsForX3d4(scene, diagnostics, report);
  for (const NodePtr& h : humanoids) detail::humanoidContentForX3d4(*h, scene, diagnostics, report);
  dropBrokenRoutes(scene, diagnostics);

  // Motions outside a humanoid are played by no one in X_ITE: give them to the only humanoid.
  {
    std::vector<MotionPlace> stray;
    std::unordered_set<const Node*> seen;
    for (const Statement& s : scene.body.statements)
      if (const NodePtr* n = std::get_if<NodePtr>(&s))
        if (*n && isNative(**n, "HAnimMotion")) stray.push_back({*n, nullptr});
    for (const NodePtr& root : scene.rootNodes()) findStrayMotions(root, seen, stray);
    for (const MotionPlace& m : stray) {
      if (humanoids.size() != 1) {
        diagnostics.warning("motion-outside-humanoid", scene.sourcePath, m.motion->loc,
                            "HAnimMotion outside an HAnimHumanoid's motions is not played, and "
                            "the scene has " +
                                std::to_string(humanoids.size()) + " humanoids to move it into");
        continue;
      }
      if (m.list) {
        std::erase(*m.list, m.motion);
      } else {
        std::erase_if(scene.body.statements, [&](const Statement& s) {
          const NodePtr* n = std::get_if<NodePtr>(&s);
          return n && *n == m.motion;
        });
      }
      std::vector<NodePtr>& motions =
          ensureNodeField(*humanoids[0], "motions", FieldType::MFNode).value.nodes;
      if (std::find(motions.begin(), motions.end(), m.motion) == motions.end()) {
        motions.push_back(m.motion);
        ++report.motionsMoved;
      }
    }
  }

  for (const NodePtr& h : humanoids) {
    // HAnimHumanoid has no `children` in X3D 4.0 (4.1 adds it); the XML reader puts a Metadata
    // child without containerField there. One such node is the humanoid's metadata.
    if (Field* children = h->field("children")) {
      std::vector<NodePtr>& kids = children->value.nodes;
      Field* meta = h->field("metadata");
      if (kids.size() == 1 && kids[0] && kids[0]->type.starts_with("Metadata") &&
          (!meta || meta->value.nodes.empty())) {
        ensureNodeField(*h, "metadata", FieldType::SFNode).value.nodes = {kids[0]};
        h->fields.erase(h->fields.begin() + (h->field("children") - h->fields.data()));
      } else if (!kids.empty()) {
        diagnostics.warning("humanoid-children", scene.sourcePath, h->loc,
                            "HAnimHumanoid.children is X3D 4.1, not 4.0: its " +
                                std::to_string(kids.size()) + " nodes are kept there");
      }
    }
    if (Field* skeleton = h->field("skeleton")) {  // a root listed twice is drawn twice
      std::unordered_set<const Node*> once;
      std::erase_if(skeleton->value.nodes,
                    [&](const NodePtr& n) { return n && !once.insert(n.get()).second; });
    }
    SiteMover sites(scene, diagnostics, report);
    for (const char* field : {"skeleton", "viewpoints"})
      if (Field* f = h->field(field))
        for (const NodePtr& c : f->value.nodes) sites.visit(c);
    HumanoidParts parts;
    std::unordered_set<const Node*> seen;
    for (const char* field : {"skeleton", "viewpoints"})
      if (Field* f = h->field(field))
        for (const NodePtr& c : f->value.nodes) collectParts(c, seen, parts);
    fillList(*h, "joints", "HAnimJoint", parts.joints, defs, scene, diagnostics, report);
    fillList(*h, "segments", "HAnimSegment", parts.segments, defs, scene, diagnostics, report);
    fillList(*h, "sites", "HAnimSite", parts.sites, defs, scene, diagnostics, report);
    if (Field* motions = h->field("motions"))
      for (const NodePtr& m : motions->value.nodes)
        if (m && isNative(*m, "HAnimMotion")) m->containerField = "motions";
    std::stable_sort(h->fields.begin(), h->fields.end(), [](const Field& a, const Field& b) {
      return humanoidFieldRank(a) < humanoidFieldRank(b);
    });
  }

  parser::forEachNode(scene.body, [&](const NodePtr& n) {
    report.defaultsRemoved += removeDefaults(*n);
    orderChildrenForSchema(*n);
  });

  std::set<std::string> unknown;
  std::vector<ComponentUse> used = componentsUsed(scene, &unknown);
  for (const std::string& t : unknown) {
    diagnostics.warning("unknown-node-type", scene.sourcePath, {},
                        "'" + t + "' is not an X3D 4.0 node: X_ITE and X3DOM will reject it");
    report.unknownNodeTypes.push_back(t);
  }
  // The smaller of the two web profiles with the fewest extra statements (Interchange on a tie).
  auto extra = [&](const char* profile) {
    std::vector<parser::Component> out;
    for (const ComponentUse& u : componentsLacking(used, *findX3dProfile(profile), {}))
      out.push_back({u.name, u.level, {}});
    return out;
  };
  std::vector<parser::Component> interchange = extra("Interchange");
  std::vector<parser::Component> immersive = extra("Immersive");
  bool useImmersive = immersive.size() < interchange.size();
  scene.profile = useImmersive ? "Immersive" : "Interchange";
  scene.components = useImmersive ? immersive : interchange;
  scene.version = "4.0";
  if (scene.encoding == parser::Encoding::Vrml97) scene.encoding = parser::Encoding::Classic;
  report.profile = scene.profile;
  report.components = scene.components;
  report.ok = true;
  return report;
}

}  // namespace hanim
