#include "hanim/forward_kinematics.h"

namespace hanim {

void resizeGlobals(const Humanoid& h, Globals& out) {
  const auto n = static_cast<std::size_t>(h.jointCount());
  out.joints.resize(n);
  out.world.resize(n);
  out.centers.resize(n);
  out.worldCenters.resize(n);
  out.sites.resize(h.sites.size());
  out.worldSites.resize(h.sites.size());
}

bool computeJointMatrices(const Humanoid& h, const Pose& pose, std::span<Affine> out) {
  const int n = h.jointCount();
  if (static_cast<int>(out.size()) != n || pose.jointCount() != n ||
      static_cast<int>(pose.translation.size()) != n || static_cast<int>(pose.scale.size()) != n)
    return false;
  // The same product as x3dTransform, written out so that no 4×4 temporaries are formed.
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d m = pose.rotation[i].toRotationMatrix();
    const Vec3& s = pose.scale[i];
    if (s.x() != 1.0 || s.y() != 1.0 || s.z() != 1.0) {
      const Eigen::Matrix3d so = h.scaleOrientations[i].toRotationMatrix();
      m = m * so * s.asDiagonal() * so.transpose();
    }
    const Vec3& c = h.centers[i];
    Vec3 t = pose.translation[i] + c - m * c;
    if (h.hasOffset[i]) {
      const Affine& o = h.offsets[i];
      t = o.linear() * t + o.translation();
      m = o.linear() * m;
    }
    Affine& g = out[i];
    const int p = h.parents[i];
    if (p >= 0) {
      const Affine& pg = out[p];
      g.translation().noalias() = pg.linear() * t + pg.translation();
      g.linear().noalias() = pg.linear() * m;
    } else {
      g.linear() = m;
      g.translation() = t;
    }
    g.makeAffine();
  }
  return true;
}

bool computeGlobals(const Humanoid& h, const Pose& pose, Globals& out) {
  if (out.joints.size() != h.parents.size() || out.sites.size() != h.sites.size())
    resizeGlobals(h, out);
  if (!computeJointMatrices(h, pose, out.joints)) return false;
  out.humanoidToWorld = h.enclosing * x3dTransform(pose.humanoid);
  const Affine& w = out.humanoidToWorld;
  for (int i = 0; i < h.jointCount(); ++i) {
    out.world[i] = w * out.joints[i];
    out.centers[i] = out.joints[i] * h.centers[i];
    out.worldCenters[i] = w * out.centers[i];
  }
  for (std::size_t s = 0; s < h.sites.size(); ++s) {
    const Site& site = h.sites[s];
    const bool posed = pose.sites.size() == h.sites.size();
    Affine m = site.offset * x3dTransform(posed ? pose.sites[s] : site.local);
    if (site.joint >= 0) m = out.joints[site.joint] * m;
    out.sites[s] = m.translation();
    out.worldSites[s] = w * out.sites[s];
  }
  return true;
}

}  // namespace hanim
