// hanim import-bvh, run as a user would: outputs, reports, errors, and X_ITE loading the
// results (skipped without node and web/xite/node_modules).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("hanim_import_bvh_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string q(const fs::path& p) { return shellQuote(p.string()); }

fs::path walk() { return hanim::test::external("pybvh/cmu_12_01_walk.bvh"); }
fs::path loa1() { return hanim::test::sourceDir() / "models/loa1_humanoid.x3d"; }

fs::path writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr const char* kSmall = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftUpLeg
  {
    OFFSET 10 -10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -80 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.1
0 90 0 0 0 0 0 0 0
0 90 10 0 0 0 30 0 0
)";

bool haveXite() {
  return std::system("command -v node >/dev/null 2>&1") == 0 &&
         fs::exists(hanim::test::sourceDir() / "web/xite/node_modules/x_ite-node");
}

}  // namespace

TEST_CASE("import-bvh builds a skeleton with an HAnimMotion and reports it as JSON") {
  const fs::path dir = tempDir();
  const fs::path bvh = writeText(dir / "small.bvh", kSmall);
  const fs::path out = dir / "small.x3d";
  auto r = runHanim("import-bvh " + q(bvh) + " --units cm -o " + q(out) + " -f --json");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["frames"] == 2);
  CHECK(j["form"] == "HAnimMotion");
  CHECK(j["units"]["metres_per_unit"] == 0.01);
  CHECK(j["mapping"][1]["joint"] == "l_hip");
  const std::string text = slurp(out);
  CHECK(text.find("<HAnimMotion") != std::string::npos);
  CHECK(text.find("channels='6 Xposition Yposition Zposition Zrotation Xrotation Yrotation 3 "
                  "Zrotation Xrotation Yrotation'") != std::string::npos);
  // Positions in metres: the second frame's root is 0.9 m high and 0.1 m forward.
  CHECK(text.find("0 0.9 0.1 0 0 0 30 0 0") != std::string::npos);
  // `hanim sample` plays it: at 0.1 s the left hip is turned 30° about Z (its first channel).
  auto s = runHanim("sample " + q(out) + " --time 0.1 --json");
  REQUIRE(s.exitCode == 0);
  const nlohmann::json sj = nlohmann::json::parse(s.out);
  const nlohmann::json& hip = sj["humanoids"][0]["joints"][1];
  CHECK(hip["name"] == "l_hip");
  CHECK(hip["rotation"][2].get<double>() == doctest::Approx(1));
  CHECK(hip["rotation"][3].get<double>() == doctest::Approx(30 * 3.14159265358979 / 180));
  // Interpolators instead, and classic VRML (interpolators by default there).
  CHECK(runHanim("import-bvh " + q(bvh) + " --interpolators -o " + q(dir / "i.x3dv") + " -f")
            .exitCode == 0);
  CHECK(slurp(dir / "i.x3dv").find("OrientationInterpolator") != std::string::npos);
  CHECK(runHanim("import-bvh " + q(bvh) + " -o " + q(dir / "i.wrl") + " -f").exitCode == 0);
  CHECK(slurp(dir / "i.wrl").find("OrientationInterpolator") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("import-bvh refuses to overwrite without --force and needs -o") {
  const fs::path dir = tempDir();
  const fs::path bvh = writeText(dir / "small.bvh", kSmall);
  const fs::path out = writeText(dir / "there.x3d", "keep");
  auto r = runHanim("import-bvh " + q(bvh) + " -o " + q(out));
  CHECK(r.exitCode != 0);
  CHECK(slurp(out) == "keep");
  CHECK(runHanim("import-bvh " + q(bvh)).exitCode == 2);
  fs::remove_all(dir);
}

TEST_CASE("a malformed BVH gives file:line:column errors and a nonzero exit") {
  const fs::path dir = tempDir();
  std::string bad = kSmall;
  bad.replace(bad.find("CHANNELS 3 Zrotation"), 20, "CHANNELS 3 Qrotation");
  const fs::path bvh = writeText(dir / "bad.bvh", bad);
  auto r = runHanim("import-bvh " + q(bvh) + " -o " + q(dir / "o.x3d"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find(bvh.string() + ":9:16: error:") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "o.x3d"));
  CHECK(runHanim("import-bvh " + q(dir / "missing.bvh") + " -o " + q(dir / "o.x3d")).exitCode == 2);
  fs::remove_all(dir);
}

TEST_CASE("--print-map shows the table and --map overrides it, with located errors") {
  const fs::path dir = tempDir();
  const fs::path bvh = writeText(dir / "small.bvh", kSmall);
  auto r = runHanim("import-bvh " + q(bvh) + " --print-map");
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("Hips humanoid_root\n") != std::string::npos);
  CHECK(r.out.find("LeftUpLeg l_hip\n") != std::string::npos);
  const fs::path map = writeText(dir / "map.json", "{\"LeftUpLeg\": \"r_hip\"}");
  r = runHanim("import-bvh " + q(bvh) + " --map " + q(map) + " --print-map");
  CHECK(r.out.find("LeftUpLeg r_hip\n") != std::string::npos);
  const fs::path bad = writeText(dir / "bad.txt", "Hips humanoid_root\nLeftUpLeg\n");
  r = runHanim("import-bvh " + q(bvh) + " --map " + q(bad) + " -o " + q(dir / "o.x3d"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find(bad.string() + ":2:1: error: missing the H-Anim name") != std::string::npos);
  const fs::path badJson = writeText(dir / "bad.json", "{\n  \"Hips\": 3\n}");
  r = runHanim("import-bvh " + q(bvh) + " --map " + q(badJson) + " -o " + q(dir / "o.x3d"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find(badJson.string() + ":2:3: error:") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the CMU walk imports, onto LOA 1 too, and X_ITE loads both with no error") {
  if (!fs::exists(walk())) {
    MESSAGE("../shared/models/external is absent: skipped");
    return;
  }
  const fs::path dir = tempDir();
  const fs::path own = dir / "walk.x3d", onto = dir / "walk_loa1.x3d", interp = dir / "walk_i.x3d";
  auto a = runHanim("import-bvh " + q(walk()) + " -o " + q(own) + " --json");
  REQUIRE(a.exitCode == 0);
  CHECK(nlohmann::json::parse(a.out)["units"]["name"] == "cmu");
  auto b = runHanim("import-bvh " + q(walk()) + " --onto " + q(loa1()) + " -o " + q(onto) +
                    " --json --progress");
  INFO(b.err);
  REQUIRE(b.exitCode == 0);
  const nlohmann::json bj = nlohmann::json::parse(b.out);
  CHECK(bj["scale"].get<double>() == doctest::Approx(0.0618).epsilon(0.01));
  CHECK(b.err.find("import-bvh [") != std::string::npos);  // the bar, asked for
  auto c = runHanim("import-bvh " + q(walk()) + " --onto " + q(loa1()) +
                    " --interpolators --fps 30 -o " + q(interp));
  REQUIRE(c.exitCode == 0);
  // The retargeted file keeps the model and plays: the root is 4 m further at the end.
  auto s0 = runHanim("sample " + q(onto) + " --time 0 --json");
  auto s1 = runHanim("sample " + q(onto) + " --time 4.35 --json");
  REQUIRE(s0.exitCode == 0);
  REQUIRE(s1.exitCode == 0);
  const double z0 = nlohmann::json::parse(s0.out)["humanoids"][0]["joints"][0]["position"][2];
  const double z1 = nlohmann::json::parse(s1.out)["humanoids"][0]["joints"][0]["position"][2];
  CHECK(z1 - z0 > 4.0);

  if (!haveXite()) {
    MESSAGE("node or web/xite/node_modules is missing (run scripts/setup-web): X_ITE skipped");
  } else {
    // X_ITE's joint centres at 1.3 s against `hanim sample` (float32 in X_ITE: 1e-4 m).
    const std::string cmd = "node " + q(hanim::test::sourceDir() / "web/xite/inspect.js") +
                            " --time 1.3 " + q(own) + " " + q(onto) + " " + q(interp) +
                            " 2>/dev/null";
    const fs::path outputs[] = {own, onto, interp};
    FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p);
    std::string text;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    ::pclose(p);
    std::istringstream lines(text);
    int files = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      const nlohmann::json x = nlohmann::json::parse(line, nullptr, false);
      INFO(line.substr(0, 400));
      CHECK(x.value("ok", false));
      CHECK(x["errors"].size() == 0);
      CHECK(x["humanoids"].size() == 1);
      if (files < 3) {
        auto ours = runHanim("sample " + q(outputs[files]) + " --time 1.3 --json");
        REQUIRE(ours.exitCode == 0);
        std::map<std::string, nlohmann::json> byName;
        const nlohmann::json sampled = nlohmann::json::parse(ours.out);
        for (const auto& jj : sampled["humanoids"][0]["joints"])
          byName[jj["name"]] = jj["position"];
        double worst = 0;
        int compared = 0;
        for (const auto& xj : x["poses"][0]["humanoids"][0]["joints"]) {
          auto it = byName.find(xj.value("name", ""));
          if (it == byName.end() || !xj.contains("centerWorld")) continue;
          for (int k = 0; k < 3; ++k)
            worst = std::max(
                worst, std::abs(xj["centerWorld"][k].get<double>() - it->second[k].get<double>()));
          ++compared;
        }
        MESSAGE(outputs[files].filename().string()
                << ": " << compared << " joints, worst " << worst << " m from X_ITE at 1.3 s");
        CHECK(compared > 0);
        CHECK(compared == static_cast<int>(byName.size()));
        CHECK(worst < 1e-4);
      }
      ++files;
    }
    CHECK(files == 3);
  }
  fs::remove_all(dir);
}
