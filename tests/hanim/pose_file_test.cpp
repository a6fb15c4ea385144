#include "hanim/pose_file.h"

#include <doctest/doctest.h>

#include "tests/hanim/test_scene.h"

using namespace hanim;
using hanim::test::N;

namespace {
Humanoid arm() {
  N wrist = N("HAnimJoint").str("name", "POIGNET_D.").vec("center", 0, 0.9, 0);
  N twist = N("HAnimJoint").str("name", "CUISSE_G.");
  N elbow =
      N("HAnimJoint").str("name", "r_elbow").vec("center", 0, 1.2, 0).children({wrist, twist});
  return buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {elbow})})).value;
}
}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("a pose file names joints by written, standard, 1.1 and course names") {
    Humanoid h = arm();
    CHECK(resolveJointName(h, "r_elbow") == 0);
    CHECK(resolveJointName(h, "COUDE D.") == 0);       // course name of r_elbow
    CHECK(resolveJointName(h, "r_radiocarpal") == 1);  // standard name of POIGNET_D.
    CHECK(resolveJointName(h, "r_wrist") == 1);        // 1.1 name
    CHECK(resolveJointName(h, "POIGNET D") == 1);
    CHECK(resolveJointName(h, "cuisse g") == 2);  // no standard joint: folded course name
    CHECK(resolveJointName(h, "l_elbow") == -1);
  }

  TEST_CASE("a pose file replaces rotations and translations of the named joints") {
    Humanoid h = arm();
    auto f = parsePoseFile(R"({"rotations": {"r_wrist": [0, 0, 2, 0.5]},
                               "translations": {"r_elbow": [1, 2, 3]}})",
                           "p.json");
    REQUIRE(f.ok());
    Pose p = restPose(h);
    parser::Diagnostics d;
    REQUIRE(applyPoseFile(h, f.value, p, d));
    CHECK(p.rotation[1].isApprox(Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()))));
    CHECK(p.translation[0] == Vec3(1, 2, 3));
    CHECK(p.rotation[0].isApprox(Quat::Identity()));
  }

  TEST_CASE("pose file errors carry the line and column") {
    auto bad = parsePoseFile("{\n \"rotations\": {\"x\": [1, 2, 3]}\n}", "p.json");
    const parser::Diagnostic* e = bad.diagnostics.find("pose-format");
    REQUIRE(e != nullptr);
    CHECK(e->loc.line == 2);
    CHECK(e->loc.column == 16);
    auto syntax = parsePoseFile("{\n  \"rotations\": {\n    \"a\": [1,]\n}", "p.json");
    const parser::Diagnostic* s = syntax.diagnostics.find("pose-json");
    REQUIRE(s != nullptr);
    CHECK(s->loc.line == 3);
    Humanoid h = arm();
    auto unknown = parsePoseFile("{\"rotations\": {\"nope\": [1, 0, 0, 1]}}", "p.json");
    Pose p = restPose(h);
    parser::Diagnostics d;
    CHECK_FALSE(applyPoseFile(h, unknown.value, p, d));
    REQUIRE(d.find("pose-unknown-joint") != nullptr);
    CHECK(d.find("pose-unknown-joint")->loc.column == 16);
    CHECK(d.find("pose-unknown-joint")->message.find("nope") != std::string::npos);
  }
}
