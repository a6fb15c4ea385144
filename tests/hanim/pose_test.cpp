#include "hanim/pose.h"

#include <doctest/doctest.h>

#include "tests/hanim/test_scene.h"

using namespace hanim;
using hanim::test::N;

TEST_SUITE("hanim") {
  TEST_CASE("the rest pose copies each joint's authored fields and the humanoid transform") {
    N knee = N("HAnimJoint").str("name", "l_knee").vec("translation", 0, 0.1, 0);
    knee.vec("scale", 1, 2, 1).rot("rotation", 0, 0, 1, 0.5);
    N root = N("HAnimJoint").str("name", "humanoid_root").children({knee});
    N h = N("HAnimHumanoid").kids("skeleton", {root}).vec("translation", 3, 0, 0);
    Humanoid hu = buildHumanoid(test::sceneOf({h})).value;
    Pose p = restPose(hu);
    REQUIRE(p.jointCount() == 2);
    CHECK(p.translation[1] == Vec3(0, 0.1, 0));
    CHECK(p.scale[1] == Vec3(1, 2, 1));
    CHECK(p.rotation[1].isApprox(quaternionFromAxisAngle(0, 0, 1, 0.5)));
    CHECK(p.rotation[0].isApprox(Quat::Identity()));
    CHECK(p.humanoid.translation == Vec3(3, 0, 0));
    Pose z = identityPose(hu);
    CHECK(z.scale[1] == Vec3::Ones());
    CHECK(z.translation[1] == Vec3::Zero());
  }
}
