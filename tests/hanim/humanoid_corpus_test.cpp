// The real files of ../shared/models/external/ (SOURCES.md) and our models/: every humanoid
// builds with the joint / segment / site counts SOURCES.md states, and the rest pose puts each
// joint whose ancestors do not move it at the centre the file gives.
#include <doctest/doctest.h>

#include <cctype>
#include <string>

#include "hanim/forward_kinematics.h"
#include "hanim/humanoid.h"
#include "parser/file_bytes.h"
#include "parser/read.h"
#include "tests/support/paths.h"

using namespace hanim;

namespace {

// readScene without its encoding-by-extension check (encodingFromExtension comes with the
// writer branch, not yet on main). Switch to parser::readScene once it links.
parser::ReadResult readFile(const std::string& path) {
  std::string bytes, text, error;
  REQUIRE_MESSAGE(parser::readFileBytes(path, bytes, std::size_t{1} << 30, error), error);
  if (parser::isGzip(bytes))
    REQUIRE(parser::gunzip(bytes, text, std::size_t{1} << 30, error));
  else
    text = std::move(bytes);
  std::size_t i = text.rfind("\xef\xbb\xbf", 0) == 0 ? 3 : 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i < text.size() && text[i] == '<') return parser::readXml(text, path, {});
  return parser::readClassic(text, path, {});
}

struct Expected {
  const char* path;
  int humanoids, joints, segments, sites;
};

// From SOURCES.md §2 (Joints / Seg / Site).
constexpr Expected kCorpus[] = {
    {"castle-engine-demo-models/hanim_transforms.x3dv", 1, 1, 1, 1},
    {"freewrl/nancy_h-anim.wrl", 1, 17, 16, 0},
    {"freewrl/gunner.wrl", 1, 41, 40, 1},
    {"h3dapi/BoxMan.x3d", 1, 17, 17, 5},
    {"xj3d/DiamondManLOA-0.wrl", 1, 17, 16, 11},
    {"openhrp3/sample1.wrl", 1, 30, 30, 0},
    {"mccf/KoreanCharacter01Jin.x3d", 1, 18, 18, 0},
    {"mccf/KoreanCharacter02Chul.x3d", 1, 18, 18, 0},
    {"mccf/JinLOA4Animated.x3d", 1, 146, 146, 0},
    {"hanimutilitykit/JoeHAnimKick1a.x3d", 1, 89, 0, 1},
    {"hanimutilitykit/JoeHAnimKick1a.x3dv", 1, 89, 0, 1},
    {"hanimutilitykit/JoeDemo5JoeSkin5.x3d", 1, 89, 0, 1},
    {"hier2x3d/Humanoid0.x3d", 1, 1, 0, 0},
    {"hier2x3d/Humanoid1.x3d", 1, 18, 13, 69},
    {"hier2x3d/Humanoid2.x3d", 1, 71, 58, 91},
    {"hier2x3d/Humanoid3.x3d", 1, 94, 75, 102},
    {"hier2x3d/Humanoid1NoSegSite.x3dv", 1, 18, 0, 0},
    {"hier2x3d/HAnimModelHandLeft.x3d", 1, 24, 23, 0},
    {"hier2x3d/WSHumanoid.x3d", 1, 54, 11, 11},
    {"hanimskinskeleton/JinScaledV2L1LOA4Humanoid.x3d", 1, 146, 146, 124},
    {"hanimskinskeleton/JinComplete.x3d", 1, 146, 146, 124},
    {"jshumanoids/JinLOA4_new_graal.wrl", 1, 146, 146, 0},
    {"jshumanoids/Jin_LOA4-V2SingleMesh.x3d", 1, 0, 0, 0},
    {"x3djsonld/KoreanCharacterMotionAnnexD01Jin.x3d", 1, 18, 18, 0},
    {"x3dschema/KoreanCharacterMotionAnnexD01Jin.x3d", 1, 18, 18, 0},
    {"x3dschema/KoreanCharacterMotionAnnexC01Jin.x3d", 1, 18, 18, 0},
    {"x3dschema/KoreanCharacterMotionAnnexB01Jin.x3d", 1, 18, 18, 0},
    {"x3dschema/JinLOA1.x3d", 1, 18, 18, 0},
    {"x3dschema/JinLOA2.x3d", 1, 71, 71, 0},
    {"x3dschema/NancyNativeTags.x3d", 1, 17, 16, 1},
};

// Joints whose ancestors (and offsets) are all the identity: the rest-pose centre must be the
// authored centre plus the joint's own translation.
void checkRestCentres(const Humanoid& h) {
  Globals g;
  REQUIRE(computeGlobals(h, restPose(h), g));
  std::vector<char> still(h.jointCount(), 0);  // every transform above joint i is identity
  for (int i = 0; i < h.jointCount(); ++i) {
    const int p = h.parents[i];
    still[i] = !h.hasOffset[i] && (p < 0 || (still[p] && isIdentity(h.joints[p].rest)));
    if (!still[i]) continue;
    const Vec3 expected = h.joints[i].rest.center + h.joints[i].rest.translation;
    INFO(h.joints[i].name);
    CHECK((g.centers[i] - expected).norm() < 1e-12);
    CHECK((g.worldCenters[i] - g.humanoidToWorld * expected).norm() < 1e-9);
  }
}

}  // namespace

TEST_SUITE("hanim") {
  TEST_CASE("every humanoid of the external corpus builds with the counts SOURCES.md states") {
    if (!test::haveShared()) return;
    for (const Expected& e : kCorpus) {
      INFO(std::string(e.path));
      parser::ReadResult read = readFile(test::external(e.path).string());
      Result<std::vector<Humanoid>> built = buildHumanoids(read.scene);
      for (const auto& d : built.diagnostics.all()) MESSAGE(parser::format(d));
      CHECK(built.ok());
      CHECK(static_cast<int>(built.value.size()) == e.humanoids);
      if (built.value.empty()) continue;
      const Humanoid& h = built.value[0];
      CHECK(h.jointCount() == e.joints);
      CHECK(static_cast<int>(h.segments.size()) == e.segments);
      CHECK(static_cast<int>(h.sites.size()) == e.sites);
      for (int i = 0; i < h.jointCount(); ++i) CHECK(h.parents[i] < i);
      checkRestCentres(h);
    }
  }

  TEST_CASE("our models build, and their joint names map to standard names") {
    struct Model {
      const char* path;
      int joints, segments, nonStandard;
    };
    constexpr Model kModels[] = {
        {"models/course_skeleton.wrl", 24, 24, 2},  // CUISSE G./D. have no standard joint
        {"models/course_skeleton.x3d", 24, 24, 2}, {"models/loa1_humanoid.x3d", 18, 18, 0},
        {"models/loa2_humanoid.x3d", 71, 71, 0},   {"models/skinned_humanoid.x3d", 18, 0, 0},
    };
    for (const Model& m : kModels) {
      INFO(std::string(m.path));
      parser::ReadResult read = readFile((test::sourceDir() / m.path).string());
      Result<Humanoid> built = buildHumanoid(read.scene);
      for (const auto& d : built.diagnostics.all()) MESSAGE(parser::format(d));
      CHECK(built.ok());
      const Humanoid& h = built.value;
      CHECK(h.jointCount() == m.joints);
      CHECK(static_cast<int>(h.segments.size()) == m.segments);
      int nonStandard = 0;
      for (const Joint& j : h.joints) nonStandard += j.standardName.empty() ? 1 : 0;
      CHECK(nonStandard == m.nonStandard);
      checkRestCentres(h);
    }
  }
}
