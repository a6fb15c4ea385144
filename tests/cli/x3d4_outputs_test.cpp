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
#include "tests/support/xmllint.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

using hanim::test::countOf;
using hanim::test::haveXmllint;
using hanim::test::slurp;
using hanim::test::validateX3d4;

struct TempDir : hanim::test::ScratchDir {
  TempDir() : ScratchDir("hanim_x3d4_out") {}
};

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
    CHECK(countOf(text, "containerField='joints'/>") == static_cast<std::size_t>(job.joints));
    CHECK(countOf(text, "<HAnimJoint DEF=") == static_cast<std::size_t>(job.joints));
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
  auto [ok, log] = validateX3d4(outs, tmp.path);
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
