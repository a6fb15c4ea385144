#include "hanim/transform.h"

#include <cmath>

namespace hanim {

Quat quaternionFromAxisAngle(double x, double y, double z, double angle) {
  const double norm = std::sqrt(x * x + y * y + z * z);
  if (!(norm > 0.0) || !std::isfinite(norm) || !std::isfinite(angle)) return Quat::Identity();
  const double h = 0.5 * angle;
  const double s = std::sin(h) / norm;
  return Quat(std::cos(h), x * s, y * s, z * s);
}

Eigen::Vector4d axisAngleFromQuaternion(const Quat& q) {
  Quat u = q.normalized();
  if (u.w() < 0) u.coeffs() = -u.coeffs();  // angle in [0, π]
  const double s = u.vec().norm();
  if (s < 1e-300) return {0, 0, 1, 0};
  const double angle = 2.0 * std::atan2(s, u.w());
  return {u.x() / s, u.y() / s, u.z() / s, angle};
}

bool isIdentity(const TransformFields& f) {
  return f.translation == Vec3::Zero() && f.scale == Vec3::Ones() &&
         (f.rotation.vec() == Vec3::Zero());
}

}  // namespace hanim
