// hanim export / convert with a glTF output (.glb, .gltf, .vrm): the --json report against
// counts taken from the input file itself, the output policy (nothing written on error, exit
// codes 0 / 1 / 2) and the refused option combinations.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hanim_export_gltf_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

fs::path model(const char* name) { return hanim::test::sourceDir() / "models" / name; }

}  // namespace

TEST_CASE("hanim export IN -o OUT.glb --json writes a GLB and reports what it holds") {
  TempDir tmp;
  const fs::path out = tmp.path / "skinned.glb";
  const fs::path in = model("skinned_humanoid.x3d");
  auto r =
      runHanim("export " + shellQuote(in.string()) + " -o " + shellQuote(out.string()) + " --json");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // Joints: the HAnimJoint definitions of the file (USEs are not joints).
  CHECK(j["joints"] == countOf(readFile(in), "<HAnimJoint DEF="));
  CHECK(j["skins"] == 1);
  CHECK(j["format"] == "glb");
  CHECK(j["vertices"].get<int>() > 0);
  CHECK(j["animations"] == 0);
  CHECK(j["ok"] == true);
  CHECK(j.contains("warnings"));
  const std::string bytes = readFile(out);
  REQUIRE(bytes.size() > 12);
  CHECK(bytes.compare(0, 4, "glTF") == 0);
  CHECK(j["bytes"] == bytes.size());
}

TEST_CASE("hanim export to .gltf embeds the buffers; convert IN OUT.glb writes the same GLB") {
  TempDir tmp;
  const fs::path in = model("loa2_humanoid.x3d");
  const fs::path gltf = tmp.path / "loa2.gltf", glb = tmp.path / "loa2.glb",
                 viaExport = tmp.path / "loa2_export.glb";
  REQUIRE(
      runHanim("export " + shellQuote(in.string()) + " -o " + shellQuote(gltf.string())).exitCode ==
      0);
  const nlohmann::json j = nlohmann::json::parse(readFile(gltf));
  CHECK(j["asset"]["version"] == "2.0");
  CHECK(j["buffers"][0]["uri"].get<std::string>().starts_with("data:"));
  CHECK(runHanim("convert " + shellQuote(in.string()) + " " + shellQuote(glb.string())).exitCode ==
        0);
  CHECK(runHanim("export " + shellQuote(in.string()) + " -o " + shellQuote(viaExport.string()))
            .exitCode == 0);
  CHECK(readFile(glb) == readFile(viaExport));
}

TEST_CASE("hanim export to .vrm reports the VRM bones, and --vrm0 the 0.x format") {
  TempDir tmp;
  const fs::path in = model("loa2_humanoid.x3d");
  auto r = runHanim("export " + shellQuote(in.string()) + " -o " +
                    shellQuote((tmp.path / "a.vrm").string()) + " --json");
  REQUIRE(r.exitCode == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["format"] == "vrm1");
  CHECK(j["missingVrmBones"].empty());
  CHECK(j["vrmBones"].size() >= 15);
  r = runHanim("export " + shellQuote(in.string()) + " -o " +
               shellQuote((tmp.path / "b.vrm").string()) + " --vrm0 --json");
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(r.out)["format"] == "vrm0");
}

TEST_CASE("glTF outputs: refused options, an existing output, an unreadable input write nothing") {
  TempDir tmp;
  const std::string in = shellQuote(model("loa1_humanoid.x3d").string());
  const fs::path out = tmp.path / "x.glb";
  auto r = runHanim("export " + in + " -o " + shellQuote(out.string()) + " --html");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--html") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  r = runHanim("export " + in + " -o " + shellQuote(out.string()) + " --vrm0");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--vrm0 needs a .vrm output") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  r = runHanim("export " + shellQuote((tmp.path / "missing.x3d").string()) + " -o " +
               shellQuote(out.string()));
  CHECK(r.exitCode == 2);
  CHECK_FALSE(fs::exists(out));

  std::ofstream(out) << "keep";
  r = runHanim("export " + in + " -o " + shellQuote(out.string()));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("--force") != std::string::npos);
  CHECK(readFile(out) == "keep");
  CHECK(runHanim("export " + in + " -o " + shellQuote(out.string()) + " --force").exitCode == 0);
  CHECK(readFile(out).compare(0, 4, "glTF") == 0);
  // No temporary files left beside the output.
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path)) files += e.is_regular_file();
  CHECK(files == 1);
}

TEST_CASE("hanim export --help names the glTF outputs") {
  auto r = runHanim("export --help");
  CHECK(r.exitCode == 0);
  CHECK(r.out.find(".glb") != std::string::npos);
  CHECK(r.out.find("--vrm0") != std::string::npos);
}
