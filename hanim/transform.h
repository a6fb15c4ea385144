// The X3D transform (Transform, HAnimJoint, HAnimSite, HAnimHumanoid):
//   M = T(translation) · T(center) · R(rotation) · R(scaleOrientation) · S(scale)
//       · R(scaleOrientation)⁻¹ · T(−center)
// with column vectors (p' = M·p). This is the one place that order is written down.
#pragma once

#include <Eigen/Geometry>

namespace hanim {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
// An affine 4×4 matrix (last row 0 0 0 1); `.matrix()` is the Eigen::Matrix4d.
using Affine = Eigen::Affine3d;

// The five transform fields, with the X3D defaults.
struct TransformFields {
  Vec3 translation = Vec3::Zero();
  Quat rotation = Quat::Identity();
  Vec3 scale = Vec3::Ones();
  Quat scaleOrientation = Quat::Identity();
  Vec3 center = Vec3::Zero();
};

// SFRotation (x y z angle, radians) as a unit quaternion. The axis need not be unit length
// (real files have unnormalised axes); a zero (or non-finite) axis gives the identity.
Quat quaternionFromAxisAngle(double x, double y, double z, double angle);
// The reverse, as (x, y, z, angle) with a unit axis and angle in [0, π]; identity → 0 0 1 0.
Eigen::Vector4d axisAngleFromQuaternion(const Quat& q);

// M for the given fields. Quaternions are assumed unit length.
inline Affine x3dTransform(const Vec3& translation, const Quat& rotation, const Vec3& scale,
                           const Quat& scaleOrientation, const Vec3& center) {
  Eigen::Matrix3d m = rotation.toRotationMatrix();
  if (scale != Vec3::Ones()) {
    const Eigen::Matrix3d so = scaleOrientation.toRotationMatrix();
    m = m * so * scale.asDiagonal() * so.transpose();
  }
  Affine out;
  out.linear() = m;
  // T·C·(R·SR·S·SR⁻¹)·C⁻¹ has translation t + c − M·c.
  out.translation() = translation + center - m * center;
  out.makeAffine();
  return out;
}

inline Affine x3dTransform(const TransformFields& f) {
  return x3dTransform(f.translation, f.rotation, f.scale, f.scaleOrientation, f.center);
}

// True when the fields give the identity matrix (centre and scaleOrientation then don't matter).
bool isIdentity(const TransformFields& f);

}  // namespace hanim
