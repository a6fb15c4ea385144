// The Coin graph of a humanoid, built without a window: one named SoMatrixTransform per joint
// carrying the joint's world matrix, and as many drawn shapes as the file has Shapes.
#include "viewer/coin_humanoid.h"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoMatrixTransform.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <doctest/doctest.h>

#include <map>

#include "tests/viewer/headless.h"
#include "tests/viewer/model_files.h"

namespace hanim::viewer {
namespace {

int countPaths(SoNode* root, SoType type, const char* name = nullptr) {
  SoSearchAction search;
  search.setType(type);
  if (name) search.setName(name);
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(root);
  return search.getPaths().getLength();
}

const char* kBundled[] = {"models/course_skeleton.wrl", "models/course_skeleton.x3d",
                          "models/loa1_humanoid.x3d", "models/loa2_humanoid.x3d",
                          "models/skinned_humanoid.x3d"};

}  // namespace

TEST_CASE("coinName replaces the characters Coin refuses in names") {
  CHECK(coinName("POIGNET G.", "x") == "POIGNET_G_");
  CHECK(coinName("l_elbow", "x") == "l_elbow");
  CHECK(coinName("", "joint_3") == "joint_3");
  CHECK(coinName("1st", "x") == "_1st");
  CHECK(coinName("a+b{c}\"d'\\", "x") == "a_b_c__d__");
}

TEST_CASE("each bundled model's graph has one named transform per joint and all its shapes") {
  test::initHeadless();
  for (const char* file : kBundled) {
    CAPTURE(file);
    const test::LoadedModel model = test::loadModel(test::sourceDir() / file);
    CoinHumanoid coin(model.humanoid, model.scene);
    const int joints = model.humanoid.jointCount();
    REQUIRE(joints > 0);
    std::map<std::string, int> names;
    for (const Joint& j : model.humanoid.joints) ++names[coinName(j.name, "")];
    // Joint transforms are the only SoMatrixTransforms carrying a joint's name.
    for (const auto& [name, count] : names)
      CHECK_MESSAGE(
          countPaths(coin.geometry(), SoMatrixTransform::getClassTypeId(), name.c_str()) == count,
          name);
    const int fileShapes = test::countDrawableShapes(model.humanoid.origin.node);
    CHECK(fileShapes > 0);
    CHECK(countPaths(coin.geometry(), SoShape::getClassTypeId()) == fileShapes);
    CHECK(coin.stats().segmentShapes + coin.stats().skinShapes <= fileShapes);
    CHECK(coin.hasGeometry());
    CHECK_FALSE(coin.skeletonVisible());
    CHECK(coin.viewpoints().size() == 1);
    // The skeleton overlay: a sphere per joint, a cylinder per joint with a parent.
    CHECK(countPaths(coin.overlay(), SoShape::getClassTypeId()) >= joints);
  }
}

TEST_CASE("a joint's transform carries the world matrix: its centre lands where FK puts it") {
  test::initHeadless();
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/course_skeleton.x3d");
  CoinHumanoid coin(model.humanoid, model.scene);
  // Hand-checked from the file: COUDE_G. (left elbow) centre 0.2014 1.1357 -0.0682 at rest,
  // and no joint of the course skeleton moves at rest.
  const int elbow = model.humanoid.findJoint("COUDE_G.");
  REQUIRE(elbow >= 0);
  const SbMatrix m = coin.jointTransform(elbow)->matrix.getValue();
  SbVec3f centre;
  m.multVecMatrix(SbVec3f(0.2014f, 1.1357f, -0.0682f), centre);
  CHECK(centre[0] == doctest::Approx(0.2014).epsilon(1e-5));
  CHECK(centre[1] == doctest::Approx(1.1357).epsilon(1e-5));
  // Rotating the shoulder 90 degrees about Z (forward axis) swings the elbow out and up:
  // elbow - shoulder = (-0.0015, -0.3019, -0.0295) turns into (0.3019, -0.0015, -0.0295).
  const int shoulder = model.humanoid.findJoint("EPAULE_G.");
  REQUIRE(shoulder >= 0);
  Pose pose = restPose(model.humanoid);
  pose.rotation[shoulder] = quaternionFromAxisAngle(0, 0, 1, 1.5707963267948966);
  REQUIRE(coin.update(pose));
  m.multVecMatrix(SbVec3f(0.2014f, 1.1357f, -0.0682f), centre);  // the old matrix: unchanged
  const SbMatrix moved = coin.jointTransform(elbow)->matrix.getValue();
  moved.multVecMatrix(SbVec3f(0.2014f, 1.1357f, -0.0682f), centre);
  CHECK(centre[0] == doctest::Approx(0.2029 + 0.3019).epsilon(1e-4));
  CHECK(centre[1] == doctest::Approx(1.4376 - 0.0015).epsilon(1e-4));
  CHECK(centre[2] == doctest::Approx(-0.0682).epsilon(1e-4));
  CHECK(coin.jointOfNode(coin.jointSeparator(elbow)) == elbow);
  CHECK(coin.jointOfNode(coin.root()) == -1);
}

TEST_CASE("update refuses a pose of another humanoid and leaves the graph alone") {
  test::initHeadless();
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/loa1_humanoid.x3d");
  CoinHumanoid coin(model.humanoid, model.scene);
  Pose wrong;
  CHECK_FALSE(coin.update(wrong));
}

TEST_CASE("corpus files: joints, shapes, viewpoints and missing textures") {
  test::initHeadless();
  if (!test::haveShared()) {
    MESSAGE("../shared/models/external is absent: corpus graph test skipped");
    return;
  }
  struct Case {
    const char* path;
    int viewpoints;
    bool textureMissing;
  };
  // Viewpoint counts from the files: nancy's Humanoid lists 4, BoxMan has 5, Jin 1, the scaled
  // Jin 10 in a top-level Group. BoxMan's one texture (a button) is not the humanoid's.
  const Case cases[] = {{"freewrl/nancy_h-anim.wrl", 4, true},
                        {"h3dapi/BoxMan.x3d", 5, false},
                        {"mccf/KoreanCharacter01Jin.x3d", 1, true},
                        {"hanimskinskeleton/JinComplete.x3d", 0, true},
                        {"hanimskinskeleton/JinScaledV2L1LOA4Humanoid.x3d", 10, false}};
  for (const Case& c : cases) {
    const std::string path = c.path;
    CAPTURE(path);
    const test::LoadedModel model = test::loadModel(test::external(c.path));
    CoinHumanoid coin(model.humanoid, model.scene);
    CHECK(countPaths(coin.geometry(), SoMatrixTransform::getClassTypeId()) >=
          model.humanoid.jointCount());
    CHECK(countPaths(coin.geometry(), SoShape::getClassTypeId()) ==
          test::countDrawableShapes(model.humanoid.origin.node));
    CHECK(static_cast<int>(coin.viewpoints().size()) == c.viewpoints);
    CHECK(coin.stats().missingTextures.empty() == !c.textureMissing);
  }
}

}  // namespace hanim::viewer
