#include "hanim/humanoid.h"

#include <doctest/doctest.h>

#include <memory>

#include "tests/hanim/test_scene.h"

using namespace hanim;
using hanim::test::N;
using parser::FieldType;

namespace {
constexpr double kPi = 3.14159265358979323846;

parser::FieldDecl decl(std::string name, FieldType t, std::vector<double> numbers = {},
                       std::vector<std::string> strings = {}) {
  parser::FieldDecl d;
  d.access = parser::AccessType::InputOutput;
  d.type = t;
  d.name = std::move(name);
  d.hasValue = true;
  d.value.type = t;
  d.value.numbers = std::move(numbers);
  d.value.strings = std::move(strings);
  return d;
}
}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("an X3D humanoid builds a depth-first tree with segments and sites on their joints") {
    N site = N("HAnimSite", 9).str("name", "sellion_pt").vec("translation", 0, 1.6, 0.1);
    N skull = N("HAnimSegment").str("name", "skull").children({site});
    N skullbase = N("HAnimJoint").str("name", "skullbase").vec("center", 0, 1.6, 0);
    skullbase.children({skull});
    N vl5 = N("HAnimJoint").str("name", "vl5").children({skullbase});
    N hip = N("HAnimJoint").str("name", "l_hip");
    N root = N("HAnimJoint", 3).def("hanim_root").str("name", "humanoid_root");
    root.children({N("HAnimSegment").str("name", "sacrum"), hip, vl5});
    N h = N("HAnimHumanoid").str("name", "test").str("version", "2.0").kids("skeleton", {root});
    h.kids("joints", {root, hip, vl5, skullbase}).num("loa", FieldType::SFInt32, {1});
    auto r = buildHumanoids(test::sceneOf({h}));
    CHECK(r.diagnostics.empty());
    REQUIRE(r.value.size() == 1);
    const Humanoid& hu = r.value[0];
    CHECK(hu.name == "test");
    CHECK(hu.loa == 1);
    CHECK(hu.skeletalConfiguration == "BASIC");
    REQUIRE(hu.jointCount() == 4);
    CHECK(hu.parents == std::vector<int>{-1, 0, 0, 2});
    CHECK(hu.joints[3].name == "skullbase");
    CHECK(hu.joints[0].def == "hanim_root");
    CHECK(hu.joints[0].origin.loc.line == 3);
    CHECK(hu.joints[0].origin.node == root.node);
    CHECK(hu.jointList == std::vector<int>{0, 1, 2, 3});
    REQUIRE(hu.segments.size() == 2);
    CHECK(hu.segments[1].joint == 3);
    REQUIRE(hu.sites.size() == 1);
    CHECK(hu.sites[0].joint == 3);
    CHECK(hu.sites[0].segment == 1);
    CHECK(hu.sites[0].standardName == "sellion_pt");
    CHECK(hu.findJoint("vl5") == 2);
  }

  TEST_CASE("an empty joints field is filled from the tree with a warning") {
    N knee = N("HAnimJoint").str("name", "l_knee");
    N root = N("HAnimJoint").str("name", "humanoid_root").children({knee});
    N h = N("HAnimHumanoid", 2).kids("skeleton", {root});
    auto r = buildHumanoid(test::sceneOf({h}));
    CHECK(r.ok());
    const parser::Diagnostic* d = r.diagnostics.find("joints-field-filled");
    REQUIRE(d);
    CHECK(d->loc.line == 2);
    CHECK(r.value.jointList == std::vector<int>{0, 1});
  }

  TEST_CASE("a partial joints field keeps its order and appends the rest") {
    N knee = N("HAnimJoint").str("name", "l_knee");
    N hip = N("HAnimJoint").str("name", "l_hip").children({knee});
    N root = N("HAnimJoint").str("name", "humanoid_root").children({hip});
    N h = N("HAnimHumanoid").kids("skeleton", {root}).kids("joints", {knee, root});
    auto r = buildHumanoid(test::sceneOf({h}));
    CHECK(r.diagnostics.find("joints-field-filled"));
    CHECK(r.value.jointList == std::vector<int>{2, 0, 1});
  }

  TEST_CASE("a joint listed but outside the skeleton becomes an extra root") {
    N loose = N("HAnimJoint", 7).str("name", "l_elbow");
    N root = N("HAnimJoint").str("name", "humanoid_root");
    N h = N("HAnimHumanoid").kids("skeleton", {root}).kids("joints", {root, loose});
    auto r = buildHumanoid(test::sceneOf({h}));
    const parser::Diagnostic* d = r.diagnostics.find("joint-outside-skeleton");
    REQUIRE(d);
    CHECK(d->loc.line == 7);
    CHECK(r.value.parents == std::vector<int>{-1, -1});
  }

  TEST_CASE("duplicate names warn; a joint reached twice through USE is an error") {
    N k = N("HAnimJoint", 5).str("name", "l_knee");
    N other = N("HAnimJoint", 6).def("hanim_r_knee").str("name", "l_knee");  // BoxMan's bug
    N root = N("HAnimJoint").str("name", "humanoid_root").children({k, other, k});
    auto r = buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {root})}, "f.x3d"));
    const parser::Diagnostic* dup = r.diagnostics.find("duplicate-joint-name");
    REQUIRE(dup);
    CHECK(dup->loc.line == 6);
    const parser::Diagnostic* reused = r.diagnostics.find("joint-reused");
    REQUIRE(reused);
    CHECK(reused->severity == parser::Severity::Error);
    CHECK(reused->file == "f.x3d");
    CHECK(reused->loc.line == 5);
    CHECK(r.value.jointCount() == 3);
  }

  TEST_CASE("an H-Anim 1.1 PROTO humanoid uses humanoidBody and PROTO defaults") {
    auto joint = std::make_shared<parser::ProtoDecl>();
    joint->name = "Joint";
    joint->interface = {decl("name", FieldType::SFString, {}, {""}),
                        decl("center", FieldType::SFVec3f, {0, 0, 0}),
                        decl("rotation", FieldType::SFRotation, {0, 0, 1, 0}),
                        decl("jointType", FieldType::SFString, {}, {"rotate"}),  // OpenHRP
                        decl("jointAxis", FieldType::SFString, {}, {"X"})};
    auto humanoid = std::make_shared<parser::ProtoDecl>();
    humanoid->name = "Humanoid";
    // A `name` field, as every H-Anim PROTO has: named Humanoid without one is not H-Anim.
    humanoid->interface = {decl("name", FieldType::SFString, {}, {""}),
                           decl("version", FieldType::SFString, {}, {"1.1"}),
                           decl("translation", FieldType::SFVec3f, {0, 0, 0})};
    N j2 = N("Joint").def("RARM_ELBOW").vec("center", 0, 1.2, 0);
    j2.node->proto = joint.get();
    N j1 = N("Joint").def("hanim_HumanoidRoot").str("name", "HumanoidRoot");
    j1.str("jointType", "free").children({j2});
    j1.node->proto = joint.get();
    N h = N("Humanoid").kids("humanoidBody", {j1}).kids("joints", {j1, j2});
    h.vec("translation", 0, 0.5, 0);
    h.node->proto = humanoid.get();
    auto r = buildHumanoid(test::sceneOf({h}, "robot.wrl"));
    CHECK(r.ok());
    const Humanoid& hu = r.value;
    CHECK(hu.version == "1.1");  // the PROTO default
    CHECK(hu.transform.translation == Vec3(0, 0.5, 0));
    REQUIRE(hu.jointCount() == 2);
    CHECK(hu.joints[0].standardName == "humanoid_root");
    CHECK(hu.joints[1].name.empty());  // PROTO default ""
    CHECK(hu.joints[1].rest.center == Vec3(0, 1.2, 0));
    // Extra fields: the given jointType, and the PROTO default of jointAxis.
    REQUIRE(hu.joints[0].extraFields.size() == 2);
    CHECK(hu.joints[0].extraFields[0].name == "jointType");
    CHECK(hu.joints[0].extraFields[0].value.strings[0] == "free");
    CHECK(hu.joints[1].extraFields[0].value.strings[0] == "rotate");
    CHECK(hu.joints[1].extraFields[1].name == "jointAxis");
  }

  TEST_CASE("un-prefixed node names, DEF-derived standard names and joint fields") {
    N j = N("Joint").def("hanim_l_knee").vec("center", 0, 0.5, 0).rot("rotation", 1, 0, 0, kPi);
    j.num("llimit", FieldType::MFFloat, {-1, 0, 0}).num("ulimit", FieldType::MFFloat, {1, 0, 0});
    j.num("skinCoordIndex", FieldType::MFInt32, {0, 3})
        .num("skinCoordWeight", FieldType::MFFloat, {0.5, 1});
    j.kids("displacers",
           {N("Displacer").str("name", "bulge").num("weight", FieldType::SFFloat, {0.25})});
    auto r = buildHumanoid(test::sceneOf({N("Humanoid").kids("skeleton", {j})}));
    const Joint& joint = r.value.joints.at(0);
    CHECK(joint.standardName == "l_knee");
    CHECK(joint.rest.rotation.isApprox(Quat(0, 1, 0, 0)));
    CHECK(joint.llimit == std::vector<double>{-1, 0, 0});
    CHECK(joint.skinCoordIndex == std::vector<std::int32_t>{0, 3});
    CHECK(joint.stiffness == std::vector<double>{0, 0, 0});
    REQUIRE(r.value.displacers.size() == 1);
    CHECK(r.value.displacers[0].weight == 0.25);
    CHECK(joint.displacers == std::vector<int>{0});
  }

  TEST_CASE("enclosing Transforms give the humanoid's world matrix") {
    N h = N("HAnimHumanoid").kids("skeleton", {N("HAnimJoint").str("name", "humanoid_root")});
    N inner = N("Transform").rot("rotation", 0, 1, 0, kPi / 2).children({h});
    N outer = N("Group").children({N("Transform").vec("translation", 1, 2, 3).children({inner})});
    auto r = buildHumanoid(test::sceneOf({N("WorldInfo"), outer}));
    // T(1,2,3)·Ry(90) takes (1,0,0) to (1,2,3) + (0,0,−1).
    Vec3 p = r.value.enclosing * Vec3(1, 0, 0);
    CHECK(p.x() == doctest::Approx(1));
    CHECK(p.y() == doctest::Approx(2));
    CHECK(p.z() == doctest::Approx(2));
  }

  TEST_CASE("every humanoid of a scene is found; none gives a warning or an error") {
    auto two =
        buildHumanoids(test::sceneOf({N("HAnimHumanoid").str("name", "a"),
                                      N("Group").children({N("Humanoid").str("name", "b")})}));
    REQUIRE(two.value.size() == 2);
    CHECK(two.value[1].name == "b");
    auto none = buildHumanoids(test::sceneOf({N("Group")}));
    CHECK(none.value.empty());
    CHECK(none.diagnostics.find("no-humanoid")->severity == parser::Severity::Warning);
    CHECK_FALSE(buildHumanoid(test::sceneOf({})).ok());
  }

  TEST_CASE("segments and sites listed outside the skeleton are kept with no joint") {
    N seg = N("HAnimSegment").str("name", "l_thigh");
    N h = N("HAnimHumanoid").kids("segments", {seg}).kids("sites", {N("HAnimSite")});
    auto r = buildHumanoid(test::sceneOf({h}));
    REQUIRE(r.value.segments.size() == 1);
    CHECK(r.value.segments[0].joint == -1);
    CHECK(r.value.sites.size() == 1);
    CHECK(r.diagnostics.find("segment-outside-skeleton"));
  }

  TEST_CASE("sites in the viewpoints field are sites relative to the humanoid") {
    N h = N("HAnimHumanoid").kids("viewpoints", {N("HAnimSite").str("name", "front_view")});
    auto r = buildHumanoid(test::sceneOf({h}));
    CHECK(r.diagnostics.empty());
    REQUIRE(r.value.sites.size() == 1);
    CHECK(r.value.sites[0].viewpoint);
    CHECK(r.value.sites[0].joint == -1);
  }

  TEST_CASE("a root listed twice in the skeleton is a warning, not a reused joint") {
    N root = N("HAnimJoint").str("name", "humanoid_root");
    auto r = buildHumanoid(
        test::sceneOf({N("HAnimHumanoid").kids("skeleton", {root, root}).kids("joints", {root})}));
    CHECK(r.ok());
    CHECK(r.diagnostics.find("skeleton-repeated"));
    CHECK(r.value.jointCount() == 1);
  }

  TEST_CASE("hanimKind reads the type name with or without the HAnim prefix") {
    CHECK(hanimKind(*N("HAnimJoint").node) == HAnimKind::Joint);
    CHECK(hanimKind(*N("Segment").node) == HAnimKind::Segment);
    CHECK(hanimKind(*N("HAnimDisplacer").node) == HAnimKind::Displacer);
    CHECK(hanimKind(*N("Transform").node) == HAnimKind::None);
  }
}
