#include "hanim/forward_kinematics.h"

#include <doctest/doctest.h>

#include "hanim/humanoid.h"
#include "tests/hanim/test_scene.h"

using namespace hanim;
using hanim::test::N;

namespace {
constexpr double kPi = 3.14159265358979323846;

void checkNear(const Vec3& a, const Vec3& b) {
  CHECK(a.x() == doctest::Approx(b.x()).epsilon(1e-12));
  CHECK(a.y() == doctest::Approx(b.y()).epsilon(1e-12));
  CHECK(a.z() == doctest::Approx(b.z()).epsilon(1e-12));
}

// shoulder (0,1.5,0) → elbow (0,1.2,0) → [Transform translation 0.1 0 0] → wrist (0,0.9,0),
// a site at (0,0.8,0) under the wrist; humanoid translated by (1,0,0), inside a Transform
// translated by (0,0,5).
Humanoid arm(bool withOffset) {
  N wrist = N("HAnimJoint").str("name", "l_radiocarpal").vec("center", 0, 0.9, 0);
  wrist.children({N("HAnimSite").str("name", "l_dactylion_tip").vec("translation", 0, 0.8, 0)});
  N elbow = N("HAnimJoint").str("name", "l_elbow").vec("center", 0, 1.2, 0);
  if (withOffset)
    elbow.children({N("Transform").vec("translation", 0.1, 0, 0).children({wrist})});
  else
    elbow.children({wrist});
  N shoulder = N("HAnimJoint").str("name", "l_shoulder").vec("center", 0, 1.5, 0);
  shoulder.children({elbow});
  N humanoid = N("HAnimHumanoid").vec("translation", 1, 0, 0).kids("skeleton", {shoulder});
  auto r = buildHumanoid(
      test::sceneOf({N("Transform").vec("translation", 0, 0, 5).children({humanoid})}));
  REQUIRE(r.value.jointCount() == 3);
  return r.value;
}
}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("the rest pose of an unrotated chain puts every joint at its centre") {
    Humanoid h = arm(false);
    Globals g;
    REQUIRE(computeGlobals(h, restPose(h), g));
    checkNear(g.centers[0], Vec3(0, 1.5, 0));
    checkNear(g.centers[2], Vec3(0, 0.9, 0));
    checkNear(g.worldCenters[2], Vec3(1, 0.9, 5));  // + humanoid and enclosing translations
    checkNear(g.sites[0], Vec3(0, 0.8, 0));
    CHECK(g.joints[1].matrix().isIdentity());
  }

  TEST_CASE("rotating the elbow 90 degrees about X swings the wrist about the elbow centre") {
    Humanoid h = arm(false);
    Pose pose = restPose(h);
    pose.rotation[1] = quaternionFromAxisAngle(1, 0, 0, kPi / 2);
    Globals g;
    REQUIRE(computeGlobals(h, pose, g));
    // By hand: wrist − elbow = (0,−0.3,0); Rx(90) maps (0,y,z) to (0,−z,y) = (0,0,−0.3).
    checkNear(g.centers[2], Vec3(0, 1.2, -0.3));
    checkNear(g.worldCenters[2], Vec3(1, 1.2, 4.7));
    // The site (0,−0.4,0) from the elbow goes to (0,0,−0.4).
    checkNear(g.sites[0], Vec3(0, 1.2, -0.4));
    checkNear(g.centers[1], Vec3(0, 1.2, 0));  // the elbow itself does not move
  }

  TEST_CASE("a plain Transform between joints is part of the chain") {
    Humanoid h = arm(true);
    CHECK(h.hasOffset[2] == 1);
    Pose pose = restPose(h);
    Globals g;
    REQUIRE(computeGlobals(h, pose, g));
    checkNear(g.centers[2], Vec3(0.1, 0.9, 0));
    pose.rotation[1] = quaternionFromAxisAngle(1, 0, 0, kPi / 2);
    REQUIRE(computeGlobals(h, pose, g));
    // (0.1,0.9,0) − elbow = (0.1,−0.3,0) → Rx(90) → (0.1,0,−0.3) → + elbow.
    checkNear(g.centers[2], Vec3(0.1, 1.2, -0.3));
  }

  TEST_CASE("the humanoid's own rotation applies in world space only") {
    Humanoid h = arm(false);
    Pose pose = restPose(h);
    pose.humanoid.rotation = quaternionFromAxisAngle(0, 0, 1, kPi / 2);
    Globals g;
    REQUIRE(computeGlobals(h, pose, g));
    checkNear(g.centers[2], Vec3(0, 0.9, 0));
    // World: T(0,0,5)·T(1,0,0)·Rz(90) (0,0.9,0) = (1,0,5) + (−0.9,0,0).
    checkNear(g.worldCenters[2], Vec3(0.1, 0, 5));
  }

  TEST_CASE("a root translation and a scaled parent move the children") {
    Humanoid h = arm(false);
    Pose pose = restPose(h);
    pose.translation[0] = Vec3(0, 0.1, 0);
    pose.scale[0] = Vec3(1, 2, 1);  // stretches y about the shoulder centre
    Globals g;
    REQUIRE(computeGlobals(h, pose, g));
    // Elbow: (0,1.2,0) − (0,1.5,0) = (0,−0.3,0) → ×2 in y → (0,−0.6,0) → + centre + t.
    checkNear(g.centers[1], Vec3(0, 1.0, 0));
    checkNear(g.centers[2], Vec3(0, 0.4, 0));
  }

  TEST_CASE("mismatched buffers are refused") {
    Humanoid h = arm(false);
    Pose pose = restPose(h);
    std::vector<Affine> out(2);
    CHECK_FALSE(computeJointMatrices(h, pose, out));
    pose.rotation.pop_back();
    Globals g;
    CHECK_FALSE(computeGlobals(h, pose, g));
  }
}
