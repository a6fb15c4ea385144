#include "hanim/name_mapping.h"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "hanim/standard_names.h"
#include "tests/support/paths.h"

using namespace hanim;

TEST_SUITE("hanim") {
  TEST_CASE("standard names map to themselves") {
    for (const StandardJoint& j : standardJoints()) {
      NameMatch m = matchJointName(j.name);
      CHECK(m.standard == j.name);
      CHECK(m.kind == NameMatchKind::Standard);
    }
    CHECK(standardJointName("not_a_joint").empty());
    CHECK(standardJointName("").empty());
  }

  TEST_CASE("every H-Anim 1.1/200x name of the reference table maps to its 2019 name") {
    if (!test::haveShared()) return;
    std::ifstream in(test::sharedDir() / "reference" / "hanim-tables" /
                     "hanim_200x_to_2019_joint_names.csv");
    REQUIRE(in);
    std::string line;
    std::getline(in, line);  // header
    int rows = 0;
    while (std::getline(in, line)) {
      std::istringstream row(line);
      std::string oldName, newName;
      std::getline(row, oldName, ',');
      std::getline(row, newName, ',');
      INFO(oldName);
      CHECK(standardJointName(oldName) == newName);
      ++rows;
    }
    CHECK(rows == 94);
  }

  TEST_CASE("legacy names and aliases are reported as aliases") {
    CHECK(matchJointName("HumanoidRoot").standard == "humanoid_root");
    CHECK(matchJointName("HumanoidRoot").kind == NameMatchKind::Alias);
    CHECK(standardJointName("l_ankle") == "l_talocrural");
    CHECK(standardJointName("r_wrist") == "r_radiocarpal");
    CHECK(standardJointName("l_subtalar") == "l_tarsometatarsal_2");
    CHECK(standardJointName("l_metatarsal") == "l_tarsal_distal_interphalangeal_2");
    CHECK(standardJointName("SIJ") == "sacroiliac");
    CHECK(standardJointName("SI joint") == "sacroiliac");
    CHECK(standardJointName("l_metatarsophalangeal") == "l_metatarsophalangeal_2");
  }

  TEST_CASE("l_calcaneocuboid is the spelling variant of l_calcaneuscuboid") {
    CHECK(standardJointName("l_calcaneocuboid") == "l_calcaneuscuboid");
    CHECK(standardJointName("r_calcaneocuboid") == "r_calcaneuscuboid");
    CHECK(matchJointName("l_calcaneuscuboid").kind == NameMatchKind::Standard);
  }

  TEST_CASE("case variants match") {
    CHECK(matchJointName("L_HIP").standard == "l_hip");
    CHECK(matchJointName("L_HIP").kind == NameMatchKind::CaseVariant);
    CHECK(standardJointName("humanoidroot") == "humanoid_root");
  }

  TEST_CASE("known prefixes are stripped, never a side marker") {
    CHECK(matchJointName("gunner_HumanoidRoot").standard == "humanoid_root");
    CHECK(matchJointName("gunner_HumanoidRoot").kind == NameMatchKind::Prefixed);
    CHECK(standardJointName("hanim_l_knee") == "l_knee");
    CHECK(standardJointName("Joe_l_wrist") == "l_radiocarpal");
    CHECK(standardJointName("hanim_Joe_r_elbow") == "r_elbow");
    CHECK(standardJointName("hanim_POIGNET_G") == "l_radiocarpal");
    // Stripping `l_` would lose the side: these are not names.
    CHECK(standardJointName("l_vl5").empty());
    CHECK(standardJointName("r_skullbase").empty());
    CHECK(standardJointName("l_r_hip").empty());
    CHECK(standardJointName("hanim_").empty());
  }

  TEST_CASE("course names fold dots, underscores, spaces, case and accents") {
    CHECK(foldCourseName("POIGNET G.") == "poignet g");
    CHECK(foldCourseName("VERTÈBRE_1") == "vertebre 1");
    CHECK(foldCourseName("VERTEBRE1") == "vertebre 1");
    CHECK(foldCourseName("\xC9PAULE  D") == "epaule d");  // Latin-1 É
    CHECK(foldCourseName("épaule-g") == "epaule g");
  }

  TEST_CASE("the course's French joint names map to the chosen standard joints") {
    for (const char* n :
         {"POIGNET G.", "POIGNET_G", "poignet g", "Poignet gauche", "POIGNET_G.", "poignet-G"})
      CHECK_MESSAGE(standardJointName(n) == "l_radiocarpal", n);
    CHECK(standardJointName("POIGNET D.") == "r_radiocarpal");
    CHECK(standardJointName("Poignet droit") == "r_radiocarpal");
    CHECK(standardJointName("CLAVICULE G.") == "l_sternoclavicular");
    CHECK(standardJointName("ÉPAULE D.") == "r_shoulder");
    CHECK(standardJointName("EPAULE_D") == "r_shoulder");
    CHECK(standardJointName("COUDE G.") == "l_elbow");
    CHECK(standardJointName("HANCHE D.") == "r_hip");
    CHECK(standardJointName("GENOU G") == "l_knee");
    CHECK(standardJointName("CHEVILLE D.") == "r_talocrural");
    CHECK(standardJointName("TALON G.") == "l_tarsometatarsal_2");
    CHECK(matchJointName("GENOU G").kind == NameMatchKind::Course);
    const char* vertebrae[] = {"vl5", "vl1", "vt10", "vt1", "vc4"};
    for (int i = 1; i <= 5; ++i) {
      std::string n = std::to_string(i);
      CHECK(standardJointName("VERTEBRE " + n) == vertebrae[i - 1]);
      CHECK(standardJointName("VERTEBRE" + n) == vertebrae[i - 1]);
      CHECK(standardJointName("VERTÈBRE " + n) == vertebrae[i - 1]);
      CHECK(standardJointName("vertebre_" + n) == vertebrae[i - 1]);
    }
    CHECK(standardJointName("VERTEBRE 6").empty());
    CHECK(standardJointName("VERTEBRE").empty());
    CHECK(standardJointName("POIGNET").empty());  // the side is required
    CHECK(standardJointName("POIGNET X").empty());
  }

  TEST_CASE("CUISSE maps to no standard joint and names the hip it shares a centre with") {
    NameMatch m = matchJointName("CUISSE G.");
    CHECK(m.standard.empty());
    CHECK(m.kind == NameMatchKind::CourseNonStandard);
    CHECK(m.related == "l_hip");
    CHECK(matchJointName("cuisse_d").related == "r_hip");
    CHECK(matchJointName("hanim_CUISSE_D").kind == NameMatchKind::CourseNonStandard);
  }

  TEST_CASE("segment names map from 1.1 names and prefixes") {
    CHECK(standardSegmentName("l_thigh") == "l_thigh");
    CHECK(standardSegmentName("l_hindfoot") == "l_talus");
    CHECK(standardSegmentName("r_forefoot") == "r_tarsal_distal_phalanx_2");
    CHECK(standardSegmentName("l_hand") == "l_carpal");
    CHECK(standardSegmentName("r_metatarsal") == "r_metatarsal_2");  // mirrored alias
    CHECK(standardSegmentName("hanim_skull") == "skull");
    CHECK(standardSegmentName("head") == "skull");
    CHECK(standardSegmentName("bogus").empty());
  }

  TEST_CASE("site names are feature points with a suffix") {
    CHECK(standardSiteName("sellion_pt") == "sellion_pt");
    CHECK(standardSiteName("hanim_l_infraorbitale_pt") == "l_infraorbitale_pt");
    CHECK(standardSiteName("l_clavicale_pt") == "l_clavicle_pt");  // alias
    CHECK(standardSiteName("r_dactylion_tip") == "r_dactylion_tip");
    CHECK(standardSiteName("nuchale") == "nuchale");
    CHECK(standardSiteName("nowhere_pt").empty());
  }
}
