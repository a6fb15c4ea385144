#include "hanim/humanoid.h"

#include <unordered_map>
#include <unordered_set>

#include "hanim/detail/node_fields.h"
#include "hanim/name_mapping.h"

namespace hanim {
namespace {

using detail::readNodes;
using parser::Node;
using parser::NodePtr;

constexpr std::string_view kJointFields[] = {"name",        "center",         "rotation",
                                             "translation", "scale",          "scaleOrientation",
                                             "llimit",      "ulimit",         "limitOrientation",
                                             "stiffness",   "skinCoordIndex", "skinCoordWeight",
                                             "displacers",  "children",       "bboxCenter",
                                             "bboxSize",    "metadata",       "description",
                                             "visible",     "bboxDisplay"};
constexpr std::string_view kSegmentFields[] = {
    "name",        "mass",     "centerOfMass", "momentsOfInertia", "coord",
    "displacers",  "children", "bboxCenter",   "bboxSize",         "metadata",
    "description", "visible",  "bboxDisplay"};
constexpr std::string_view kHumanoidFields[] = {"name",
                                                "version",
                                                "info",
                                                "loa",
                                                "skeletalConfiguration",
                                                "translation",
                                                "rotation",
                                                "scale",
                                                "scaleOrientation",
                                                "center",
                                                "skeleton",
                                                "humanoidBody",
                                                "joints",
                                                "segments",
                                                "sites",
                                                "viewpoints",
                                                "skin",
                                                "skinCoord",
                                                "skinNormal",
                                                "skinBindingCoords",
                                                "skinBindingNormals",
                                                "jointBindingPositions",
                                                "jointBindingRotations",
                                                "jointBindingScales",
                                                "children",
                                                "motions",
                                                "motionsEnabled",
                                                "bboxCenter",
                                                "bboxSize",
                                                "metadata",
                                                "description",
                                                "visible",
                                                "bboxDisplay"};

// Fields of grouping nodes that hold children (X3D and the VRML97 spellings).
constexpr std::string_view kChildFields[] = {"children", "choice", "level"};

bool isTransform(const Node& n) { return n.type == "Transform" && !n.proto; }

std::vector<NodePtr> childrenOf(const Node& n) {
  std::vector<NodePtr> out;
  for (std::string_view f : kChildFields)
    for (NodePtr& c : readNodes(n, f)) out.push_back(std::move(c));
  return out;
}

std::string label(const Node& n) {
  std::string name = detail::readString(n, "name");
  if (!name.empty()) return "'" + name + "'";
  if (!n.def.empty()) return "DEF " + n.def;
  return n.type;
}

class Builder {
 public:
  Builder(const parser::Scene& scene, parser::Diagnostics& diags)
      : file_(scene.sourcePath), diags_(diags) {}

  Humanoid build(const NodePtr& node, const Affine& enclosing) {
    const Node& n = *node;
    h_ = Humanoid{};
    h_.origin = {node, n.loc};
    h_.def = n.def;
    h_.enclosing = enclosing;
    h_.name = detail::readString(n, "name");
    h_.version = detail::readString(n, "version");
    h_.info = detail::readStrings(n, "info");
    h_.loa = static_cast<int>(detail::readNumber(n, "loa", -1));
    if (detail::hasValue(n, "skeletalConfiguration"))
      h_.skeletalConfiguration = detail::readString(n, "skeletalConfiguration");
    h_.transform = detail::readTransformFields(n);
    h_.viewpoints = readNodes(n, "viewpoints");
    h_.skin = readNodes(n, "skin");
    h_.skinCoord = detail::readNode(n, "skinCoord");
    h_.skinNormal = detail::readNode(n, "skinNormal");
    h_.skinBindingCoords = detail::readNode(n, "skinBindingCoords");
    h_.skinBindingNormals = detail::readNode(n, "skinBindingNormals");
    h_.jointBindingPositions = detail::readVec3s(n, "jointBindingPositions");
    h_.jointBindingRotations = detail::readRotations(n, "jointBindingRotations");
    h_.jointBindingScales = detail::readVec3s(n, "jointBindingScales");
    h_.extraFields = detail::extraFields(n, kHumanoidFields);

    // X3D `skeleton`; H-Anim 1.1 `humanoidBody`.
    std::vector<NodePtr> skeleton = readNodes(n, "skeleton");
    if (skeleton.empty()) skeleton = readNodes(n, "humanoidBody");
    // A root joint written without containerField='skeleton' lands in `children` (XML).
    if (skeleton.empty()) skeleton = readNodes(n, "children");
    std::unordered_set<const Node*> roots;
    for (const NodePtr& c : skeleton) {
      // JinComplete lists its root twice (DEF, then USE): harmless, so only a warning.
      if (!roots.insert(c.get()).second) {
        warn("skeleton-repeated", *c, label(*c) + " is listed twice in the skeleton");
        continue;
      }
      visit(c, -1, Affine::Identity(), false, -1);
    }
    collectJointList(n);
    // HAnimSites in `viewpoints` hold the humanoid's cameras, placed relative to the humanoid.
    for (const NodePtr& c : h_.viewpoints)
      if (hanimKind(*c) == HAnimKind::Site && !seen_.count(c.get())) {
        addSite(c, -1, -1, Affine::Identity());
        h_.sites.back().viewpoint = true;
      }
    collectListed(n, "segments", HAnimKind::Segment);
    collectListed(n, "sites", HAnimKind::Site);
    return std::move(h_);
  }

 private:
  void warn(std::string code, const Node& n, std::string msg) {
    diags_.warning(std::move(code), file_, n.loc, std::move(msg));
  }

  // `joint`: the enclosing joint; `offset`: plain Transforms since that joint; `segment`: the
  // enclosing segment, if any.
  void visit(const NodePtr& node, int joint, const Affine& offset, bool hasOffset, int segment) {
    const Node& n = *node;
    switch (hanimKind(n)) {
      case HAnimKind::Joint:
        addJoint(node, joint, offset, hasOffset);
        return;
      case HAnimKind::Segment:
        addSegment(node, joint, offset);
        return;
      case HAnimKind::Site:
        addSite(node, joint, segment, offset);
        return;
      case HAnimKind::Displacer:
        addDisplacer(node, joint, segment);
        return;
      case HAnimKind::Humanoid:
        warn("nested-humanoid", n,
             "a humanoid inside humanoid " + label(*h_.origin.node) +
                 " is not part of its skeleton");
        return;
      case HAnimKind::None:
        break;
    }
    if (isTransform(n)) {
      Affine m = offset * x3dTransform(detail::readTransformFields(n));
      for (const NodePtr& c : childrenOf(n)) visit(c, joint, m, true, segment);
      return;
    }
    for (const NodePtr& c : childrenOf(n)) visit(c, joint, offset, hasOffset, segment);
  }

  int addJoint(const NodePtr& node, int parent, const Affine& offset, bool hasOffset) {
    const Node& n = *node;
    if (auto it = jointIndex_.find(&n); it != jointIndex_.end()) {
      diags_.error("joint-reused", file_, n.loc,
                   "joint " + label(n) +
                       " is reached twice (USE) in the skeleton; the second "
                       "occurrence is ignored");
      return it->second;
    }
    const int index = h_.jointCount();
    jointIndex_.emplace(&n, index);
    Joint j;
    j.name = detail::readString(n, "name");
    j.def = n.def;
    j.standardName = std::string(standardJointName(j.name));
    if (j.standardName.empty() && !n.def.empty())
      j.standardName = std::string(standardJointName(n.def));
    j.rest = detail::readTransformFields(n);
    j.llimit = detail::readNumbers(n, "llimit");
    j.ulimit = detail::readNumbers(n, "ulimit");
    j.limitOrientation = detail::readRotation(n, "limitOrientation");
    j.stiffness = detail::hasValue(n, "stiffness") ? detail::readNumbers(n, "stiffness")
                                                   : std::vector<double>{0, 0, 0};
    j.skinCoordIndex = detail::readInts(n, "skinCoordIndex");
    j.skinCoordWeight = detail::readNumbers(n, "skinCoordWeight");
    j.extraFields = detail::extraFields(n, kJointFields);
    j.origin = {node, n.loc};
    if (!j.name.empty()) {
      auto [it, fresh] = jointNames_.emplace(j.name, index);
      if (!fresh)
        warn("duplicate-joint-name", n,
             "joint name '" + j.name + "' is also used by an earlier joint" +
                 (h_.joints[it->second].def.empty() ? ""
                                                    : " (DEF " + h_.joints[it->second].def + ")"));
    }
    h_.parents.push_back(parent);
    h_.centers.push_back(j.rest.center);
    h_.scaleOrientations.push_back(j.rest.scaleOrientation);
    h_.joints.push_back(std::move(j));
    h_.offsets.push_back(hasOffset ? offset : Affine::Identity());
    h_.hasOffset.push_back(hasOffset && !offset.matrix().isIdentity(0.0) ? 1 : 0);
    for (const NodePtr& d : readNodes(n, "displacers")) addDisplacer(d, index, -1);
    for (const NodePtr& c : childrenOf(n)) visit(c, index, Affine::Identity(), false, -1);
    return index;
  }

  void addSegment(const NodePtr& node, int joint, const Affine& offset) {
    const Node& n = *node;
    if (!seen_.insert(&n).second) return;
    const int index = static_cast<int>(h_.segments.size());
    Segment s;
    s.name = detail::readString(n, "name");
    s.def = n.def;
    s.standardName = std::string(standardSegmentName(s.name));
    if (s.standardName.empty() && !n.def.empty())
      s.standardName = std::string(standardSegmentName(n.def));
    s.joint = joint;
    s.offset = offset;
    s.mass = detail::readNumber(n, "mass", 0);
    s.centerOfMass = detail::readVec3(n, "centerOfMass", Vec3::Zero());
    s.momentsOfInertia = detail::readNumbers(n, "momentsOfInertia");
    s.extraFields = detail::extraFields(n, kSegmentFields);
    s.origin = {node, n.loc};
    h_.segments.push_back(std::move(s));
    for (const NodePtr& d : readNodes(n, "displacers")) addDisplacer(d, joint, index);
    // Sites (1.1) and geometry live in the segment's children.
    for (const NodePtr& c : childrenOf(n)) visit(c, joint, offset, true, index);
  }

  void addSite(const NodePtr& node, int joint, int segment, const Affine& offset) {
    const Node& n = *node;
    if (!seen_.insert(&n).second) return;
    Site s;
    s.name = detail::readString(n, "name");
    s.def = n.def;
    s.standardName = standardSiteName(s.name);
    if (s.standardName.empty() && !n.def.empty()) s.standardName = standardSiteName(n.def);
    s.joint = joint;
    s.segment = segment;
    s.offset = offset;
    s.local = detail::readTransformFields(n);
    s.origin = {node, n.loc};
    h_.sites.push_back(std::move(s));
  }

  void addDisplacer(const NodePtr& node, int joint, int segment) {
    const Node& n = *node;
    if (hanimKind(n) != HAnimKind::Displacer || !seen_.insert(&n).second) return;
    const int index = static_cast<int>(h_.displacers.size());
    Displacer d;
    d.name = detail::readString(n, "name");
    d.def = n.def;
    d.joint = joint;
    d.segment = segment;
    d.coordIndex = detail::readInts(n, "coordIndex");
    d.displacements = detail::readVec3s(n, "displacements");
    d.weight = detail::readNumber(n, "weight", 0);
    d.origin = {node, n.loc};
    h_.displacers.push_back(std::move(d));
    if (segment >= 0)
      h_.segments[segment].displacers.push_back(index);
    else if (joint >= 0)
      h_.joints[joint].displacers.push_back(index);
  }

  // The `joints` field: indices in its order; joints it lists outside the skeleton become
  // extra roots; joints of the tree it omits are appended.
  void collectJointList(const Node& n) {
    std::vector<NodePtr> listed = readNodes(n, "joints");
    std::unordered_set<int> inList;
    for (const NodePtr& c : listed) {
      if (hanimKind(*c) != HAnimKind::Joint) {
        warn("joints-field-not-joint", *c, "the joints field lists a " + c->type + " node");
        continue;
      }
      int index;
      if (auto it = jointIndex_.find(c.get()); it != jointIndex_.end()) {
        index = it->second;
      } else {
        warn("joint-outside-skeleton", *c,
             "joint " + label(*c) + " is listed in joints but not reachable from the skeleton");
        index = addJoint(c, -1, Affine::Identity(), false);
      }
      if (inList.insert(index).second) h_.jointList.push_back(index);
    }
    int missing = 0;
    for (int i = 0; i < h_.jointCount(); ++i)
      if (!inList.count(i)) {
        h_.jointList.push_back(i);
        ++missing;
      }
    if (missing > 0)
      warn("joints-field-filled", n,
           listed.empty() ? "the joints field is empty; filled with the " +
                                std::to_string(missing) + " joints of the skeleton"
                          : "the joints field omits " + std::to_string(missing) +
                                " joints of the skeleton; they were appended");
  }

  void collectListed(const Node& n, std::string_view field, HAnimKind kind) {
    for (const NodePtr& c : readNodes(n, field)) {
      if (hanimKind(*c) != kind || seen_.count(c.get())) continue;
      warn(std::string(field == "segments" ? "segment" : "site") + "-outside-skeleton", *c,
           label(*c) + " is listed in " + std::string(field) + " but not in the skeleton");
      if (kind == HAnimKind::Segment)
        addSegment(c, -1, Affine::Identity());
      else
        addSite(c, -1, -1, Affine::Identity());
    }
  }

  std::string file_;
  parser::Diagnostics& diags_;
  Humanoid h_;
  std::unordered_map<const Node*, int> jointIndex_;
  std::unordered_map<std::string, int> jointNames_;
  std::unordered_set<const Node*> seen_;  // segments, sites, displacers
};

// Finds humanoids depth first, accumulating the Transforms above them.
void findHumanoids(const NodePtr& node, const Affine& m, std::unordered_set<const Node*>& seen,
                   std::vector<std::pair<NodePtr, Affine>>& out) {
  if (!node || !seen.insert(node.get()).second) return;
  const Node& n = *node;
  if (hanimKind(n) == HAnimKind::Humanoid) {
    out.emplace_back(node, m);
    return;
  }
  if (hanimKind(n) != HAnimKind::None) return;  // stray joints etc. are not humanoids
  const Affine here = isTransform(n) ? Affine(m * x3dTransform(detail::readTransformFields(n))) : m;
  for (const parser::Field& f : n.fields)
    for (const NodePtr& c : f.value.nodes) findHumanoids(c, here, seen, out);
}

}  // namespace

int Humanoid::findJoint(std::string_view nameOrStandard) const {
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].name == nameOrStandard) return i;
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].standardName == nameOrStandard) return i;
  return -1;
}

Result<std::vector<Humanoid>> buildHumanoids(const parser::Scene& scene) {
  Result<std::vector<Humanoid>> r;
  std::vector<std::pair<NodePtr, Affine>> found;
  std::unordered_set<const Node*> seen;
  for (const NodePtr& root : scene.rootNodes())
    findHumanoids(root, Affine::Identity(), seen, found);
  if (found.empty())
    r.diagnostics.warning("no-humanoid", scene.sourcePath, {}, "the scene has no humanoid");
  for (const auto& [node, m] : found) {
    Builder one(scene, r.diagnostics);  // fresh name/USE tables per humanoid
    r.value.push_back(one.build(node, m));
  }
  return r;
}

Result<Humanoid> buildHumanoid(const parser::Scene& scene) {
  Result<Humanoid> r;
  Result<std::vector<Humanoid>> all = buildHumanoids(scene);
  for (const parser::Diagnostic& d : all.diagnostics.all()) {
    if (d.code == "no-humanoid") continue;
    r.diagnostics.add(d.severity, d.code, d.file, d.loc, d.message);
  }
  if (all.value.empty())
    r.diagnostics.error("no-humanoid", scene.sourcePath, {}, "the scene has no humanoid");
  else
    r.value = std::move(all.value.front());
  return r;
}

}  // namespace hanim
