#include "bench/kdl_humanoid.h"

#include <kdl/segment.hpp>

#include "ik/detail/kinematics.h"

namespace hanim::bench {

namespace {
KDL::Vector kdlVector(const Vec3& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
std::string dofName(int d) { return "dof" + std::to_string(d); }
}  // namespace

KdlHumanoid buildKdlHumanoid(const ik::IkModel& model, std::span<const ik::Effector> effectors,
                             double freeRange) {
  const Humanoid& h = *model.humanoid;
  KdlHumanoid k;
  k.zeroPose = restPose(h);
  for (const ik::JointDofs& jd : model.dofs.joints) {
    if (jd.rotationCount > 0) k.zeroPose.rotation[jd.joint] = Quat::Identity();
    if (jd.firstTranslation >= 0) k.zeroPose.translation[jd.joint] = Vec3::Zero();
  }
  ik::IkData data = ik::makeIkData(model);
  ik::setPose(model, k.zeroPose, data);
  ik::detail::updateKinematics(model, {}, data);

  const int n = model.dofs.size();
  k.lower.resize(n);
  k.upper.resize(n);
  // The segment a DOF's joint hangs from: the nearest DOF up the tree, or the base.
  auto hookOf = [&](int joint, int before) -> std::string {
    for (int d = before - 1; d >= 0; --d)
      if (model.moves(d, joint)) return dofName(d);
    return "base";
  };
  for (int d = 0; d < n; ++d) {
    const ik::Dof& dof = model.dofs.dofs[d];
    const KDL::Vector axis = kdlVector(data.axis[d]);
    const KDL::Vector centre = kdlVector(data.origin[d]);
    KDL::Segment segment;
    if (dof.kind == ik::DofKind::Translation) {
      segment = KDL::Segment(
          dofName(d), KDL::Joint(dofName(d), KDL::Vector::Zero(), axis, KDL::Joint::TransAxis));
      k.lower(d) = -1;
      k.upper(d) = 1;
    } else {
      segment = KDL::Segment(dofName(d), KDL::Joint(dofName(d), centre, axis, KDL::Joint::RotAxis));
      const bool free = dof.kind == ik::DofKind::Ball || !std::isfinite(dof.lower);
      k.lower(d) = free ? -freeRange : dof.lower;
      k.upper(d) = free ? freeRange : dof.upper;
    }
    k.tree.addSegment(segment, hookOf(dof.joint, d));
  }
  for (std::size_t e = 0; e < effectors.size(); ++e) {
    const std::string name = "effector" + std::to_string(e);
    k.tree.addSegment(KDL::Segment(name, KDL::Joint(KDL::Joint::Fixed),
                                   effectorFrame(h, k.zeroPose, effectors[e])),
                      hookOf(effectors[e].joint, n));
    k.endpoints.push_back(name);
  }
  return k;
}

KDL::Chain kdlChain(const KdlHumanoid& k, int e) {
  KDL::Chain chain;
  k.tree.getChain("base", k.endpoints[static_cast<std::size_t>(e)], chain);
  return chain;
}

Pose poseFromQ(const ik::IkModel& model, const KdlHumanoid& k, const KDL::JntArray& q) {
  Pose pose = k.zeroPose;
  for (const ik::JointDofs& jd : model.dofs.joints) {
    if (jd.rotationCount > 0) {
      Vec3 angles = Vec3::Zero();
      for (int a = 0; a < 3; ++a)
        if (jd.rotationDof[a] >= 0) angles[a] = q(jd.rotationDof[a]);
      pose.rotation[jd.joint] = ik::eulerRotation(jd.limitOrientation, angles);
    }
    if (jd.firstTranslation >= 0)
      for (int a = 0; a < 3; ++a) pose.translation[jd.joint][a] = q(jd.firstTranslation + a);
  }
  return pose;
}

KDL::Frame effectorFrame(const Humanoid& h, const Pose& pose, const ik::Effector& e) {
  const Vec3 p = ik::effectorPosition(h, pose, e);
  const Quat r = ik::effectorOrientation(h, pose, e);
  return KDL::Frame(KDL::Rotation::Quaternion(r.x(), r.y(), r.z(), r.w()), kdlVector(p));
}

void frameError(const KDL::Frame& a, const KDL::Frame& b, double& position, double& angle) {
  position = (a.p - b.p).Norm();
  // Not KDL::diff: its Rotation::GetRot calls angles below ~1e-6 zero.
  double x, y, z, w;
  a.M.GetQuaternion(x, y, z, w);
  const Quat qa(w, x, y, z);
  b.M.GetQuaternion(x, y, z, w);
  const Quat qb(w, x, y, z);
  angle = qa.normalized().angularDistance(qb.normalized());
}

}  // namespace hanim::bench
