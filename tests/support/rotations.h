// Elementary rotation matrices written out by hand (not through Eigen's AngleAxis), so that
// tests of rotation code compare against an independent construction. Angles in degrees.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace hanim::test {

inline double rad(double d) { return d * std::numbers::pi / 180; }
inline Eigen::Matrix3d rx(double d) {
  const double c = std::cos(rad(d)), s = std::sin(rad(d));
  return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished();
}
inline Eigen::Matrix3d ry(double d) {
  const double c = std::cos(rad(d)), s = std::sin(rad(d));
  return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
}
inline Eigen::Matrix3d rz(double d) {
  const double c = std::cos(rad(d)), s = std::sin(rad(d));
  return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
}

}  // namespace hanim::test
