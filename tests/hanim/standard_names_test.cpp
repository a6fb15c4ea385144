#include "hanim/standard_names.h"

#include <doctest/doctest.h>

#include <set>
#include <string>

using namespace hanim;

TEST_SUITE("hanim") {
  TEST_CASE("the standard tables have 146 joints, 146 segments and 118 feature points") {
    CHECK(standardJoints().size() == 146);
    CHECK(standardSegments().size() == 146);
    CHECK(standardFeaturePoints().size() == 118);
    CHECK(standardJoints()[0].name == "humanoid_root");
    std::set<std::string_view> names;
    for (const auto& j : standardJoints()) names.insert(j.name);
    CHECK(names.size() == 146);
  }

  TEST_CASE("LOA sets have 1, 18, 71, 94 and 146 joints for LOA 0 to 4") {
    CHECK(jointsOfLoa(0).size() == 1);
    CHECK(jointsOfLoa(1).size() == 18);
    CHECK(jointsOfLoa(2).size() == 71);
    CHECK(jointsOfLoa(3).size() == 94);
    CHECK(jointsOfLoa(4).size() == 146);
    CHECK(jointsOfLoa(-1).empty());
    CHECK(segmentsOfLoa(4).size() == 146);
  }

  TEST_CASE("every joint's parent at every LOA comes before it and is in that LOA") {
    for (int loa = 0; loa <= 4; ++loa)
      for (int j : jointsOfLoa(loa)) {
        int p = standardParent(j, loa);
        if (j == 0) {
          CHECK(p == -1);
        } else {
          REQUIRE(p >= 0);
          CHECK(p < j);
          CHECK(jointInLoa(p, loa));
        }
      }
  }

  TEST_CASE("parents follow the standard's LOA hierarchies") {
    const int shoulder = standardJointIndex("l_shoulder");
    CHECK(standardJoints()[standardParent(shoulder, 1)].name == "vl5");
    CHECK(standardJoints()[standardParent(shoulder, 2)].name == "l_acromioclavicular");
    const int skullbase = standardJointIndex("skullbase");
    CHECK(standardJoints()[standardParent(skullbase, 1)].name == "vl5");
    CHECK(standardJoints()[standardParent(skullbase, 2)].name == "vc2");
    CHECK(standardJoints()[standardParent(skullbase, 3)].name == "vc1");
    CHECK(standardParent(standardJointIndex("vl4"), 2) == -1);  // not in LOA 2
    CHECK(standardParent(shoulder, 7) == standardParent(shoulder, 4));
  }

  TEST_CASE("joint lookups give segments, aliases and suggested centres") {
    const StandardJoint* wrist = findStandardJoint("l_radiocarpal");
    REQUIRE(wrist);
    CHECK(standardSegments()[wrist->segment].name == "l_carpal");
    REQUIRE(wrist->aliases.size() == 1);
    CHECK(wrist->aliases[0] == "l_wrist");
    CHECK(wrist->hasCenter);
    CHECK(wrist->center[1] == doctest::Approx(0.8663));
    CHECK(findStandardJoint("l_wrist") == nullptr);               // exact 2019 names only
    CHECK(findStandardJoint("sacroiliac")->aliases.size() == 2);  // SIJ, "SI joint"
  }

  TEST_CASE("the standard spells l_calcaneuscuboid; l_calcaneocuboid is its alias") {
    const StandardJoint* j = findStandardJoint("l_calcaneuscuboid");
    REQUIRE(j);
    CHECK(j->aliases[0] == "l_calcaneocuboid");
    CHECK(findStandardJoint("l_calcaneocuboid") == nullptr);
    const int tt = standardJointIndex("r_transversetarsal");
    CHECK(standardJoints()[standardParent(tt, 4)].name == "r_calcaneuscuboid");
    CHECK(standardSegments()[standardSegmentIndex("l_calcaneus")].joint ==
          standardJointIndex("l_calcaneuscuboid"));
  }

  TEST_CASE("segments and feature points know their joint and segment") {
    const StandardSegment* s = findStandardSegment("skull");
    REQUIRE(s);
    CHECK(standardJoints()[s->joint].name == "skullbase");
    CHECK(s->aliases[0] == "head");
    const StandardFeaturePoint* p = findStandardFeaturePoint("sellion");
    REQUIRE(p);
    CHECK(standardSegments()[p->segment].name == "skull");
    CHECK(p->hasTranslation);
    CHECK(p->translation[2] == doctest::Approx(0.0852));
  }

  TEST_CASE("the legacy table maps 1.1 names to 2019 joints") {
    CHECK(legacyJointNames().size() == static_cast<std::size_t>(kLegacyJointNameCount));
    bool found = false;
    for (const auto& l : legacyJointNames())
      if (l.legacy == "HumanoidRoot") found = standardJoints()[l.joint].name == "humanoid_root";
    CHECK(found);
  }
}
