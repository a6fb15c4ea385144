// The humanoid viewer window under a private Xvfb, driven by its test script: it shows the
// avatar, a slider change moves it, the pose it saves is the one the slider set, and it exits 0.
#include "viewer/humanoid_window.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "tests/viewer/model_files.h"
#include "tests/viewer/xvfb.h"
#include "viewer/image_stats.h"
#include "viewer/joint_dofs.h"
#include "viewer/png_file.h"
#include "viewer/pose_json.h"

namespace hanim::viewer {
namespace {

constexpr const char* kChildVariable = "HANIM_HUMANOID_WINDOW_CHILD";
constexpr const char* kCaseName = "the humanoid viewer shows the avatar and a slider poses it";
const Color kBackground{0.2f, 0.2f, 0.25f};

[[noreturn]] void runChild(const std::string& script) {
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/course_skeleton.x3d");
  HumanoidWindowOptions options;
  options.width = 320;
  options.height = 400;
  options.background = kBackground;
  options.testScript = script;
  std::string error;
  const int code =
      runHumanoidWindow(model.humanoid, model.scene, restPose(model.humanoid), options, &error);
  if (code != 0) std::fprintf(stderr, "humanoid window child: %s\n", error.c_str());
  std::fflush(stderr);
  std::_Exit(code);
}

}  // namespace

TEST_CASE("DOF angles are X-Y-Z rotations in the limitOrientation frame, within the limits") {
  Joint joint;
  joint.llimit = {-1.0, 0.0, -0.5};
  joint.ulimit = {1.0, 0.0, 0.5};
  const auto ranges = dofRanges(joint);
  CHECK(ranges[0].lower == doctest::Approx(-57.29578));
  CHECK(ranges[0].upper == doctest::Approx(57.29578));
  CHECK_FALSE(ranges[0].locked);
  CHECK(ranges[1].locked);
  CHECK(ranges[2].upper == doctest::Approx(28.64789));
  CHECK(dofRanges(Joint{})[1].lower == -180.0);  // unconstrained
  // 90 degrees about Z turns +X into +Y.
  const Quat q = rotationFromDofs(joint, {0, 0, 90});
  CHECK((q * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-12);
  const auto back = dofAngles(joint, rotationFromDofs(joint, {20, -30, 40}));
  CHECK(back[0] == doctest::Approx(20));
  CHECK(back[1] == doctest::Approx(-30));
  CHECK(back[2] == doctest::Approx(40));
  // With limitOrientation a quarter turn about Y, the frame's X is the joint's -Z: "X" then
  // rotates about -Z. 90 degrees about -Z turns +X into -Y.
  joint.limitOrientation = quaternionFromAxisAngle(0, 1, 0, 1.5707963267948966);
  const Quat r = rotationFromDofs(joint, {90, 0, 0});
  CHECK((r * Vec3::UnitX() + Vec3::UnitY()).norm() < 1e-9);
}

TEST_CASE(kCaseName) {
  if (const char* script = std::getenv(kChildVariable)) runChild(script);
  const std::string xvfbBinary = findInPath("Xvfb");
  if (xvfbBinary.empty()) {
    MESSAGE("Xvfb is not installed (scripts/setup installs it): window test skipped");
    return;
  }
  Xvfb xvfb;
  REQUIRE_MESSAGE(xvfb.start(xvfbBinary), "Xvfb did not report a display number");
  const auto dir = std::filesystem::path(HANIM_BINARY_DIR) / "test_output" / "viewer";
  std::filesystem::create_directories(dir);
  const std::string before = (dir / "view_before.png").string();
  const std::string after = (dir / "view_after.png").string();
  const std::string saved = (dir / "view_pose.json").string();
  const std::string script = (dir / "view_script.txt").string();
  for (const std::string& f : {before, after, saved}) std::filesystem::remove(f);
  {
    std::ofstream out(script);
    // COUDE G. (the left elbow) may bend only about X, from -150 to 0 degrees.
    out << "wait 500\nscreenshot " << before << "\nselect COUDE_G.\nset x -90\nwait 300\n"
        << "screenshot " << after << "\nsave " << saved << "\nquit\n";
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const pid_t child =
      spawn({self, std::string("--test-case=") + kCaseName, "--no-version"},
            {"DISPLAY=" + xvfb.display, std::string(kChildVariable) + "=" + script});
  REQUIRE(child > 0);
  const int status = waitFor(child, std::chrono::seconds(60));
  REQUIRE_MESSAGE(status != -1, "the window process hung and was killed");
  REQUIRE_MESSAGE(WIFEXITED(status), "the window process died from signal ", WTERMSIG(status));
  CHECK(WEXITSTATUS(status) == 0);

  std::string error;
  const Image first = readPng(before, &error);
  REQUIRE_MESSAGE(error.empty(), error);
  const Image second = readPng(after, &error);
  REQUIRE_MESSAGE(error.empty(), error);
  // The 3D area less the examiner viewer's side and bottom bars.
  CHECK(first.width > 200);
  CHECK(first.height > 300);
  const double share = foregroundShare(first, kBackground);
  CHECK(share > 0.003);  // a stick figure
  CHECK(share < 0.6);
  REQUIRE(second.width == first.width);
  REQUIRE(second.height == first.height);
  long changed = 0;
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < first.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(first.at(x, y)[c] - second.at(x, y)[c]) > 8) {
          ++changed;
          break;
        }
  CHECK(changed > 50);  // the forearm moved

  // The saved pose holds the elbow at -90 degrees about X (course skeleton: no limitOrientation).
  const test::LoadedModel model = test::loadModel(test::sourceDir() / "models/course_skeleton.x3d");
  Pose pose = restPose(model.humanoid);
  std::ifstream in(saved);
  REQUIRE(in);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(applyPoseJson(text, model.humanoid, pose, error));
  const int elbow = model.humanoid.findJoint("COUDE_G.");
  const Quat expected = quaternionFromAxisAngle(1, 0, 0, -1.5707963267948966);
  CHECK(pose.rotation[elbow].angularDistance(expected) < 1e-6);
}

}  // namespace hanim::viewer
