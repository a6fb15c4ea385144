// hanim info and hanim convert, run as a user would run them.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

std::string model(const std::string& name) {
  return (hanim::test::sourceDir() / "models" / name).string();
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hanim_cli_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST_CASE("every verb answers --help with exit 0") {
  for (const char* verb : {"info", "convert"}) {
    auto r = runHanim(std::string(verb) + " --help");
    CHECK_MESSAGE(r.exitCode == 0, verb);
    CHECK(r.out.find(verb) != std::string::npos);
  }
  CHECK(runHanim("--help").exitCode == 0);
  CHECK(runHanim("no-such-verb").exitCode == 2);
}

TEST_CASE("hanim info --json counts node definitions, PROTO instances under the PROTO's name") {
  // The course skeleton: 24 joints written as instances of PROTO Joint, all but HANCHE G./D.
  // with one Segment; the joints/segments lists are USEs and do not count.
  auto r = runHanim("info --json " + shellQuote(model("course_skeleton.wrl")));
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["encoding"] == "VRML97");
  CHECK(j["node_counts"]["Joint"] == 24);
  CHECK(j["node_counts"]["Segment"] == 22);
  CHECK(j["node_counts"]["Humanoid"] == 1);
  // Nodes inside PROTO bodies are not counted: the Joint PROTO's body is one Transform, and the
  // scene's own Transforms are the 22 segment geometry holders.
  CHECK(j["node_counts"]["Transform"] == 22);
  CHECK(j["protos"] == 3);
  CHECK(j["routes"] == 0);
}

TEST_CASE("hanim info on corpus files matches SOURCES.md") {
  if (!hanim::test::haveShared()) return;
  auto nancy = runHanim("info --json " +
                        shellQuote(hanim::test::external("freewrl/nancy_h-anim.wrl").string()));
  REQUIRE_MESSAGE(nancy.exitCode == 0, nancy.err);
  auto j = nlohmann::json::parse(nancy.out);
  CHECK(j["node_counts"]["Joint"] == 17);
  CHECK(j["node_counts"]["Segment"] == 16);
  CHECK(j["node_counts"]["TimeSensor"] == 4);
  CHECK(j["node_counts"]["OrientationInterpolator"] == 68);
  CHECK(j["node_counts"]["PositionInterpolator"] == 4);
  auto jin = runHanim("info --json " +
                      shellQuote(hanim::test::external("mccf/JinLOA4Animated.x3d").string()));
  REQUIRE_MESSAGE(jin.exitCode == 0, jin.err);
  auto k = nlohmann::json::parse(jin.out);
  CHECK(k["encoding"] == "X3D XML");
  CHECK(k["node_counts"]["HAnimJoint"] == 146);
  CHECK(k["node_counts"]["TimeSensor"] == 8);
  CHECK(k["node_counts"]["OrientationInterpolator"] == 1168);
  // gzip behind a .wrl name
  auto gunner =
      runHanim("info --json " + shellQuote(hanim::test::external("freewrl/gunner.wrl").string()));
  REQUIRE_MESSAGE(gunner.exitCode == 0, gunner.err);
  CHECK(nlohmann::json::parse(gunner.out)["node_counts"]["Joint"] == 41);
}

TEST_CASE("hanim info reports bad input as file:line:column with exit 1, unreadable input with 2") {
  std::string bad = "#VRML V2.0 utf8\nShape { apperance Appearance { } }\n";
  auto r = runHanim("info -", &bad);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("-:2:9: error:") != std::string::npos);
  auto missing = runHanim("info /nonexistent/file.wrl");
  CHECK(missing.exitCode == 2);
  CHECK(missing.err.find("/nonexistent/file.wrl") != std::string::npos);
}

TEST_CASE("hanim convert writes the encoding of the output name, and refuses to overwrite") {
  TempDir t;
  std::string out = (t.path / "course.x3d").string();
  auto r = runHanim("convert " + shellQuote(model("course_skeleton.wrl")) + " " + shellQuote(out));
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  auto info = runHanim("info --json " + shellQuote(out));
  REQUIRE_MESSAGE(info.exitCode == 0, info.err);
  auto j = nlohmann::json::parse(info.out);
  CHECK(j["encoding"] == "X3D XML");
  CHECK(j["node_counts"]["Joint"] == 24);
  // Exists now: no overwrite without --force, and the file is left as it was.
  auto before = fs::file_size(out);
  auto again =
      runHanim("convert " + shellQuote(model("course_skeleton.wrl")) + " " + shellQuote(out));
  CHECK(again.exitCode == 1);
  CHECK(fs::file_size(out) == before);
  CHECK(runHanim("convert --force " + shellQuote(model("course_skeleton.wrl")) + " " +
                 shellQuote(out))
            .exitCode == 0);
  // stdin to stdout
  std::string text = "#VRML V2.0 utf8\nTransform { translation 1 2 3 }\n";
  auto piped = runHanim("convert - - --to x3dv", &text);
  CHECK(piped.exitCode == 0);
  CHECK(piped.out.find("#X3D V3.3 utf8") == 0);
  CHECK(piped.out.find("translation 1 2 3") != std::string::npos);
  // A file with errors is not converted and leaves no output.
  std::string bad = "#VRML V2.0 utf8\nTransform { translation 1 2 }\n";
  std::string badOut = (t.path / "bad.x3d").string();
  CHECK(runHanim("convert - " + shellQuote(badOut), &bad).exitCode == 1);
  CHECK_FALSE(fs::exists(badOut));
}

TEST_CASE("hanim convert adds the component statements the header lacks, with a located note") {
  TempDir t;
  // A VRML97 course skeleton has PROTO joints only: nothing to add.
  auto plain = runHanim("convert " + shellQuote(model("course_skeleton.wrl")) + " " +
                        shellQuote((t.path / "c.x3d").string()));
  REQUIRE(plain.exitCode == 0);
  CHECK(plain.err.find("component-added") == std::string::npos);
  CHECK(plain.err.find("COMPONENT") == std::string::npos);

  fs::path castle = hanim::test::external("castle-engine-demo-models/hanim_transforms.x3dv");
  if (!fs::exists(castle)) {
    MESSAGE("skipped: ../shared/models/external missing");
    return;
  }
  // Castle's file has HAnim nodes and an Inline under profile Interchange, no COMPONENT.
  std::string out = (t.path / "castle.x3d").string();
  auto r = runHanim("convert " + shellQuote(castle.string()) + " " + shellQuote(out));
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  // HAnimHumanoid is on line 9, the Inline on line 68 of the input.
  CHECK(r.err.find("hanim_transforms.x3dv:9:1: note: HAnimHumanoid needs HAnim level 1") !=
        std::string::npos);
  CHECK(r.err.find("COMPONENT H-Anim:1 added") != std::string::npos);
  CHECK(r.err.find("hanim_transforms.x3dv:68:1: note: Inline needs Networking level 2") !=
        std::string::npos);
  auto info = runHanim("info --json " + shellQuote(out));
  REQUIRE_MESSAGE(info.exitCode == 0, info.err);
  auto j = nlohmann::json::parse(info.out);
  CHECK(j["profile"] == "Interchange");
  CHECK(j["version"] == "3.2");
  CHECK(j["components"].dump().find("H-Anim") != std::string::npos);
  CHECK(j["components"].dump().find("Networking") != std::string::npos);
}

// The readers refuse URLs that leave the model's folder; --allow-outside-folder, before or
// after the verb, lets them through for every file the verb reads.
TEST_CASE(
    "hanim reads an EXTERNPROTO outside the model's folder only with --allow-outside-folder") {
  TempDir t;
  fs::create_directories(t.path / "model");
  fs::create_directories(t.path / "protos");
  {
    std::ofstream(t.path / "protos" / "thing.wrl")
        << "#VRML V2.0 utf8\nPROTO Thing [ field SFFloat size 1 ] { Group { } }\n";
    std::ofstream(t.path / "model" / "scene.wrl")
        << "#VRML V2.0 utf8\nEXTERNPROTO Thing [ field SFFloat size ] \"../protos/thing.wrl\"\n"
           "Thing { }\n";
  }
  const std::string scene = shellQuote((t.path / "model" / "scene.wrl").string());
  const auto refused = runHanim("info " + scene);
  CHECK(refused.exitCode == 0);  // a warning: the instance is kept, unexpanded
  CHECK(refused.err.find("scene.wrl:2:1: warning: EXTERNPROTO 'Thing' not resolved: URL "
                         "'../protos/thing.wrl' leaves the model's folder and is refused") !=
        std::string::npos);
  for (const std::string& args :
       {"info --allow-outside-folder " + scene, "--allow-outside-folder info " + scene}) {
    CAPTURE(args);
    const auto allowed = runHanim(args);
    CHECK(allowed.exitCode == 0);
    CHECK(allowed.err.find("not resolved") == std::string::npos);
  }
}
