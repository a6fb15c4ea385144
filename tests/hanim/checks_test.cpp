#include "hanim/checks.h"

#include <doctest/doctest.h>

#include <map>

#include "hanim/humanoid.h"
#include "hanim/standard_names.h"
#include "tests/hanim/test_scene.h"

using namespace hanim;
using hanim::test::FieldType;
using hanim::test::N;
using parser::Severity;

namespace {

// The 18 LOA 1 joints with their standard parents (from the standard's LOA 1 table), each joint
// on its own line (line = 100 + table index) so that locations can be checked.
struct Loa1 {
  std::map<std::string, N> joints;
  std::vector<std::string> order;
  Loa1() {
    for (int s : jointsOfLoa(1)) {
      const std::string name(standardJoints()[s].name);
      joints.emplace(name, N("HAnimJoint", 100 + static_cast<unsigned>(s)).str("name", name));
      order.push_back(name);
    }
  }
  N& operator[](const std::string& n) { return joints.at(n); }
  // Links every joint to its standard parent, except those in `custom` (already placed).
  Humanoid build(N humanoid = N("HAnimHumanoid", 1), std::vector<std::string> skip = {},
                 std::map<std::string, std::string> parentOverride = {},
                 parser::Scene* sceneOut = nullptr, std::vector<parser::NodePtr> extraRoots = {}) {
    std::map<std::string, std::vector<parser::NodePtr>> kids;
    for (const std::string& name : order) {
      if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
      std::string parent;
      if (auto it = parentOverride.find(name); it != parentOverride.end())
        parent = it->second;
      else if (int p = standardParent(standardJointIndex(name), 1); p >= 0)
        parent = std::string(standardJoints()[p].name);
      if (!parent.empty()) kids[parent].push_back(joints.at(name));
    }
    for (auto& [name, list] : kids) joints.at(name).children(list);
    humanoid.kids("skeleton", {joints.at("humanoid_root")});
    std::vector<parser::NodePtr> roots = {humanoid};
    for (auto& r : extraRoots) roots.push_back(r);
    parser::Scene scene = test::sceneOf(roots);
    auto r = buildHumanoid(scene);
    if (sceneOut) *sceneOut = scene;
    return r.value;
  }
};

N humanoidWithLoa(int loa) {
  return N("HAnimHumanoid", 1).num("loa", FieldType::SFInt32, {static_cast<double>(loa)});
}

}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("a complete LOA 1 skeleton with standard parents is LOA 1 and has no errors") {
    Loa1 s;
    HumanoidReport r = checkHumanoid(s.build(humanoidWithLoa(1)));
    CHECK(r.declaredLoa == 1);
    CHECK(r.actualLoa == 1);
    CHECK(r.joints == 18);
    CHECK(r.standardJoints == 18);
    CHECK(r.count(Severity::Error) == 0);
    CHECK(r.find("loa-above-content") == nullptr);
    CHECK(r.find("wrong-parent") == nullptr);
  }

  TEST_CASE("a missing joint lowers the actual LOA and is listed against the declared one") {
    Loa1 s;
    HumanoidReport r = checkHumanoid(s.build(humanoidWithLoa(1), {"r_radiocarpal"}));
    CHECK(r.actualLoa == 0);
    CHECK(r.find("loa-above-content") != nullptr);
    const Finding* f = r.find("missing-joint", "r_radiocarpal");
    REQUIRE(f != nullptr);
    CHECK(f->severity == Severity::Warning);
    CHECK(r.find("missing-joint", "l_radiocarpal") == nullptr);
  }

  TEST_CASE("a declared LOA below the content is reported") {
    Loa1 s;
    HumanoidReport r = checkHumanoid(s.build(humanoidWithLoa(0)));
    CHECK(r.find("loa-below-content") != nullptr);
    CHECK(r.find("loa-not-declared") == nullptr);
  }

  TEST_CASE("hips hanging off humanoid_root are a wrong parent (standard parent sacroiliac)") {
    Loa1 s;
    HumanoidReport r = checkHumanoid(
        s.build(humanoidWithLoa(1), {}, {{"l_hip", "humanoid_root"}, {"r_hip", "humanoid_root"}}));
    const Finding* f = r.find("wrong-parent", "l_hip");
    REQUIRE(f != nullptr);
    CHECK(f->message.find("sacroiliac") != std::string::npos);
    CHECK(f->loc.line == 100 + static_cast<unsigned>(standardJointIndex("l_hip")));
    CHECK(r.find("wrong-parent", "r_hip") != nullptr);
    CHECK(r.find("wrong-parent", "l_knee") == nullptr);
    CHECK(r.actualLoa == 0);
  }

  TEST_CASE("an absent standard joint is skipped when judging parents") {
    // Without sacroiliac the hips hang from the root: missing, but not a wrong parent.
    Loa1 s;
    HumanoidReport r =
        checkHumanoid(s.build(humanoidWithLoa(1), {"sacroiliac"},
                              {{"l_hip", "humanoid_root"}, {"r_hip", "humanoid_root"}}));
    CHECK(r.find("wrong-parent") == nullptr);
    CHECK(r.find("missing-joint", "sacroiliac") != nullptr);
  }

  TEST_CASE("two joints with one name are an error at the second") {
    Loa1 s;
    s["r_knee"].node->fields[0].value.strings[0] = "l_knee";
    HumanoidReport r = checkHumanoid(s.build());
    const Finding* f = r.find("duplicate-joint-name", "l_knee");
    REQUIRE(f != nullptr);
    CHECK(f->severity == Severity::Error);
    CHECK(f->loc.line == 100 + static_cast<unsigned>(standardJointIndex("r_knee")));
  }

  TEST_CASE("names are classified: unnamed, non-standard, variant, case, prefix, course") {
    N root = N("HAnimJoint", 2).str("name", "humanoid_root");
    N unnamed = N("HAnimJoint", 3).def("hanim_");
    N foo = N("HAnimJoint", 4).str("name", "l_metatarsal_2");
    N variant = N("HAnimJoint", 5).str("name", "l_calcaneocuboid");
    N cased = N("HAnimJoint", 6).str("name", "L_HIP");
    N prefixed = N("HAnimJoint", 7).str("name", "hanim_l_knee");
    N course = N("HAnimJoint", 8).str("name", "POIGNET G.");
    root.children({unnamed, foo, variant, cased, prefixed, course});
    Humanoid h = buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {root})})).value;
    HumanoidReport r = checkHumanoid(h);
    const Finding* f = r.find("unnamed-joint");
    REQUIRE(f != nullptr);
    CHECK(f->loc.line == 3);
    REQUIRE(r.find("non-standard-joint", "l_metatarsal_2") != nullptr);
    CHECK(r.find("non-standard-joint", "l_metatarsal_2")->loc.line == 4);
    CHECK(r.find("joint-name-variant", "l_calcaneocuboid") != nullptr);
    CHECK(r.find("joint-name-case", "L_HIP") != nullptr);
    CHECK(r.find("joint-name-prefixed", "hanim_l_knee") != nullptr);
    REQUIRE(r.find("course-joint-name", "POIGNET G.") != nullptr);
    CHECK(r.find("course-joint-name", "POIGNET G.")->severity == Severity::Note);
    CHECK(r.find("non-standard-joint", "humanoid_root") == nullptr);
    CHECK(r.nonStandardJoints == 2);  // the unnamed one and l_metatarsal_2
  }

  TEST_CASE("names are checked against the declared version") {
    N a = N("HAnimJoint", 2).str("name", "humanoid_root");
    a.children({N("HAnimJoint", 3).str("name", "l_wrist")});
    Humanoid v2 =
        buildHumanoid(
            test::sceneOf({N("HAnimHumanoid").str("version", "2.0").kids("skeleton", {a})}))
            .value;
    HumanoidReport r2 = checkHumanoid(v2);
    CHECK(r2.find("legacy-joint-name", "l_wrist") != nullptr);
    CHECK(r2.find("version-2-joint-name") == nullptr);
    Humanoid v1 =
        buildHumanoid(
            test::sceneOf({N("HAnimHumanoid").str("version", "1.1").kids("skeleton", {a})}))
            .value;
    HumanoidReport r1 = checkHumanoid(v1);
    CHECK(r1.find("version-2-joint-name", "humanoid_root") != nullptr);  // 1.1: HumanoidRoot
    CHECK(r1.find("legacy-joint-name") == nullptr);
    Humanoid bad =
        buildHumanoid(
            test::sceneOf({N("HAnimHumanoid").str("version", "3.7").kids("skeleton", {a})}))
            .value;
    CHECK(checkHumanoid(bad).find("unknown-version") != nullptr);
  }

  TEST_CASE("the H-Anim 1.1 LOA 1 set counts as LOA 1") {
    // vc4 under vl1 as in JointCenters1_1_LOA1; `broken` moves it under the left shoulder.
    auto make = [](bool broken) {
      std::map<std::string, N> j;
      const char* names[] = {"HumanoidRoot", "sacroiliac", "l_hip",      "l_knee",  "l_ankle",
                             "r_hip",        "r_knee",     "r_ankle",    "vl1",     "l_shoulder",
                             "l_elbow",      "l_wrist",    "r_shoulder", "r_elbow", "r_wrist",
                             "vc4",          "skullbase"};
      for (const char* n : names) j.emplace(n, N("HAnimJoint").str("name", n));
      j.at("l_knee").children({j.at("l_ankle")});
      j.at("l_hip").children({j.at("l_knee")});
      j.at("r_knee").children({j.at("r_ankle")});
      j.at("r_hip").children({j.at("r_knee")});
      j.at("sacroiliac").children({j.at("l_hip"), j.at("r_hip")});
      j.at("l_elbow").children({j.at("l_wrist")});
      j.at("r_elbow").children({j.at("r_wrist")});
      j.at("r_shoulder").children({j.at("r_elbow")});
      j.at("vc4").children({j.at("skullbase")});
      if (broken) {
        j.at("l_shoulder").children({j.at("l_elbow"), j.at("vc4")});
        j.at("vl1").children({j.at("l_shoulder"), j.at("r_shoulder")});
      } else {
        j.at("l_shoulder").children({j.at("l_elbow")});
        j.at("vl1").children({j.at("l_shoulder"), j.at("r_shoulder"), j.at("vc4")});
      }
      j.at("HumanoidRoot").children({j.at("sacroiliac"), j.at("vl1")});
      return buildHumanoid(
                 test::sceneOf({N("Humanoid").kids("humanoidBody", {j.at("HumanoidRoot")})}))
          .value;
    };
    Humanoid h = make(false);
    REQUIRE(h.jointCount() == 17);
    CHECK(actualLoa(h) == 1);
    CHECK(actualLoa(make(true)) == 0);
  }

  TEST_CASE("a WorldInfo title claiming another LOA is reported") {
    Loa1 s;
    parser::Scene scene;
    N info = N("WorldInfo", 40).str("title", "Default Joint Centers, LOA0");
    Humanoid h = s.build(N("HAnimHumanoid", 1), {}, {}, &scene, {info});
    HumanoidReport r = checkHumanoid(h, &scene);
    const Finding* f = r.find("loa-title-mismatch");
    REQUIRE(f != nullptr);
    CHECK(f->loc.line == 40);
    CHECK(f->message.find("no loa field") != std::string::npos);
    CHECK(r.find("loa-not-declared") != nullptr);
  }

  TEST_CASE("limits with wrong counts or llimit above ulimit are errors") {
    N root = N("HAnimJoint", 2).str("name", "humanoid_root");
    N two = N("HAnimJoint", 3).str("name", "sacroiliac").num("llimit", FieldType::MFFloat, {0, 0});
    N order = N("HAnimJoint", 4)
                  .str("name", "l_hip")
                  .num("llimit", FieldType::MFFloat, {0, 0.5, 0})
                  .num("ulimit", FieldType::MFFloat, {0, 0.2, 0});
    N alone = N("HAnimJoint", 5).str("name", "r_hip").num("ulimit", FieldType::MFFloat, {1, 1, 1});
    N stiff = N("HAnimJoint", 6).str("name", "vl5").num("stiffness", FieldType::MFFloat, {0, 2, 0});
    N fine = N("HAnimJoint", 7)
                 .str("name", "skullbase")
                 .num("llimit", FieldType::MFFloat, {0, 0, 0})
                 .num("ulimit", FieldType::MFFloat, {0, 0, 0});
    root.children({two, order, alone, stiff, fine});
    HumanoidReport r = checkHumanoid(
        buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {root})})).value);
    REQUIRE(r.find("limit-count", "sacroiliac") != nullptr);
    CHECK(r.find("limit-count", "sacroiliac")->severity == Severity::Error);
    REQUIRE(r.find("limit-order", "l_hip") != nullptr);
    CHECK(r.find("limit-order", "l_hip")->loc.line == 4);
    CHECK(r.find("limit-order", "l_hip")->message.find("about Y") != std::string::npos);
    REQUIRE(r.find("limit-count", "r_hip") != nullptr);
    CHECK(r.find("limit-count", "r_hip")->severity == Severity::Warning);
    CHECK(r.find("stiffness-range", "vl5") != nullptr);
    CHECK(r.find("limit-count", "skullbase") == nullptr);
    CHECK(r.find("limit-order", "skullbase") == nullptr);
  }

  TEST_CASE("segment and site names outside the standard are reported") {
    N seg = N("HAnimSegment", 3).str("name", "skullbase_segment");
    N good = N("HAnimSegment", 4).str("name", "sacrum");
    N site = N("HAnimSite", 5).str("name", "RootFront");
    N goodSite = N("HAnimSite", 6).str("name", "skull_tip");
    N root = N("HAnimJoint", 2).str("name", "humanoid_root").children({seg, good, site, goodSite});
    HumanoidReport r = checkHumanoid(
        buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {root})})).value);
    REQUIRE(r.find("non-standard-segment", "skullbase_segment") != nullptr);
    CHECK(r.find("non-standard-segment", "skullbase_segment")->loc.line == 3);
    CHECK(r.find("non-standard-segment", "sacrum") == nullptr);
    CHECK(r.find("non-standard-site", "RootFront") != nullptr);
    CHECK(r.find("non-standard-site", "skull_tip") == nullptr);
  }

  TEST_CASE("joints missing from the joints field are reported, an empty field once") {
    N a = N("HAnimJoint", 2).str("name", "humanoid_root");
    N b = N("HAnimJoint", 3).str("name", "sacroiliac");
    a.children({b});
    HumanoidReport partial = checkHumanoid(
        buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {a}).kids("joints", {a})}))
            .value);
    REQUIRE(partial.find("joint-not-listed", "sacroiliac") != nullptr);
    CHECK(partial.find("joint-not-listed", "sacroiliac")->loc.line == 3);
    CHECK(partial.find("joint-not-listed", "humanoid_root") == nullptr);
    CHECK(partial.listedJoints == 1);
    HumanoidReport empty = checkHumanoid(
        buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {a})})).value);
    CHECK(empty.find("joints-field-empty") != nullptr);
    CHECK(empty.find("joint-not-listed") == nullptr);
  }

  TEST_CASE("skin problems: no coordinates, indices out of range, weights not summing to 1") {
    N coord = N("Coordinate").num("point", FieldType::MFVec3f, {0, 0, 0, 1, 0, 0});
    N a = N("HAnimJoint", 2)
              .str("name", "humanoid_root")
              .num("skinCoordIndex", FieldType::MFInt32, {0, 1, 5})
              .num("skinCoordWeight", FieldType::MFFloat, {1, 0.5, 1});
    HumanoidReport r = checkHumanoid(
        buildHumanoid(
            test::sceneOf({N("HAnimHumanoid").kids("skeleton", {a}).kids("skinCoord", {coord})}))
            .value);
    REQUIRE(r.find("skin-index-out-of-range") != nullptr);
    CHECK(r.find("skin-index-out-of-range")->severity == Severity::Error);
    CHECK(r.find("skin-index-out-of-range")->loc.line == 2);
    REQUIRE(r.find("skin-weight-sum") != nullptr);
    CHECK(r.find("skin-weight-sum")->message.find("1 of 2") != std::string::npos);
    CHECK(r.skinVertices == 2);

    N b = N("HAnimJoint", 7)
              .str("name", "humanoid_root")
              .num("skinCoordIndex", FieldType::MFInt32, {0})
              .num("skinCoordWeight", FieldType::MFFloat, {0});
    HumanoidReport nc = checkHumanoid(
        buildHumanoid(test::sceneOf({N("HAnimHumanoid").kids("skeleton", {b})})).value);
    REQUIRE(nc.find("skin-without-coord") != nullptr);
    CHECK(nc.find("skin-without-coord")->severity == Severity::Error);
    CHECK(nc.find("skin-without-coord")->loc.line == 7);
  }

  TEST_CASE("strict mode turns warnings into errors, notes stay notes") {
    Loa1 s;
    HumanoidReport r = checkHumanoid(s.build(N("HAnimHumanoid", 1), {"r_radiocarpal"}));
    CHECK(toDiagnostics(r, "f.x3d").errorCount() == 0);
    parser::Diagnostics strict = toDiagnostics(r, "f.x3d", true);
    CHECK(strict.errorCount() == static_cast<std::size_t>(r.count(Severity::Warning)));
    CHECK(strict.all().front().file == "f.x3d");
  }
}
