// VRM outputs as a VRM application reads them: three-vrm (web/gltf/three_sample.js) finds every
// required VRM humanoid bone in `hanim export … -o X.vrm` (VRM 1.0) and `--vrm0` (VRM 0.x) of the
// bundled LOA 1+ models, each on the node of the H-Anim joint it stands for.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <set>

#include "gltf/bone_names.h"
#include "tests/gltf/web_gltf_run.h"

namespace fs = std::filesystem;

TEST_CASE("three-vrm finds every required humanoid bone in our VRM 1.0 and 0.x outputs") {
  if (!hanim::test::haveWebGltf("@pixiv/three-vrm")) {
    MESSAGE("skipped: web/gltf's three-vrm is not installed (scripts/setup-web)");
    return;
  }
  const fs::path out = fs::temp_directory_path() / ("hanim_vrm_out_" + std::to_string(::getpid()));
  fs::create_directories(out);
  for (const char* model : {"loa1_humanoid.x3d", "loa2_humanoid.x3d", "skinned_humanoid.x3d"})
    for (const bool vrm0 : {false, true}) {
      CAPTURE(model);
      CAPTURE(vrm0);
      const fs::path in = hanim::test::sourceDir() / "models" / model;
      const fs::path vrm = out / (fs::path(model).stem().string() + (vrm0 ? "_0.vrm" : "_1.vrm"));
      const auto r = hanim::test::runHanim("export " + hanim::test::shellQuote(in.string()) +
                                           " -o " + hanim::test::shellQuote(vrm.string()) +
                                           " --force" + (vrm0 ? " --vrm0" : ""));
      CAPTURE(r.err);
      REQUIRE(r.exitCode == 0);
      const nlohmann::json j = hanim::test::threeSample(vrm, {0});
      REQUIRE(j.is_object());
      REQUIRE(j["vrm"].is_object());
      CHECK(j["vrm"]["version"] == (vrm0 ? "0" : "1"));
      std::set<std::string> found;
      for (const auto& [bone, node] : j["vrm"]["humanBones"].items()) found.insert(bone);
      for (std::string_view bone : hanim::gltf::requiredVrmBones()) {
        CAPTURE(bone);
        CHECK(found.count(std::string(bone)) == 1);
      }
      // Each bone sits on the node named after the joint it stands for (three.js drops
      // characters such as ':' from names, none of which H-Anim names have).
      std::map<int, std::string> nodeNames;
      for (const auto& jt : j["times"][0]["joints"])
        nodeNames[jt["node"].get<int>()] = jt["name"].get<std::string>();
      int named = 0;
      for (const auto& [bone, node] : j["vrm"]["humanBones"].items()) {
        auto it = nodeNames.find(node.get<int>());
        if (it == nodeNames.end()) continue;
        CHECK(hanim::gltf::vrmBoneForHanimJoint(it->second) == bone);
        ++named;
      }
      CHECK(named >= 15);
    }
}
