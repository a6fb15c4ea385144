// `hanim render` and `hanim view` as users run them (the program itself, with no DISPLAY for
// render). Skipped when the hanim program has not been built.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.h"
#include "viewer/image_stats.h"
#include "viewer/png_file.h"

namespace hanim::viewer {
namespace {

const Color kBackground{0.93f, 0.93f, 0.95f};  // HumanoidRenderOptions' default

bool haveCli() {
  if (std::filesystem::exists(HANIM_CLI)) return true;
  MESSAGE("the hanim program is not built: command test skipped");
  return false;
}

std::string outPath(const std::string& name) {
  const auto dir = std::filesystem::path(HANIM_BINARY_DIR) / "test_output" / "viewer";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST_CASE("hanim render writes a PNG of the size asked for, with no display") {
  if (!haveCli()) return;
  const std::string out = outPath("cli_render.png");
  std::filesystem::remove(out);
  const test::CommandResult r =
      test::runHanim("render models/loa1_humanoid.x3d -o " + test::shellQuote(out) +
                     " --size 120x160 --camera side");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::string error;
  const Image image = readPng(out, &error);
  REQUIRE_MESSAGE(error.empty(), error);
  CHECK(image.width == 120);
  CHECK(image.height == 160);
  CHECK(foregroundShare(image, kBackground) > 0.005);
}

TEST_CASE("hanim render --pose bends the elbow: the picture widens on the figure's left") {
  if (!haveCli()) return;
  const std::string pose = outPath("cli_elbow.json");
  // +90 degrees about Z swings the left forearm out to +X: the right of a front picture.
  std::ofstream(pose) << R"({"rotations": {"l_elbow": [0, 0, 1, 1.5707963]}})";
  const std::string rest = outPath("cli_rest.png"), bent = outPath("cli_bent.png");
  const std::string common = " --size 300x400 --camera viewpoint --skeleton";
  REQUIRE(test::runHanim("render models/course_skeleton.wrl -o " + rest + common).exitCode == 0);
  const test::CommandResult r =
      test::runHanim("render models/course_skeleton.wrl -o " + bent + common + " --pose " + pose);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const PixelBox a = foregroundBox(readPng(rest), kBackground);
  const PixelBox b = foregroundBox(readPng(bent), kBackground);
  CHECK(b.xmax > a.xmax + 10);
  CHECK(std::abs(b.xmin - a.xmin) <= 2);
}

TEST_CASE("hanim render refuses bad options and unsupported animation options with exit 2") {
  if (!haveCli()) return;
  const std::string out = outPath("cli_refused.png");
  CHECK(test::runHanim("render models/loa1_humanoid.x3d -o " + out + " --size 12").exitCode == 2);
  CHECK(test::runHanim("render models/loa1_humanoid.x3d -o " + out + " --camera back").exitCode ==
        2);
  const test::CommandResult t =
      test::runHanim("render models/loa1_humanoid.x3d -o " + out + " --time 1.5");
  CHECK(t.exitCode == 2);
  CHECK(t.err.find("not yet supported") != std::string::npos);
  CHECK(test::runHanim("render models/loa1_humanoid.x3d -o " + out + " --pose /nonexistent.json")
            .exitCode == 2);
  CHECK(test::runHanim("render /nonexistent.x3d -o " + out).exitCode == 2);
}

TEST_CASE("hanim view without a display says so instead of aborting") {
  if (!haveCli()) return;
  // runHanim inherits the environment: with a display this would open a real window.
  if (std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY")) return;
  const test::CommandResult r = test::runHanim("view models/loa1_humanoid.x3d");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("display") != std::string::npos);
}

}  // namespace hanim::viewer
