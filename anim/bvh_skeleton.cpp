#include "anim/bvh_skeleton.h"

#include <charconv>
#include <cmath>
#include <unordered_set>

#include "anim/bvh_names.h"
#include "hanim/standard_names.h"
#include "parser/node_table.h"

namespace hanim::anim {

namespace bvh_skeleton_detail {

using parser::FieldType;
using parser::NodePtr;

NodePtr makeNode(std::string_view type, std::string def = {}) {
  auto n = std::make_shared<parser::Node>();
  n->type = std::string(type);
  n->def = std::move(def);
  n->info = parser::findNodeType(type);
  return n;
}

parser::Field& addField(parser::Node& n, std::string name, FieldType type) {
  parser::Field f;
  f.name = std::move(name);
  f.value.type = type;
  n.fields.push_back(std::move(f));
  return n.fields.back();
}

void setString(parser::Node& n, std::string name, std::string v) {
  addField(n, std::move(name), FieldType::SFString).value.strings.push_back(std::move(v));
}

void setNumbers(parser::Node& n, std::string name, FieldType type,
                std::initializer_list<double> v) {
  addField(n, std::move(name), type).value.numbers = v;
}

void addChild(parser::Node& parent, std::string_view field, NodePtr child) {
  if (parser::Field* f = parent.field(field)) {
    f->value.nodes.push_back(std::move(child));
    return;
  }
  addField(parent, std::string(field), FieldType::MFNode).value.nodes.push_back(std::move(child));
}

// A name usable as a DEF (an XML NCName and a VRML identifier): letters, digits, `_`, `-`,
// `.`; anything else becomes `_`, and a leading digit gets a `_` in front.
std::string identifier(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  if (out.empty() || (out[0] >= '0' && out[0] <= '9') || out[0] == '-' || out[0] == '.')
    out.insert(out.begin(), '_');
  return out;
}

// A thin cylinder from a to b (metres, humanoid space), as the generated models draw bones.
NodePtr bone(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  NodePtr t = makeNode("Transform");
  const Eigen::Vector3d mid = 0.5 * (a + b);
  setNumbers(*t, "translation", FieldType::SFVec3f, {mid.x(), mid.y(), mid.z()});
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), d);
  const Eigen::AngleAxisd aa(q);
  if (std::abs(aa.angle()) > 1e-12)
    setNumbers(*t, "rotation", FieldType::SFRotation,
               {aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle()});
  NodePtr shape = makeNode("Shape");
  NodePtr app = makeNode("Appearance");
  NodePtr mat = makeNode("Material");
  setNumbers(*mat, "diffuseColor", FieldType::SFColor, {0.8, 0.75, 0.6});
  addField(*app, "material", FieldType::SFNode).value.nodes.push_back(mat);
  addField(*shape, "appearance", FieldType::SFNode).value.nodes.push_back(app);
  NodePtr cyl = makeNode("Cylinder");
  setNumbers(*cyl, "height", FieldType::SFFloat, {len});
  setNumbers(*cyl, "radius", FieldType::SFFloat, {radius});
  addField(*shape, "geometry", FieldType::SFNode).value.nodes.push_back(cyl);
  addChild(*t, "children", shape);
  return t;
}

struct UnitEntry {
  std::string_view name;
  double metres;
};
constexpr UnitEntry kUnits[] = {
    {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"cmu", 0.0254 / 0.45}};

}  // namespace bvh_skeleton_detail

void bvhRestPositions(const BvhMotion& m, std::vector<Eigen::Vector3d>& joints,
                      std::vector<Eigen::Vector3d>& endSites) {
  joints.resize(m.jointCount());
  for (std::size_t j = 0; j < m.jointCount(); ++j)
    joints[j] = (m.parents[j] >= 0 ? joints[m.parents[j]] : Eigen::Vector3d::Zero()) + m.offsets[j];
  endSites.resize(m.endSiteOffsets.size());
  for (std::size_t e = 0; e < endSites.size(); ++e)
    endSites[e] = joints[m.endSiteParents[e]] + m.endSiteOffsets[e];
}

BvhUnits guessBvhUnits(const BvhMotion& m) {
  std::vector<Eigen::Vector3d> joints, ends;
  bvhRestPositions(m, joints, ends);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto* v : {&joints, &ends})
    for (const Eigen::Vector3d& p : *v) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  BvhUnits out;
  out.restHeight = hi > lo ? hi - lo : 0;
  if (!(out.restHeight > 1e-9)) return out;
  double best = INFINITY;
  for (const bvh_skeleton_detail::UnitEntry& u : bvh_skeleton_detail::kUnits) {
    const double miss = std::abs(std::log(out.restHeight * u.metres / 1.7));
    if (miss < best) {
      best = miss;
      out.metresPerUnit = u.metres;
      out.name = u.name;
    }
  }
  return out;
}

std::optional<BvhUnits> bvhUnitsFromName(std::string_view name) {
  if (name == "inch") name = "in";
  for (const bvh_skeleton_detail::UnitEntry& u : bvh_skeleton_detail::kUnits)
    if (u.name == name) return BvhUnits{u.metres, u.name, 0};
  double v = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
  if (ec != std::errc() || end != name.data() + name.size() || !(v > 0) || !std::isfinite(v))
    return std::nullopt;
  return BvhUnits{v, "custom", 0};
}

BvhSkeleton buildBvhSkeleton(const BvhMotion& m, const std::vector<std::string>& hanimNames,
                             const BvhSkeletonOptions& options) {
  using namespace bvh_skeleton_detail;
  BvhSkeleton out;
  parser::Scene& s = out.scene;
  s.encoding = parser::Encoding::Xml;
  s.version = "4.0";
  s.profile = "Immersive";
  s.components.push_back({"HAnim", 1, {}});
  s.metas.push_back({"generator", "hanim import-bvh", {}, {}});

  const double k = options.metresPerUnit;
  std::vector<Eigen::Vector3d> rest, ends;
  bvhRestPositions(m, rest, ends);

  // Joint names: the table's, else the BVH name; unique.
  std::unordered_set<std::string> used;
  out.jointNames.resize(m.jointCount());
  for (std::size_t j = 0; j < m.jointCount(); ++j) {
    std::string n = j < hanimNames.size() && !hanimNames[j].empty()
                        ? hanimNames[j]
                        : identifier(stripBvhNamePrefix(m.names[j]));
    const std::string base = n;
    for (int i = 2; !used.insert(n).second; ++i) n = base + "_" + std::to_string(i);
    out.jointNames[j] = n;
  }
  const std::string prefix = identifier(options.name) + "_";

  NodePtr h = makeNode("HAnimHumanoid", identifier(options.name));
  setString(*h, "name", options.name);
  setString(*h, "version", "2.0");
  out.humanoid = h;

  std::vector<NodePtr> joints(m.jointCount()), segments(m.jointCount());
  std::vector<NodePtr> sites;
  for (std::size_t j = 0; j < m.jointCount(); ++j) {
    NodePtr jn = makeNode("HAnimJoint", prefix + out.jointNames[j]);
    setString(*jn, "name", out.jointNames[j]);
    const Eigen::Vector3d c = rest[j] * k;
    setNumbers(*jn, "center", FieldType::SFVec3f, {c.x(), c.y(), c.z()});
    joints[j] = jn;
    if (m.parents[j] >= 0)
      addChild(*joints[m.parents[j]], "children", jn);
    else
      addChild(*h, "skeleton", jn);
  }
  // Segments with bone geometry, then End Sites as sites, inside the joint's segment.
  auto segmentOf = [&](std::size_t j) -> parser::Node& {
    if (!segments[j]) {
      // The standard segment of a standard joint (l_hip → l_thigh), else <joint>_segment.
      const StandardJoint* sj = findStandardJoint(out.jointNames[j]);
      std::string name =
          sj ? std::string(standardSegments()[sj->segment].name) : out.jointNames[j] + "_segment";
      for (int i = 2; !used.insert(name).second; ++i)
        name = out.jointNames[j] + "_segment_" + std::to_string(i);
      segments[j] = makeNode("HAnimSegment", prefix + name);
      setString(*segments[j], "name", name);
      addChild(*joints[j], "children", segments[j]);
    }
    return *segments[j];
  };
  if (options.boneRadius > 0) {
    for (std::size_t j = 0; j < m.jointCount(); ++j)
      if (m.parents[j] >= 0 && m.offsets[j].norm() * k > 1e-6)
        addChild(segmentOf(m.parents[j]), "children",
                 bone(rest[m.parents[j]] * k, rest[j] * k, options.boneRadius));
    for (std::size_t e = 0; e < ends.size(); ++e)
      if (m.endSiteOffsets[e].norm() * k > 1e-6)
        addChild(segmentOf(m.endSiteParents[e]), "children",
                 bone(rest[m.endSiteParents[e]] * k, ends[e] * k, options.boneRadius));
  }
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const int j = m.endSiteParents[e];
    std::string name = out.jointNames[j] + "_tip";
    for (int i = 2; !used.insert(name).second; ++i)
      name = out.jointNames[j] + "_tip_" + std::to_string(i);
    NodePtr site = makeNode("HAnimSite", prefix + name);
    setString(*site, "name", name);
    const Eigen::Vector3d p = ends[e] * k;
    setNumbers(*site, "translation", FieldType::SFVec3f, {p.x(), p.y(), p.z()});
    addChild(segmentOf(j), "children", site);
    sites.push_back(site);
  }
  // The `joints`, `segments` and `sites` lists (USE of the nodes above), which browsers use to
  // find joints by name.
  for (const NodePtr& jn : joints) addChild(*h, "joints", jn);
  for (const NodePtr& sn : segments)
    if (sn) addChild(*h, "segments", sn);
  for (const NodePtr& sn : sites) addChild(*h, "sites", sn);
  s.body.statements.emplace_back(h);
  return out;
}

HAnimMotion bvhToMotion(const BvhMotion& m, const std::vector<std::string>& jointNames,
                        double metresPerUnit, const std::string& name, bool loop) {
  HAnimMotion out;
  out.name = name;
  out.def = bvh_skeleton_detail::identifier(name) + "_motion";
  out.description = "Motion capture imported from BVH";
  out.frameDuration = m.frameTime;
  out.loop = loop;
  out.endFrame = m.frameCount > 0 ? static_cast<int>(m.frameCount - 1) : 0;
  // Channel groups: joints with channels only; `used` maps BVH channel → kept.
  std::vector<std::size_t> kept;
  for (std::size_t j = 0; j < m.jointCount(); ++j) {
    if (m.channelCountOf(j) == 0) continue;
    out.joints.push_back(jointNames[j]);
    for (std::uint32_t c = m.channelStart[j]; c < m.channelStart[j + 1]; ++c) {
      const std::string_view cn = bvhChannelName(m.channels[c]);
      out.channels.push_back(motionChannelFromName(cn));
      out.channelNames.emplace_back(cn);
      kept.push_back(c);
    }
    out.groupStart.push_back(static_cast<std::uint32_t>(out.channels.size()));
  }
  out.values.reserve(m.frameCount * kept.size());
  for (std::size_t f = 0; f < m.frameCount; ++f) {
    const double* row = m.frame(f);
    for (std::size_t c : kept)
      out.values.push_back(isRotation(m.channels[c]) ? row[c] : row[c] * metresPerUnit);
  }
  return out;
}

}  // namespace hanim::anim
