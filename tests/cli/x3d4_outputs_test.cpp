// The X3D 4 outputs of hanim animate, edit and import-bvh get the web-export rewrites of hanim
// export (cli/x3d4_output.h): checked with the X3D 4.0 XML Schema (xmllint, an independent
// validator) on corpus humanoids whose own files break it (an HAnimSite directly under a
// joint, an empty joints list), and on what the files hold. Loading them in X_ITE, with its
// joint centres against `hanim sample`, is web/browser/test/xite_exports.js.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hanim_x3d4_out_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path schema() { return hanim::test::sharedDir() / "reference" / "x3d-schema" / "x3d-4.0.xsd"; }

bool haveXmllint() {
  return std::system("command -v xmllint >/dev/null 2>&1") == 0 && fs::exists(schema());
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// xmllint's verdict on each file (one run), and everything it said.
std::pair<std::map<std::string, bool>, std::string> validate(const std::vector<fs::path>& files,
                                                             const fs::path& dir) {
  std::map<std::string, bool> ok;
  fs::path log = dir / "xmllint.log";
  std::string cmd = "xmllint --noout --nonet --schema " + shellQuote(schema().string());
  for (const fs::path& f : files) cmd += " " + shellQuote(f.string());
  cmd += " >" + shellQuote(log.string()) + " 2>&1";
  (void)std::system(cmd.c_str());
  std::string all = slurp(log);
  std::stringstream in(all);
  for (std::string line; std::getline(in, line);) {
    for (const fs::path& f : files) {
      if (line == f.string() + " validates") ok[f.string()] = true;
      if (line == f.string() + " fails to validate") ok[f.string()] = false;
    }
  }
  return {ok, all};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string model(const std::string& name) {
  return (hanim::test::sourceDir() / "models" / name).string();
}
std::string external(const std::string& rel) { return hanim::test::external(rel).string(); }

struct Job {
  std::string name, args;  // args without -o OUT --json
  int joints;              // joints of the humanoid written
};

}  // namespace

TEST_CASE("animate edit and import-bvh write X3D 4 the X3D 4.0 schema accepts") {
  if (!haveXmllint() || !hanim::test::haveShared()) {
    MESSAGE("skipped: xmllint, the schema or ../shared/models/external missing");
    return;
  }
  TempDir tmp;
  const std::string joe = shellQuote(external("hanimutilitykit/JoeHAnimKick1a.x3d"));
  const std::string walk = shellQuote(model("loa1_walk.keys.json"));
  const std::string bvh = shellQuote(external("pybvh/cmu_12_01_walk.bvh"));
  // JoeHAnimKick1a: HAnimSite under the root joint (no segment), HAnimHumanoid version='';
  // Annex B Jin: an empty joints field. Both fail the schema or X_ITE as they are.
  const std::vector<Job> jobs = {
      {"animate_joe", "animate " + joe + " " + walk, 89},
      {"animate_jin_motion",
       "animate " + shellQuote(external("x3dschema/KoreanCharacterMotionAnnexB01Jin.x3d")) + " " +
           walk + " --motion",
       18},
      {"edit_joe", "edit " + joe + " --constrain l_ankle:plant", 89},
      {"bvh_onto_joe",
       "import-bvh " + bvh + " --fps 30 --onto " +
           shellQuote(external("hanimutilitykit/JoeDemo5JoeSkin5.x3d")),
       89},
      {"bvh_own", "import-bvh " + bvh + " --fps 30", 31},
  };
  std::vector<fs::path> outs;
  for (const Job& job : jobs) {
    fs::path out = tmp.path / (job.name + ".x3d");
    auto r = runHanim(job.args + " -o " + shellQuote(out.string()) + " --json");
    INFO(job.name << "\n" << r.err.substr(0, 2000));
    REQUIRE(r.exitCode == 0);
    nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["x3d4_export"] == true);
    std::string text = slurp(out);
    CHECK(text.find("version='4.0'") != std::string::npos);
    // Every joint listed once in `joints` (X_ITE drives skin and motions from that list only).
    CHECK(count(text, "containerField='joints'/>") == static_cast<std::size_t>(job.joints));
    CHECK(count(text, "<HAnimJoint DEF=") == static_cast<std::size_t>(job.joints));
    CHECK(text.find("<component name='HAnim'") != std::string::npos);
    // HAnim 2.0 is the only version X3D 4 allows, and its default: not written.
    CHECK(text.find("<HAnimHumanoid DEF='JoeHuman' version=") == std::string::npos);
    if (job.name.find("motion") != std::string::npos || job.name.starts_with("bvh")) {
      CHECK(text.find("containerField='motions'") != std::string::npos);
      CHECK(text.find("<component name='HAnim' level='2'/>") != std::string::npos);
    }
    if (job.name.find("joe") != std::string::npos) {
      // RootFront sat directly under the root joint; now in a segment made for it.
      CHECK((r.err + r.out).find("directly under HAnimJoint") != std::string::npos);
      CHECK(text.find("_sites'") != std::string::npos);
    }
    // The motion's joints are all listed now: no stale warning about the list.
    CHECK((r.err + r.out).find("motion-write-joints-field") == std::string::npos);
    CHECK((r.err + r.out).find("which the humanoid's joints field does not list") ==
          std::string::npos);
    outs.push_back(out);
  }
  auto [ok, log] = validate(outs, tmp.path);
  INFO(log.substr(0, 4000));
  for (const fs::path& f : outs) CHECK_MESSAGE(ok[f.string()], f.string());
}

TEST_CASE("animate and import-bvh leave X3D 3 and VRML97 outputs as they are") {
  TempDir tmp;
  // The course skeleton is an H-Anim 1.1 PROTO humanoid: interpolators, no rewrites.
  fs::path wrl = tmp.path / "wave.wrl";
  auto r = runHanim("animate " + shellQuote(model("course_skeleton.wrl")) + " " +
                    shellQuote(model("course_wave.keys.json")) + " -o " + shellQuote(wrl.string()) +
                    " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["x3d4_export"] == false);
  fs::path x3d = tmp.path / "wave.x3d";  // VRML97 scene written as X3D: version 3.3
  r = runHanim("animate " + shellQuote(model("course_skeleton.wrl")) + " " +
               shellQuote(model("course_wave.keys.json")) + " -o " + shellQuote(x3d.string()) +
               " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["x3d4_export"] == false);
  CHECK(slurp(x3d).find("version='3.3'") != std::string::npos);
  // Our own skeleton from a BVH is X3D 4.0, also in the classic encoding.
  fs::path x3dv = tmp.path / "own.x3dv";
  std::string bvh = hanim::test::haveShared() ? external("pybvh/rotation_first_root.bvh") : "";
  if (bvh.empty() || !fs::exists(bvh)) return;
  r = runHanim("import-bvh " + shellQuote(bvh) + " -o " + shellQuote(x3dv.string()) + " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["x3d4_export"] == true);
  std::string text = slurp(x3dv);
  CHECK(text.find("#X3D V4.0 utf8\nPROFILE Interchange\nCOMPONENT HAnim:2\n") == 0);
  CHECK(text.find("joints [") != std::string::npos);
}
