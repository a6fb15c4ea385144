#include "viewer/joint_dofs.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hanim::viewer {
namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
}

std::array<DofRange, 3> dofRanges(const Joint& joint) {
  std::array<DofRange, 3> out;
  for (int k = 0; k < 3; ++k) {
    if (joint.llimit.size() < 3 || joint.ulimit.size() < 3) continue;  // unconstrained
    const double lo = joint.llimit[k] * kDegrees, hi = joint.ulimit[k] * kDegrees;
    out[k].lower = std::min(lo, hi);
    out[k].upper = std::max(lo, hi);
    out[k].locked = lo == hi;
  }
  return out;
}

std::array<double, 3> dofAngles(const Joint& joint, const Quat& rotation) {
  const Quat& l = joint.limitOrientation;
  const Eigen::Matrix3d r = (l.conjugate() * rotation * l).toRotationMatrix();
  // R = Rx(a) · Ry(b) · Rz(c): r02 = sin b, r12 = -sin a cos b, r22 = cos a cos b,
  // r01 = -cos b sin c, r00 = cos b cos c.
  const double b = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double a = std::atan2(-r(1, 2), r(2, 2));
  const double c = std::atan2(-r(0, 1), r(0, 0));
  return {a * kDegrees, b * kDegrees, c * kDegrees};
}

Quat rotationFromDofs(const Joint& joint, const std::array<double, 3>& d) {
  const Quat local = Quat(Eigen::AngleAxisd(d[0] / kDegrees, Vec3::UnitX())) *
                     Quat(Eigen::AngleAxisd(d[1] / kDegrees, Vec3::UnitY())) *
                     Quat(Eigen::AngleAxisd(d[2] / kDegrees, Vec3::UnitZ()));
  const Quat& l = joint.limitOrientation;
  return (l * local * l.conjugate()).normalized();
}

}  // namespace hanim::viewer
