#include "hanim/transform.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace hanim;

namespace {
constexpr double kPi = 3.14159265358979323846;

void checkNear(const Vec3& a, const Vec3& b) {
  CHECK(a.x() == doctest::Approx(b.x()).epsilon(1e-12));
  CHECK(a.y() == doctest::Approx(b.y()).epsilon(1e-12));
  CHECK(a.z() == doctest::Approx(b.z()).epsilon(1e-12));
}

Eigen::Matrix4d translate(double x, double y, double z) {
  Eigen::Matrix4d m;
  m << 1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1;
  return m;
}
}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("SFRotation axis-angle becomes a unit quaternion; a zero axis is the identity") {
    Quat q = quaternionFromAxisAngle(0, 0, 2, kPi / 2);  // unnormalised axis
    CHECK(q.norm() == doctest::Approx(1.0));
    checkNear(q * Vec3(1, 0, 0), Vec3(0, 1, 0));
    CHECK(quaternionFromAxisAngle(0, 0, 0, 1.0).isApprox(Quat::Identity()));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(quaternionFromAxisAngle(nan, 0, 1, 1.0).isApprox(Quat::Identity()));
    Eigen::Vector4d aa = axisAngleFromQuaternion(quaternionFromAxisAngle(0, 3, 0, -0.5));
    CHECK(aa[1] == doctest::Approx(-1.0));  // (0 -1 0 0.5) is the same rotation, angle ≥ 0
    CHECK(aa[3] == doctest::Approx(0.5));
    CHECK(axisAngleFromQuaternion(Quat::Identity()) == Eigen::Vector4d(0, 0, 1, 0));
  }

  TEST_CASE("rotation about a centre: 90 degrees about Z around (1,0,0) moves (2,0,0) to (1,1,0)") {
    Affine m = x3dTransform(Vec3::Zero(), quaternionFromAxisAngle(0, 0, 1, kPi / 2), Vec3::Ones(),
                            Quat::Identity(), Vec3(1, 0, 0));
    checkNear(m * Vec3(2, 0, 0), Vec3(1, 1, 0));
    checkNear(m * Vec3(1, 0, 0), Vec3(1, 0, 0));  // the centre is fixed
  }

  TEST_CASE(
      "scaleOrientation turns the scale axes: scale x2 in a frame turned 90 degrees about Z") {
    Affine m = x3dTransform(Vec3::Zero(), Quat::Identity(), Vec3(2, 1, 1),
                            quaternionFromAxisAngle(0, 0, 1, kPi / 2), Vec3::Zero());
    // SR⁻¹ takes y to x, S doubles x, SR takes it back to y: the scaling acts along y.
    checkNear(m * Vec3(0, 1, 0), Vec3(0, 2, 0));
    checkNear(m * Vec3(1, 0, 0), Vec3(1, 0, 0));
    checkNear(m * Vec3(0, 0, 1), Vec3(0, 0, 1));
  }

  TEST_CASE("translation, centre, rotation and scale compose as T·C·R·S·C⁻¹") {
    Affine m = x3dTransform(Vec3(1, 2, 3), quaternionFromAxisAngle(1, 0, 0, kPi / 2), Vec3(1, 2, 1),
                            Quat::Identity(), Vec3(0, 1, 0));
    // By hand: linear = Rx(90)·diag(1,2,1) = [1 0 0; 0 0 -1; 0 2 0];
    // translation = t + c − M·c = (1,2,3) + (0,1,0) − (0,0,2) = (1,3,1).
    Eigen::Matrix4d expected;
    expected << 1, 0, 0, 1, 0, 0, -1, 3, 0, 2, 0, 1, 0, 0, 0, 1;
    CHECK(m.matrix().isApprox(expected, 1e-12));
    checkNear(m * Vec3(0, 2, 0), Vec3(1, 3, 5));
  }

  TEST_CASE("the full order T·C·R·SR·S·SR⁻¹·C⁻¹ matches hand-written factor matrices") {
    // Factors written out: R = 90° about Y, SR = 90° about X, S = diag(3, 2, 1).
    Eigen::Matrix4d R, SR, SRinv, S;
    R << 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1;
    SR << 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1;
    SRinv << 1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1;
    S << 3, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    Eigen::Matrix4d expected =
        translate(0.5, -1, 2) * translate(1, 2, 3) * R * SR * S * SRinv * translate(-1, -2, -3);
    Affine m =
        x3dTransform(Vec3(0.5, -1, 2), quaternionFromAxisAngle(0, 1, 0, kPi / 2), Vec3(3, 2, 1),
                     quaternionFromAxisAngle(1, 0, 0, kPi / 2), Vec3(1, 2, 3));
    CHECK(m.matrix().isApprox(expected, 1e-12));
    // One point through the hand product, entry by entry: p = (1,2,4) − c = (0,0,1);
    // SR⁻¹ → (0,1,0); S → (0,2,0); SR → (0,0,2); R → (2,0,0); + c + t → (3.5,1,5).
    checkNear(m * Vec3(1, 2, 4), Vec3(3.5, 1, 5));
  }

  TEST_CASE("default fields give the identity") {
    TransformFields f;
    CHECK(isIdentity(f));
    CHECK(x3dTransform(f).matrix().isIdentity());
    f.center = Vec3(1, 2, 3);  // a centre alone changes nothing
    CHECK(isIdentity(f));
    CHECK(x3dTransform(f).matrix().isIdentity());
    f.scale = Vec3(1, 1, 2);
    CHECK_FALSE(isIdentity(f));
  }
}
