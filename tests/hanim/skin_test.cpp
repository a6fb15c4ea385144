#include "hanim/skin.h"

#include <doctest/doctest.h>

#include <cmath>

#include "hanim/forward_kinematics.h"
#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "parser/read.h"
#include "tests/hanim/test_scene.h"
#include "tests/support/paths.h"

using namespace hanim;
using hanim::test::FieldType;
using hanim::test::N;

namespace {
constexpr double kPi = 3.14159265358979323846;

void checkNear(const Vec3& a, const Vec3& b, double eps = 1e-12) {
  INFO("got (" << a.x() << ", " << a.y() << ", " << a.z() << "), expected (" << b.x() << ", "
               << b.y() << ", " << b.z() << ")");
  CHECK(std::abs(a.x() - b.x()) <= eps);
  CHECK(std::abs(a.y() - b.y()) <= eps);
  CHECK(std::abs(a.z() - b.z()) <= eps);
}

// Two joints: the root at the origin and a child `l_elbow` centred at (1,0,0). Four skin
// vertices: v0 (2,0,0), v1 (1.5,0,0), v2 (2,1,0), v3 (0,0,1).
struct TwoJoint {
  N root = N("HAnimJoint", 10).str("name", "humanoid_root");
  N child = N("HAnimJoint", 20).str("name", "l_elbow").vec("center", 1, 0, 0);
  N humanoid = N("HAnimHumanoid", 5);
  Humanoid build() {
    root.children({child});
    N coord =
        N("Coordinate").num("point", FieldType::MFVec3f, {2, 0, 0, 1.5, 0, 0, 2, 1, 0, 0, 0, 1});
    humanoid.kids("skeleton", {root}).kids("joints", {root, child}).kids("skinCoord", {coord});
    auto r = buildHumanoid(test::sceneOf({humanoid}));
    REQUIRE(r.value.jointCount() == 2);
    return r.value;
  }
};

N& weights(N& joint, std::initializer_list<double> idx, std::initializer_list<double> w) {
  joint.num("skinCoordIndex", FieldType::MFInt32, idx);
  if (w.size() > 0) joint.num("skinCoordWeight", FieldType::MFFloat, w);
  return joint;
}

struct Posed {
  std::vector<Vec3> points, normals;
};

// Skins `rest` (and `normals`) with the child rotated by `angle` about Z.
Posed skin(const Humanoid& h, const SkinBinding& b, double angle, std::vector<Vec3> normals = {}) {
  Pose pose = restPose(h);
  pose.rotation[1] = quaternionFromAxisAngle(0, 0, 1, angle);
  std::vector<Affine> g(2);
  REQUIRE(computeJointMatrices(h, pose, g));
  SkinMatrices m;
  REQUIRE(computeSkinMatrices(b, g, m));
  std::vector<Vec3> rest = skinCoordPoints(h);
  Posed out;
  out.points.resize(rest.size());
  REQUIRE(skinPoints(b, m, rest, out.points));
  if (!normals.empty()) {
    out.normals.resize(normals.size());
    REQUIRE(skinNormals(b, m, normals, out.normals));
  }
  return out;
}
}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("rotating the child 90 degrees about Z moves weighted vertices as computed by hand") {
    TwoJoint t;
    // v0: child 1. v1: root 0.5, child 0.5. v2: root 0.2, child 0.4 (sum 0.6). v3: none.
    weights(t.root, {1, 2}, {0.5, 0.2});
    weights(t.child, {0, 1, 2}, {1, 0.5, 0.4});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    CHECK(b.diagnostics.empty());
    CHECK(b.value.influenceCount() == 5);
    Posed p = skin(h, b.value, kPi / 2);
    // K_child = T(c)·Rz(90)·T(−c), c = (1,0,0); Rz(90) maps (x,y,z) to (−y,x,z).
    checkNear(p.points[0], Vec3(1, 1, 0));  // c + Rz(1,0,0)
    // 0.5·(1.5,0,0) + 0.5·(c + Rz(0.5,0,0)) = 0.5·(1.5,0,0) + 0.5·(1,0.5,0)
    checkNear(p.points[1], Vec3(1.25, 0.25, 0));
    // p·(1−0.6) + 0.2·p + 0.4·(c + Rz(1,1,0)) = 0.6·(2,1,0) + 0.4·(0,1,0)
    checkNear(p.points[2], Vec3(1.2, 1.0, 0));
    checkNear(p.points[3], Vec3(0, 0, 1));  // no influence: stays
  }

  TEST_CASE("binding matrices apply T, then R, then S in that order before the joint matrix") {
    TwoJoint t;
    weights(t.child, {0}, {1});
    // Joint 1 (the child): translation (0,0,1), rotation Z 90, scale (2,1,1); joint 0 none.
    t.humanoid.num("jointBindingPositions", FieldType::MFVec3f, {0, 0, 0, 0, 0, 1})
        .num("jointBindingRotations", FieldType::MFRotation, {0, 0, 1, 0, 0, 0, 1, kPi / 2})
        .num("jointBindingScales", FieldType::MFVec3f, {1, 1, 1, 2, 1, 1});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    CHECK(b.diagnostics.empty());
    // Rest pose: B·(2,0,0): S → (4,0,0), R → (0,4,0), T → (0,4,1).
    checkNear(skin(h, b.value, 0).points[0], Vec3(0, 4, 1));
    // Posed: then c + Rz((0,4,1) − c) = (1,0,0) + Rz(−1,4,1) = (1,0,0) + (−4,−1,1).
    checkNear(skin(h, b.value, kPi / 2).points[0], Vec3(-3, -1, 1));
  }

  TEST_CASE("a single jointBinding value applies to every joint (the standard, not X_ITE 15)") {
    TwoJoint t;
    weights(t.root, {3}, {1});
    weights(t.child, {0}, {1});
    t.humanoid.num("jointBindingScales", FieldType::MFVec3f, {2, 2, 2});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    CHECK(b.diagnostics.empty());
    Posed p = skin(h, b.value, 0);
    checkNear(p.points[3], Vec3(0, 0, 2));  // root: scaled
    checkNear(p.points[0], Vec3(4, 0, 0));  // child too (X_ITE 15 would leave (2,0,0))
  }

  TEST_CASE("two of three binding values leave the third joint identity and warn") {
    N a = N("HAnimJoint", 10).str("name", "humanoid_root");
    N c = N("HAnimJoint", 20).str("name", "sacroiliac");
    N d = N("HAnimJoint", 30).str("name", "l_hip");
    a.children({c, d});
    N humanoid = N("HAnimHumanoid", 5).kids("skeleton", {a}).kids("joints", {a, c, d});
    humanoid.num("jointBindingPositions", FieldType::MFVec3f, {1, 0, 0, 0, 1, 0});
    Humanoid h = buildHumanoid(test::sceneOf({humanoid})).value;
    auto b = bindSkin(h, 0);
    const parser::Diagnostic* w = b.diagnostics.find("skin-binding-count");
    REQUIRE(w != nullptr);
    CHECK(w->loc.line == 5);
    checkNear(b.value.bindings[1].translation(), Vec3(0, 1, 0));
    CHECK(b.value.bindings[2].matrix().isIdentity(0));
  }

  TEST_CASE("normals use the inverse transpose and are not renormalised") {
    TwoJoint t;
    weights(t.root, {1}, {0.5});
    weights(t.child, {0, 1}, {1, 0.5});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    Posed p = skin(h, b.value, kPi / 2, {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}});
    checkNear(p.normals[0], Vec3(0, 1, 0));      // Rz(90)·(1,0,0)
    checkNear(p.normals[1], Vec3(0.5, 0.5, 0));  // half and half, length 0.707
    checkNear(p.normals[3], Vec3(0, 1, 0));      // no influence
  }

  TEST_CASE("a non-uniform binding scale bends normals by its inverse") {
    TwoJoint t;
    weights(t.child, {0}, {1});
    t.humanoid.num("jointBindingScales", FieldType::MFVec3f, {1, 1, 1, 2, 1, 1});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    // A plane with normal (1,1,0) has tangent (1,−1,0); S maps that to (2,−1,0), so the
    // normal must become ⊥ (2,−1,0): S⁻ᵀ·(1,1,0) = (0.5,1,0).
    Posed p = skin(h, b.value, 0, {{1, 1, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
    checkNear(p.normals[0], Vec3(0.5, 1, 0));
    CHECK(p.normals[0].dot(Vec3(2, -1, 0)) == doctest::Approx(0));
  }

  TEST_CASE("a joint displacer adds its weighted offset rotated by the joint") {
    TwoJoint t;
    weights(t.child, {0}, {1});
    N disp = N("HAnimDisplacer", 25)
                 .str("name", "bulge")
                 .num("coordIndex", FieldType::MFInt32, {0, 9})
                 .num("displacements", FieldType::MFVec3f, {0, 0.2, 0, 1, 1, 1})
                 .num("weight", FieldType::SFFloat, {0.5});
    t.child.kids("displacers", {disp});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    const parser::Diagnostic* w = b.diagnostics.find("displacer-index-out-of-range");
    REQUIRE(w != nullptr);
    CHECK(w->loc.line == 25);
    // At rest: (2,0,0) + 0.5·(0,0.2,0).
    checkNear(skin(h, b.value, 0).points[0], Vec3(2, 0.1, 0));
    // Rotated: (1,1,0) + 0.5·Rz(0,0.2,0) = (1,1,0) + (−0.1,0,0).
    checkNear(skin(h, b.value, kPi / 2).points[0], Vec3(0.9, 1, 0));
  }

  TEST_CASE("a segment displacer moves the segment's own coord in its local space") {
    N coord = N("Coordinate").num("point", FieldType::MFVec3f, {0, 0, 0, 1, 0, 0});
    N disp = N("HAnimDisplacer")
                 .str("name", "d")
                 .num("coordIndex", FieldType::MFInt32, {1, 5})
                 .num("displacements", FieldType::MFVec3f, {0, 0.1, 0, 9, 9, 9})
                 .num("weight", FieldType::SFFloat, {2});
    N seg = N("HAnimSegment")
                .str("name", "l_forearm")
                .kids("coord", {coord})
                .kids("displacers", {disp});
    N joint = N("HAnimJoint").str("name", "l_elbow").vec("center", 1, 0, 0).children({seg});
    Humanoid h = buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {joint})})).value;
    REQUIRE(h.segments.size() == 1);
    std::vector<Vec3> rest = segmentCoordPoints(h, 0);
    REQUIRE(rest.size() == 2);
    std::vector<Vec3> out(2);
    REQUIRE(displaceSegmentPoints(h, 0, rest, out));
    checkNear(out[0], Vec3(0, 0, 0));
    checkNear(out[1], Vec3(1, 0.2, 0));  // + 2·(0,0.1,0), whatever the joint's rotation
    // Segment displacers are not skin displacers.
    CHECK(bindSkin(h, 2).value.displacements.empty());
  }

  TEST_CASE("missing weights repeat the last weight, or are 1 when none is given, never NaN") {
    TwoJoint t;
    weights(t.root, {3}, {});
    weights(t.child, {0, 1, 2}, {0.5});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    int missing = 0;
    for (const auto& d : b.diagnostics.all())
      if (d.code == "skin-weight-missing") {
        ++missing;
        CHECK(d.severity == parser::Severity::Warning);
        CHECK((d.loc.line == 10 || d.loc.line == 20));
      }
    CHECK(missing == 2);
    Posed p = skin(h, b.value, kPi / 2);
    // v1: 0.5·(1.5,0,0) + 0.5·(1,0.5,0); v3: the root with weight 1 and K = I.
    checkNear(p.points[1], Vec3(1.25, 0.25, 0));
    checkNear(p.points[3], Vec3(0, 0, 1));
    // v0: 0.5·(2,0,0) + 0.5·(1,1,0).
    checkNear(p.points[0], Vec3(1.5, 0.5, 0));
    for (const Vec3& v : p.points) CHECK(v.allFinite());
  }

  TEST_CASE("skin indices out of range are skipped and reported at the joint") {
    TwoJoint t;
    weights(t.child, {0, 4, -1}, {1, 1, 1});
    Humanoid h = t.build();
    auto b = bindSkin(h);
    const parser::Diagnostic* w = b.diagnostics.find("skin-index-out-of-range");
    REQUIRE(w != nullptr);
    CHECK(w->loc.line == 20);
    CHECK(b.value.influenceCount() == 1);
    checkNear(skin(h, b.value, kPi / 2).points[0], Vec3(1, 1, 0));
  }

  TEST_CASE("weights without a skinCoord are an error") {
    N j = N("HAnimJoint", 3).str("name", "humanoid_root");
    weights(j, {0}, {0});
    Humanoid h = buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {j})})).value;
    auto b = bindSkin(h);
    const parser::Diagnostic* e = b.diagnostics.find("skin-without-coord");
    REQUIRE(e != nullptr);
    CHECK(e->severity == parser::Severity::Error);
    CHECK(e->loc.line == 3);
    CHECK(b.value.vertexCount == 0);
  }

  TEST_CASE("mismatched sizes are refused without touching the output") {
    TwoJoint t;
    Humanoid h = t.build();
    auto b = bindSkin(h);
    SkinMatrices m;
    std::vector<Affine> g(1);
    CHECK_FALSE(computeSkinMatrices(b.value, g, m));
    g.resize(2, Affine::Identity());
    REQUIRE(computeSkinMatrices(b.value, g, m));
    std::vector<Vec3> rest(3), out(3, Vec3(7, 7, 7));
    CHECK_FALSE(skinPoints(b.value, m, rest, out));
    CHECK(out[0] == Vec3(7, 7, 7));
  }
}
