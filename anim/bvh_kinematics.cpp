#include "anim/bvh_kinematics.h"

#include <cassert>
#include <numbers>

namespace hanim::anim {

Eigen::Quaterniond bvhAxisRotation(BvhChannel c, double degrees) {
  const double radians = degrees * (std::numbers::pi / 180.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(bvhChannelAxis(c))));
}

Eigen::Quaterniond bvhLocalRotation(const BvhMotion& m, std::size_t frame, std::size_t joint) {
  assert(joint < m.jointCount());
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (frame == kBvhRestFrame) return q;
  assert(frame < m.frameCount);
  const double* row = m.frame(frame);
  for (std::uint32_t k = m.channelStart[joint]; k < m.channelStart[joint + 1]; ++k)
    if (isRotation(m.channels[k])) q = q * bvhAxisRotation(m.channels[k], row[k]);
  return q.normalized();
}

Eigen::Vector3d bvhLocalTranslation(const BvhMotion& m, std::size_t frame, std::size_t joint,
                                    BvhTranslation mode) {
  assert(joint < m.jointCount());
  Eigen::Vector3d t = m.offsets[joint];
  if (frame == kBvhRestFrame) return t;
  assert(frame < m.frameCount);
  const double* row = m.frame(frame);
  for (std::uint32_t k = m.channelStart[joint]; k < m.channelStart[joint + 1]; ++k) {
    if (isRotation(m.channels[k])) continue;
    const int axis = bvhChannelAxis(m.channels[k]);
    t[axis] = mode == BvhTranslation::AddOffset ? m.offsets[joint][axis] + row[k] : row[k];
  }
  return t;
}

void computeBvhGlobals(const BvhMotion& m, std::size_t frame, BvhGlobals& out,
                       BvhTranslation mode) {
  const std::size_t n = m.jointCount();
  out.rotations.resize(n);
  out.positions.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Quaterniond r = bvhLocalRotation(m, frame, j);
    const Eigen::Vector3d t = bvhLocalTranslation(m, frame, j, mode);
    const int p = m.parents[j];
    if (p < 0) {
      out.rotations[j] = r;
      out.positions[j] = t;
    } else {
      // Parents come first, so the parent's globals are ready.
      out.positions[j] = out.positions[p] + out.rotations[p] * t;
      out.rotations[j] = (out.rotations[p] * r).normalized();
    }
  }
  out.endSites.resize(m.endSiteParents.size());
  for (std::size_t s = 0; s < m.endSiteParents.size(); ++s) {
    const int p = m.endSiteParents[s];
    out.endSites[s] = out.positions[p] + out.rotations[p] * m.endSiteOffsets[s];
  }
}

}  // namespace hanim::anim
