// The node tree of the glTF writer (gltf/write_gltf.h): enclosing node, humanoid node, one node
// per joint with world matrix W_j = G_j · T(c_j).
#include <cmath>
#include <numbers>

#include "gltf/detail/gltf_builder.h"
#include "hanim/pose.h"

namespace hanim::gltf::detail {
namespace {

bool uniform(const Vec3& s) {
  const double m = s.cwiseAbs().maxCoeff();
  return std::abs(s.x() - s.y()) <= 1e-12 * m && std::abs(s.x() - s.z()) <= 1e-12 * m;
}

bool trivialRotation(const Quat& q) { return std::abs(std::abs(q.w()) - 1) < 1e-15; }

tinygltf::Node trsNode(const std::string& name, const Trs& trs) {
  tinygltf::Node n;
  n.name = name;
  if (!trs.t.isZero(0)) n.translation = toVector(trs.t);
  if (!trivialRotation(trs.r)) n.rotation = toVector(trs.r.normalized());
  if (trs.s != Vec3::Ones()) n.scale = toVector(trs.s);
  return n;
}

std::string label(const std::string& name, const std::string& def, const std::string& fallback) {
  return !name.empty() ? name : !def.empty() ? def : fallback;
}

// The humanoid node's TRS from its X3D fields; the map its translation keys go through.
Trs humanoidTrs(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  const TransformFields& f = h.transform;
  Trs trs;
  if (uniform(f.scale) || trivialRotation(f.scaleOrientation)) {
    trs.r = f.rotation;
    trs.s = f.scale;
    b.humanoidMap.shift = f.center - f.rotation * f.scale.cwiseProduct(f.center);
    trs.t = f.translation + b.humanoidMap.shift;
  } else if (!decomposeTrs(x3dTransform(f), trs)) {
    b.warn("gltf-not-trs", h.origin.loc,
           "the humanoid's scale with its scaleOrientation is a shear, which a glTF node "
           "cannot hold: written as the nearest rotation and scale");
  }
  return trs;
}

// Joint j's map from pose values to its node's TRS (gltf/detail/gltf_builder.h JointMap).
JointMap jointMap(GltfBuilder& b, int j) {
  const Humanoid& h = *b.humanoid;
  JointMap m;
  m.center = h.centers[j];
  const int p = h.parents[j];
  m.parentCenter = p >= 0 ? h.centers[p] : Vec3::Zero();
  if (!h.hasOffset[j]) return m;
  Trs o;
  const bool exact = decomposeTrs(h.offsets[j], o);
  m.offsetTranslation = o.t;
  m.offsetRotation = o.r;
  m.offsetScale = std::cbrt(o.s.x() * o.s.y() * o.s.z());
  if (!exact || !uniform(o.s) || m.offsetScale <= 0)
    b.warn("gltf-not-trs", h.joints[j].origin.loc,
           "the Transforms above joint '" + label(h.joints[j].name, h.joints[j].def, "") +
               "' scale unevenly (or mirror), which glTF's translation / rotation / scale "
               "cannot follow through its rotation: approximated by a uniform scale");
  if (m.offsetScale <= 0) m.offsetScale = m.offsetScale < 0 ? -m.offsetScale : 1.0;
  return m;
}

}  // namespace

void writeSkeleton(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  int parent = -1;
  if (b.options.vrm == VrmVersion::Vrm0) {
    // VRM 0.x models face −Z; H-Anim humanoids face +Z.
    Trs turn;
    turn.r = Quat(Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitY()));
    parent = b.addNode(trsNode(uniqueNodeName(b, "vrm0_forward"), turn));
    b.addChild(-1, parent);
  }
  if (!h.enclosing.matrix().isIdentity(1e-15)) {
    Trs e;
    if (!decomposeTrs(h.enclosing, e))
      b.warn("gltf-not-trs", h.origin.loc,
             "the Transforms around the humanoid shear it, which a glTF node cannot hold: "
             "written as the nearest rotation and scale");
    const int n = b.addNode(trsNode(uniqueNodeName(b, "enclosing"), e));
    b.addChild(parent, n);
    parent = n;
  }
  b.humanoidNode =
      b.addNode(trsNode(uniqueNodeName(b, label(h.name, h.def, "humanoid")), humanoidTrs(b)));
  b.addChild(parent, b.humanoidNode);

  const Pose rest = restPose(h);
  const int n = h.jointCount();
  b.jointNodes.assign(n, -1);
  b.jointMaps.resize(n);
  int sheared = 0;
  for (int j = 0; j < n; ++j) {
    const Joint& joint = h.joints[j];
    const JointMap m = jointMap(b, j);
    b.jointMaps[j] = m;
    if (!uniform(rest.scale[j]) && !trivialRotation(h.scaleOrientations[j])) ++sheared;
    Trs trs{m.translation(rest.translation[j]), m.rotation(rest.rotation[j]),
            m.scale(rest.scale[j])};
    b.jointNodes[j] = b.addNode(trsNode(
        uniqueNodeName(b, label(joint.name, joint.def, "joint_" + std::to_string(j))), trs));
    b.addChild(h.parents[j] >= 0 ? b.jointNodes[h.parents[j]] : b.humanoidNode, b.jointNodes[j]);
  }
  if (sheared > 0)
    b.warn("gltf-not-trs", h.origin.loc,
           std::to_string(sheared) +
               " joints scale unevenly along a scaleOrientation, a shear "
               "glTF nodes cannot hold: written without the scaleOrientation");
  b.report.joints = n;
}

}  // namespace hanim::gltf::detail
