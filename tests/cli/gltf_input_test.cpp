// Verbs on glTF / GLB / VRM input, run as a user would run them: the joint name table
// (--print-map, --map), check's note on where names came from, sampling a glTF clip, and a
// broken file reported at its JSON pointer with exit 1.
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

fs::path gltfCorpus(const std::string& name) {
  return hanim::test::sharedDir() / "models" / "external-gltf" / name;
}

bool haveGltfCorpus() { return fs::exists(gltfCorpus("cool_loops.vrm")); }

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("hanim_cli_gltf_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("--print-map lists each glTF joint's H-Anim name and source; --map overrides") {
  if (!haveGltfCorpus()) {
    MESSAGE("skipped: ../shared/models/external-gltf is absent");
    return;
  }
  const std::string vrm = shellQuote(gltfCorpus("cool_loops.vrm").string());
  auto r = runHanim("info " + vrm + " --print-map");
  REQUIRE(r.exitCode == 0);
  // The VRM humanoid extension names the hips; the toe base is named by its Mixamo name only.
  CHECK(r.out.find("mixamorig:Hips humanoid_root  # vrm hips\n") != std::string::npos);
  CHECK(r.out.find("mixamorig:LeftToeBase l_metatarsophalangeal_2  # mixamo\n") !=
        std::string::npos);
  CHECK(r.out.find("mixamorig:HeadTop_End -  # none\n") != std::string::npos);
  // A user's table wins over the VRM bone.
  const fs::path map = scratch() / "names.txt";
  std::ofstream(map) << "# our own reading\nmixamorig:LeftToeBase l_tarsometatarsal_2\n";
  auto m = runHanim("info " + vrm + " --print-map --map " + shellQuote(map.string()));
  REQUIRE(m.exitCode == 0);
  CHECK(m.out.find("mixamorig:LeftToeBase l_tarsometatarsal_2  # user\n") != std::string::npos);
}

TEST_CASE("check says where a glTF humanoid's joint names came from") {
  if (!haveGltfCorpus()) {
    MESSAGE("skipped: ../shared/models/external-gltf is absent");
    return;
  }
  auto r = runHanim("check " + shellQuote(gltfCorpus("cool_loops.vrm").string()) + " --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::string note;
  for (const auto& f : j["files"][0]["humanoids"][0]["findings"])
    if (f["code"] == "gltf-joint-names") note = f["message"];
  // 50 VRM humanBones, 2 toe bases by their Mixamo names, 13 end bones kept as they are.
  CHECK(note == "glTF joints: 2 named from mixamo, 13 kept their node names, 50 named from vrm");
}

TEST_CASE("sample plays a glTF animation chosen by name") {
  if (!haveGltfCorpus()) {
    MESSAGE("skipped: ../shared/models/external-gltf is absent");
    return;
  }
  auto r = runHanim("sample " + shellQuote(gltfCorpus("Fox.glb").string()) +
                    " --clip Walk --time 0.3 --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["humanoids"].size() == 1);
  CHECK(j["humanoids"][0]["clips"][0]["name"] == "Walk");
  CHECK(j["humanoids"][0]["joints"].size() == 24);
}

TEST_CASE("a broken glTF is an error at its JSON pointer, line and column, exit 1") {
  const fs::path bad = scratch() / "bad.gltf";
  std::ofstream(bad) << R"({
  "asset": {"version": "2.0"},
  "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
  "bufferViews": [{"buffer": 0, "byteLength": 4}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "nodes": [{"mesh": 0}]
})";
  auto r = runHanim("info " + shellQuote(bad.string()));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find(bad.string() + ":5:") != std::string::npos);
  CHECK(r.err.find("error: /accessors/0/count: 3 elements of 12 bytes") != std::string::npos);
}

TEST_CASE("the verbs that take a scene take a VRM avatar") {
  if (!haveGltfCorpus()) {
    MESSAGE("skipped: ../shared/models/external-gltf is absent");
    return;
  }
  const std::string vrm = shellQuote(gltfCorpus("cool_loops.vrm").string());
  const fs::path out = scratch();
  const std::string keys =
      shellQuote((hanim::test::sourceDir() / "models/loa1_walk.keys.json").string());
  const std::string bvh =
      shellQuote((hanim::test::sharedDir() / "models/external/pybvh/cmu_12_01_walk.bvh").string());
  const std::string o = " --force -o " + shellQuote(out.string()) + "/";
  for (const std::string& args :
       {"fk " + vrm + " --json", "check " + vrm,
        "reach " + vrm +
            " --effector r_radiocarpal --target 0.3,1.2,0.3 --fix "
            "l_talocrural r_talocrural",
        "animate " + vrm + " " + keys + o + "animate.x3d",
        "edit " + vrm + " --keys " + keys + " --walk" + o + "edit.x3d",
        "import-bvh " + bvh + " --onto " + vrm + o + "bvh.x3d", "upgrade " + vrm + o + "up.x3d",
        "export " + vrm + o + "export.x3d", "export " + vrm + o + "export.glb",
        "render " + vrm + " --size 160x120" + o + "render.png"}) {
    CAPTURE(args);
    auto r = runHanim(args);
    CAPTURE(r.err);
    CHECK(r.exitCode == 0);
  }
  for (const char* f :
       {"animate.x3d", "edit.x3d", "bvh.x3d", "up.x3d", "export.x3d", "export.glb", "render.png"})
    CHECK_MESSAGE(fs::file_size(out / f) > 1000, f);
}
