// Headless pictures of humanoids: not blank, the figure where its joints project, and posing
// moves what it should.
#include "viewer/humanoid_render.h"

#include <Inventor/SbViewportRegion.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "tests/viewer/headless.h"
#include "tests/viewer/model_files.h"
#include "viewer/image_stats.h"
#include "viewer/png_file.h"
#include "viewer/pose_json.h"
#include "viewer/project.h"

namespace hanim::viewer {
namespace {

struct Extent {
  double xmin = 1e30, ymin = 1e30, xmax = -1e30, ymax = -1e30;
  void add(PixelPoint p) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
};

Extent projectedCentres(const CoinHumanoid& coin, const RenderResult& render) {
  Extent e;
  std::vector<Vec3> points = coin.globals().worldCenters;
  points.insert(points.end(), coin.globals().worldSites.begin(), coin.globals().worldSites.end());
  for (const Vec3& c : points)
    e.add(project(
        render.viewVolume,
        SbVec3f(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
        render.image.width, render.image.height));
  return e;
}

std::filesystem::path outputDir() {
  const auto dir = std::filesystem::path(HANIM_BINARY_DIR) / "test_output" / "viewer";
  std::filesystem::create_directories(dir);
  return dir;
}

// What is guaranteed about a render with the overlay on: a sphere sits on every joint centre and a
// cube on every site, so the foreground box holds each projected one (to a pixel). The figure's
// geometry reaches past the outermost joints (the top of the head above the skull joint,
// fingertips, soles) but not by more than a fraction of the figure's size.
void checkFigure(const std::string& label, CoinHumanoid& coin, CameraView view) {
  CAPTURE(label);
  HumanoidRenderOptions options;
  options.width = 240;
  options.height = 320;
  options.camera = view;
  options.skeleton = true;
  const RenderResult render = renderHumanoid(coin, options);
  REQUIRE_MESSAGE(render.ok(), render.error);
  writePng(render.image, (outputDir() / (label + ".png")).string());
  // Stick figures are thin: a share of a percent or so, but they fill the picture's height.
  const double share = foregroundShare(render.image, options.background);
  CHECK(share > 0.005);
  CHECK(share < 0.60);
  const PixelBox box = foregroundBox(render.image, options.background);
  REQUIRE(!box.empty());
  const Extent joints = projectedCentres(coin, render);
  INFO("foreground x ", box.xmin, "..", box.xmax, " y ", box.ymin, "..", box.ymax, "; joints x ",
       joints.xmin, "..", joints.xmax, " y ", joints.ymin, "..", joints.ymax);
  CHECK(box.xmin <= joints.xmin + 1.0);
  CHECK(box.xmax + 1 >= joints.xmax - 1.0);
  CHECK(box.ymin <= joints.ymin + 1.0);
  CHECK(box.ymax + 1 >= joints.ymax - 1.0);
  const double margin = 0.35 * std::max(joints.xmax - joints.xmin, joints.ymax - joints.ymin) + 4;
  CHECK(box.xmin >= joints.xmin - margin);
  CHECK(box.xmax + 1 <= joints.xmax + margin);
  CHECK(box.ymin >= joints.ymin - margin);
  CHECK(box.ymax + 1 <= joints.ymax + margin);
  // The whole figure is in the picture (viewAll fits it), not cut at a border.
  CHECK(box.xmin > 0);
  CHECK(box.ymin > 0);
  CHECK(box.xmax < options.width - 1);
  CHECK(box.ymax < options.height - 1);
  if (view != CameraView::Top) CHECK(box.height() > options.height / 2);
}

}  // namespace

TEST_CASE("camera names parse, and unknown ones do not") {
  CHECK(cameraViewFromName("front") == CameraView::Front);
  CHECK(cameraViewFromName("side") == CameraView::Side);
  CHECK(cameraViewFromName("top") == CameraView::Top);
  CHECK(cameraViewFromName("viewpoint") == CameraView::Viewpoint);
  CHECK_FALSE(cameraViewFromName("back").has_value());
  CHECK(cameraViewName(CameraView::Side) == "side");
}

TEST_CASE("bundled models render headless where their joints project") {
  test::initHeadless();
  for (const char* file : {"course_skeleton.wrl", "course_skeleton.x3d", "loa1_humanoid.x3d",
                           "loa2_humanoid.x3d", "skinned_humanoid.x3d"}) {
    const test::LoadedModel model = test::loadModel(test::sourceDir() / "models" / file);
    CoinHumanoid coin(model.humanoid, model.scene);
    checkFigure(std::string(file) + "_front", coin, CameraView::Front);
    checkFigure(std::string(file) + "_side", coin, CameraView::Side);
  }
}

TEST_CASE("corpus humanoids render headless where their joints project") {
  test::initHeadless();
  if (!test::haveShared()) {
    MESSAGE("../shared/models/external is absent: corpus render test skipped");
    return;
  }
  for (const char* file :
       {"freewrl/nancy_h-anim.wrl", "h3dapi/BoxMan.x3d", "mccf/KoreanCharacter01Jin.x3d",
        "hanimskinskeleton/JinComplete.x3d", "hanimskinskeleton/JinScaledV2L1LOA4Humanoid.x3d"}) {
    const test::LoadedModel model = test::loadModel(test::external(file));
    CoinHumanoid coin(model.humanoid, model.scene);
    checkFigure(std::filesystem::path(file).stem().string() + "_front", coin, CameraView::Front);
  }
}

TEST_CASE("the top camera looks down: a standing figure's picture is its footprint") {
  test::initHeadless();
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/loa1_humanoid.x3d");
  CoinHumanoid coin(model.humanoid, model.scene);
  HumanoidRenderOptions options;
  options.width = options.height = 200;
  options.camera = CameraView::Front;
  const PixelBox front = foregroundBox(renderHumanoid(coin, options).image, options.background);
  options.camera = CameraView::Top;
  const PixelBox top = foregroundBox(renderHumanoid(coin, options).image, options.background);
  // From the front a standing figure is taller than wide; from above, the depth (front to
  // back) is much less than the height was.
  CHECK(front.height() > front.width());
  CHECK(top.height() < front.height() / 2);
}

TEST_CASE("the viewpoint camera uses the file's Viewpoint; none to use is refused") {
  test::initHeadless();
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/loa1_humanoid.x3d");
  CoinHumanoid coin(model.humanoid, model.scene);
  REQUIRE(!coin.viewpoints().empty());
  HumanoidRenderOptions options;
  options.width = 200;
  options.height = 300;
  options.camera = CameraView::Viewpoint;
  const RenderResult render = renderHumanoid(coin, options);
  REQUIRE_MESSAGE(render.ok(), render.error);
  // The eye is the Viewpoint's position.
  const SbVec3f eye = render.viewVolume.getProjectionPoint();
  const SbVec3f expected = coin.viewpoints().front().position;
  CHECK((eye - expected).length() < 1e-4f);
  // The Viewpoint stands at x = 0 looking down -Z: the root joint (x = 0) is in the middle.
  CHECK(foregroundShare(render.image, options.background) > 0.003);
  const Vec3 root = coin.globals().worldCenters[0];
  const PixelPoint p = project(render.viewVolume,
                               SbVec3f(static_cast<float>(root.x()), static_cast<float>(root.y()),
                                       static_cast<float>(root.z())),
                               options.width, options.height);
  CHECK(std::abs(p.x - options.width / 2.0) < 3.0);

  std::string error;  // no candidates: refused with a message

  CHECK(makeCamera(CameraView::Viewpoint, SbBox3f(-1, -1, -1, 1, 1, 1), SbViewportRegion(10, 10),
                   {}, &error) == nullptr);
  CHECK(error.find("Viewpoint") != std::string::npos);
}

TEST_CASE("bending the left elbow 90 degrees sideways moves the wrist out in the picture") {
  test::initHeadless();
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/course_skeleton.x3d");
  CoinHumanoid coin(model.humanoid, model.scene);
  HumanoidRenderOptions options;
  options.width = 300;
  options.height = 400;
  options.skeleton = true;
  options.camera = CameraView::Viewpoint;  // one camera for both pictures (front ones refit)
  const RenderResult rest = renderHumanoid(coin, options);
  REQUIRE(rest.ok());
  const PixelBox restBox = foregroundBox(rest.image, options.background);

  Pose pose = restPose(model.humanoid);
  std::string error;
  // l_elbow is the course's COUDE G.; +90 degrees about Z turns the forearm from hanging down
  // to pointing out to the figure's left (+X), the right of a front picture.
  REQUIRE(applyPoseJson(R"({"rotations": {"l_elbow": [0, 0, 1, 1.5707963]}})", model.humanoid, pose,
                        error));
  REQUIRE(coin.update(pose));
  const RenderResult bent = renderHumanoid(coin, options);
  REQUIRE(bent.ok());
  const PixelBox bentBox = foregroundBox(bent.image, options.background);
  const int wrist = model.humanoid.findJoint("l_radiocarpal");
  REQUIRE(wrist >= 0);
  // Hand-derived: the wrist lies 0.2694 m from the elbow (centres 0.2014 1.1357 -0.0682 and
  // 0.1984 0.8663 -0.0583), so it ends near x = 0.2014 + 0.2694, at the elbow's height.
  const Vec3 w = coin.globals().worldCenters[wrist];
  CHECK(w.x() == doctest::Approx(0.2014 + 0.2694).epsilon(0.01));
  CHECK(w.y() == doctest::Approx(1.1357).epsilon(0.01));
  const PixelPoint p = project(
      bent.viewVolume,
      SbVec3f(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())),
      options.width, options.height);
  CHECK(isForeground(bent.image, static_cast<int>(p.x), static_cast<int>(p.y), options.background));
  CHECK(bentBox.xmax > restBox.xmax + 10);  // the picture grew to the right
  CHECK(std::abs(bentBox.xmax + 1 - p.x) < 6.0);
  CHECK(std::abs(bentBox.xmin - restBox.xmin) <= 2);  // the other side did not move
  CHECK(std::abs(bentBox.ymax - restBox.ymax) <= 2);
}

}  // namespace hanim::viewer
