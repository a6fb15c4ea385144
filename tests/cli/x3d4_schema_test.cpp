// hanim export writes what the X3D 4.0 XML Schema accepts (xmllint, an independent validator)
// from third-party files whose own content X3D 4.0 does not allow: a vendor field (H3D's
// FontStyle.renderType), an X3D 3 field type (CADLayer.visible as MFBool), one DEF name in a
// PROTO body and on an instance (one ID space in XML), Viewpoints and Groups where a humanoid
// holds only HAnim nodes; then every file of the corpus. And export upgrades H-Anim 1.1 PROTO
// humanoids itself, writing what `upgrade` then `export` writes.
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
  TempDir() : ScratchDir("hanim_x3d4_schema") {}
};

// Every DEF='…' value of an XML file, with how often it occurs.
std::map<std::string, int> defs(const std::string& xml) {
  std::map<std::string, int> out;
  for (std::size_t at = xml.find(" DEF='"); at != std::string::npos;
       at = xml.find(" DEF='", at + 1)) {
    const std::size_t start = at + 6;
    ++out[xml.substr(start, xml.find('\'', start) - start)];
  }
  return out;
}

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

hanim::test::CommandResult exportTo(const fs::path& in, const fs::path& out,
                                    const std::string& extra = "") {
  return runHanim("export " + shellQuote(in.string()) + " -o " + shellQuote(out.string()) +
                  " --force" + extra);
}

// Xj3D's CAD test content in X3D 3.3 form: visible is one flag per child.
constexpr const char* kCadLayer = R"(#X3D V3.3 utf8
PROFILE Immersive
COMPONENT CADGeometry:2
CADLayer {
  name "layer"
  visible [TRUE, TRUE, FALSE]
  children [
    Shape { geometry Box {} }
    Shape { geometry Sphere {} }
    Shape { geometry Cone {} }
  ]
}
CADLayer { name "one" visible [FALSE] }
)";

// As Xj3D's proto sensor test: DEF TS inside the PROTO body and on the instance, each with
// ROUTEs in its own scope.
constexpr const char* kProtoSensor = R"(#VRML V2.0 utf8
PROTO Clock [ eventOut SFFloat fraction ] {
  DEF TS TimeSensor { loop TRUE cycleInterval 2 fraction_changed IS fraction }
  DEF PI PositionInterpolator { key [0 1] keyValue [0 0 0, 1 0 0] }
  ROUTE TS.fraction_changed TO PI.set_fraction
}
DEF TS Clock {}
DEF T Transform { children Shape { geometry Box {} } }
DEF PI2 PositionInterpolator { key [0 1] keyValue [0 0 0, 0 1 0] }
ROUTE TS.fraction TO PI2.set_fraction
ROUTE PI2.value_changed TO T.set_translation
)";

// An H-Anim 1.1 humanoid whose humanoidBody holds a Group around the root joint, an empty
// Group and a Shape, as hand-edited 1.1 files (Nancy variants) do.
constexpr const char* kGroupInBody = R"(#VRML V2.0 utf8
PROTO Humanoid [
  field SFString name ""
  field SFString version "1.1"
  field MFNode humanoidBody []
  field MFNode joints []
  field MFNode segments []
  field MFNode sites []
  field MFNode viewpoints []
] { Group { children IS humanoidBody } }
PROTO Joint [
  exposedField SFString name ""
  exposedField SFVec3f center 0 0 0
  exposedField SFRotation rotation 0 0 1 0
  exposedField MFNode children []
] { Transform { center IS center rotation IS rotation children IS children } }
PROTO Segment [
  exposedField SFString name ""
  exposedField MFNode children []
] { Group { children IS children } }
DEF Nancy Humanoid {
  name "Nancy"
  humanoidBody [
    Group {
      children [
        DEF hanim_HumanoidRoot Joint {
          name "HumanoidRoot"
          center 0 0.9 0
          children [
            DEF hanim_sacrum Segment { name "sacrum" children Shape { geometry Box {} } }
          ]
        }
      ]
    }
    Group {}
    Shape { geometry Sphere { radius 0.05 } }
  ]
  viewpoints [ DEF Front Viewpoint { position 0 1 3 description "front" } ]
}
)";

// Corpus files whose export the schema refuses for reasons no rewrite of ours can remove: the
// file name, the element xmllint names, and why.
struct KnownFailure {
  const char* file;
  const char* element;
  const char* why;
};
constexpr KnownFailure kKnownFailures[] = {
    {"FoldingTrailer.x3dv", "element CADPart",
     "nests CADPart in CADPart and CADFace in Transforms, which the schema of the file's own "
     "version (3.3) forbids too; valid content would need another CAD hierarchy"},
    {"point_emitter.x3dv", "element WindPhysicsModel",
     "x3d-4.0.xsd spells ParticleSystem.physics as a sequence of required Bounded-, Force- and "
     "WindPhysicsModel elements, so one WindPhysicsModel alone never validates"},
};

const KnownFailure* knownFailure(const std::string& path) {
  for (const KnownFailure& k : kKnownFailures)
    if (fs::path(path).filename() == k.file) return &k;
  return nullptr;
}

}  // namespace

TEST_CASE("export: BoxMan's Viewpoints in viewpoints and H3D's FontStyle.renderType") {
  if (!haveXmllint() || !hanim::test::haveShared()) {
    MESSAGE("skipped: xmllint, the schema or ../shared/models/external missing");
    return;
  }
  TempDir tmp;
  const fs::path in = hanim::test::external("h3dapi/BoxMan.x3d");
  const std::string original = slurp(in);
  REQUIRE(original.find("renderType") != std::string::npos);
  fs::path out = tmp.path / "BoxMan.x3d";
  auto r = exportTo(in, out, " --json");
  INFO(r.err.substr(0, 3000));
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const std::string text = slurp(out);
  // Every Viewpoint of the humanoid's viewpoints now sits in an HAnimSite of that list.
  const int viewpoints = j["viewpointsWrapped"];
  CHECK(viewpoints >= 1);
  CHECK(countOf(text, "<Viewpoint") == countOf(original, "<Viewpoint"));
  CHECK(countOf(text, "_view' containerField='viewpoints'") ==
        static_cast<std::size_t>(viewpoints));
  // renderType is no X3D field: gone from FontStyle, its value kept as metadata.
  CHECK(text.find("renderType='") == std::string::npos);
  CHECK(countOf(text, "<MetadataString name='renderType'") == countOf(original, "renderType="));
  CHECK(j["fieldsAsMetadata"] == countOf(original, "renderType="));
  auto [ok, log] = validateX3d4({out}, tmp.path);
  INFO(log.substr(0, 3000));
  CHECK(ok[out.string()]);
}

TEST_CASE("export: CADLayer.visible in its X3D 3 list form becomes one flag, the list metadata") {
  TempDir tmp;
  fs::path out = tmp.path / "layer.x3d";
  auto r = exportTo(write(tmp.path / "layer.x3dv", kCadLayer), out);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string text = slurp(out);
  // [TRUE TRUE FALSE]: the layer is shown (X3D 4.0's default, so not written); the three
  // flags are kept. [FALSE]: one flag, nothing lost, no metadata.
  CHECK(text.find("<CADLayer name='layer'>") != std::string::npos);
  CHECK(
      text.find(
          "<MetadataBoolean name='visible' value='true true false' containerField='metadata'/>") !=
      std::string::npos);
  CHECK(text.find("<CADLayer name='one' visible='false'/>") != std::string::npos);
  // Located at the field: line 6, column 3 of kCadLayer; line 13, column 23.
  CHECK(r.err.find("layer.x3dv:6:3: warning: CADLayer.visible is MFBool in this file and SFBool "
                   "in X3D 4.0: written as one value, the 3 values kept") != std::string::npos);
  CHECK(r.err.find("layer.x3dv:13:23: warning: CADLayer.visible is MFBool") != std::string::npos);
  if (!haveXmllint()) return;
  auto [ok, log] = validateX3d4({out}, tmp.path);
  INFO(log);
  CHECK(ok[out.string()]);
}

TEST_CASE("export: a DEF in a PROTO body and the same DEF on an instance get unique XML IDs") {
  TempDir tmp;
  fs::path out = tmp.path / "sensor.x3d";
  auto r = exportTo(write(tmp.path / "sensor.wrl", kProtoSensor), out);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string text = slurp(out);
  for (const auto& [name, n] : defs(text)) CHECK_MESSAGE(n == 1, name);
  // The body keeps its names and ROUTE; the instance (later in the file) is renamed, and the
  // scene's ROUTE follows it.
  CHECK(text.find("<TimeSensor DEF='TS'") != std::string::npos);
  CHECK(text.find("<ROUTE fromNode='TS' fromField='fraction_changed' toNode='PI'") !=
        std::string::npos);
  CHECK(text.find("<ProtoInstance name='Clock' DEF='TS_2'") != std::string::npos);
  CHECK(text.find("<ROUTE fromNode='TS_2' fromField='fraction' toNode='PI2'") != std::string::npos);
  if (!haveXmllint()) return;
  auto [ok, log] = validateX3d4({out}, tmp.path);
  INFO(log);
  CHECK(ok[out.string()]);
}

TEST_CASE("export: Groups and other nodes in an H-Anim 1.1 humanoidBody, upgraded or not") {
  TempDir tmp;
  const fs::path in = write(tmp.path / "grouped.wrl", kGroupInBody);
  fs::path up = tmp.path / "up.x3d", direct = tmp.path / "direct.x3d", twice = tmp.path / "2.x3d";
  auto u = runHanim("upgrade " + shellQuote(in.string()) + " -o " + shellQuote(up.string()));
  INFO(u.err);
  REQUIRE(u.exitCode == 0);
  auto e = exportTo(up, twice);
  INFO(e.err);
  REQUIRE(e.exitCode == 0);
  auto d = exportTo(in, direct);
  INFO(d.err);
  REQUIRE(d.exitCode == 0);
  for (const fs::path& f : {up, twice, direct}) {
    const std::string text = slurp(f);
    CAPTURE(f.string());
    // The skeleton holds the root joint (out of its Group) and the Shape in a site; the
    // empty Group is gone; the Viewpoint is in a site of viewpoints.
    CHECK(text.find("<Group containerField='skeleton'") == std::string::npos);
    CHECK(text.find("containerField='skeleton'") != std::string::npos);
    CHECK(text.find("<HAnimJoint DEF='hanim_humanoid_root' name='humanoid_root'") !=
          std::string::npos);
    CHECK(text.find(
              "<HAnimSite DEF='hanim_Shape_site' name='Shape_site' containerField='skeleton'>") !=
          std::string::npos);
    CHECK(text.find(
              "<HAnimSite DEF='hanim_Front_view' name='Front_view' containerField='viewpoints'>") !=
          std::string::npos);
    CHECK(countOf(text, "<Shape") == 2);
  }
  CHECK(slurp(direct) == slurp(twice));
  if (!haveXmllint()) return;
  auto [ok, log] = validateX3d4({up, twice, direct}, tmp.path);
  INFO(log);
  for (const fs::path& f : {up, twice, direct}) CHECK_MESSAGE(ok[f.string()], f.string());
}

TEST_CASE("export of an H-Anim 1.1 PROTO humanoid writes what upgrade then export writes") {
  if (!hanim::test::haveShared()) {
    MESSAGE("skipped: ../shared/models/external missing");
    return;
  }
  TempDir tmp;
  std::vector<fs::path> outs;
  for (const char* rel : {"freewrl/nancy_h-anim.wrl", "freewrl/gunner.wrl", "openhrp3/sample1.wrl",
                          "xj3d/DiamondManLOA-0.wrl"}) {
    const fs::path in = hanim::test::external(rel);
    const std::string stem = in.stem().string();
    fs::path up = tmp.path / (stem + ".up.x3d"), two = tmp.path / (stem + ".two.x3d"),
             one = tmp.path / (stem + ".one.x3d");
    auto u = runHanim("upgrade " + shellQuote(in.string()) + " -o " + shellQuote(up.string()));
    REQUIRE_MESSAGE(u.exitCode == 0, u.err);
    auto e = exportTo(up, two);
    REQUIRE_MESSAGE(e.exitCode == 0, e.err);
    auto d = exportTo(in, one, " --json");
    INFO(rel << "\n" << d.err.substr(0, 2000));
    REQUIRE(d.exitCode == 0);
    const nlohmann::json j = nlohmann::json::parse(d.out);
    bool noted = false;
    for (const auto& x : j["diagnostics"])
      noted = noted || (x["code"] == "upgraded" && x["severity"] == "note");
    CHECK(noted);
    CHECK(slurp(one) == slurp(two));
    CHECK(slurp(one).find("<HAnimHumanoid") != std::string::npos);
    outs.push_back(one);
  }
  if (!haveXmllint()) return;
  auto [ok, log] = validateX3d4(outs, tmp.path);
  INFO(log.substr(0, 3000));
  for (const fs::path& f : outs) CHECK_MESSAGE(ok[f.string()], f.string());
}

TEST_CASE("export of every X3D and VRML file of the corpus validates against the 4.0 schema") {
  if (!haveXmllint() || !hanim::test::haveShared()) {
    MESSAGE("skipped: xmllint, the schema or ../shared missing");
    return;
  }
  TempDir tmp;
  std::vector<fs::path> inputs;
  auto add = [&](const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".x3d" || ext == ".x3dv" || ext == ".wrl"))
        inputs.push_back(e.path());
    }
  };
  add(hanim::test::external(""));
  for (const auto& e : fs::directory_iterator(hanim::test::sharedDir() / "conformance"))
    if (fs::is_directory(e.path() / "valid")) add(e.path() / "valid");
  std::sort(inputs.begin(), inputs.end());
  std::vector<fs::path> outs;
  std::map<std::string, std::string> sourceOf;
  std::vector<std::string> unreadable;
  for (const fs::path& in : inputs) {
    fs::path out = tmp.path / (std::to_string(outs.size()) + "_" + in.filename().string() + ".x3d");
    auto r = exportTo(in, out);
    if (r.exitCode != 0 && r.err.find("not exported (") != std::string::npos) {
      // Errors in the file itself, reported by the reader: what was read is written on request.
      unreadable.push_back(in.string());
      r = exportTo(in, out, " --allow-errors");
      CHECK(r.exitCode == 1);
      r.exitCode = fs::exists(out) ? 0 : 1;
    }
    INFO(in.string() << "\n" << r.err.substr(0, 1000));
    CHECK(r.exitCode == 0);
    if (r.exitCode != 0) continue;
    sourceOf[out.string()] = in.string();
    outs.push_back(out);
  }
  MESSAGE(outs.size() << " of " << inputs.size()
                      << " files exported; with errors of their own (--allow-errors): "
                      << unreadable.size());
  for (const std::string& f : unreadable) MESSAGE("input errors, --allow-errors: " << f);
  CHECK(outs.size() >= 150);
  auto [ok, log] = validateX3d4(outs, tmp.path);
  std::vector<std::string> failed;
  for (const fs::path& f : outs) {
    const KnownFailure* known = knownFailure(sourceOf[f.string()]);
    if (known) {
      // Still failing, and for the reason given (else the entry goes).
      CHECK_MESSAGE(!ok[f.string()], known->file);
      CHECK_MESSAGE(log.find(f.string() + ":") != std::string::npos, known->file);
      const std::size_t at = log.find(f.string() + ":");
      CHECK_MESSAGE(log.find(known->element, at) != std::string::npos, known->file);
      MESSAGE("known failure: " << known->file << ": " << known->why);
    } else if (!ok[f.string()]) {
      failed.push_back(sourceOf[f.string()]);
    }
  }
  for (const std::string& f : failed) MESSAGE("fails the X3D 4.0 schema: " << f);
  INFO(log.substr(0, 6000));
  CHECK(failed.empty());
}

TEST_CASE("convert and export --allow-errors write what was read, print the errors, exit 1") {
  TempDir tmp;
  // Line 4, column 10: the USE attribute naming a DEF the file never gives.
  const fs::path in = write(tmp.path / "use.x3d",
                            "<X3D profile='Interchange' version='4.0'>\n"
                            "<Scene>\n"
                            "<Transform DEF='A'>\n"
                            "  <Group USE='Missing'/>\n"
                            "</Transform>\n"
                            "<Shape><Box size='1 2 3'/></Shape>\n"
                            "</Scene>\n"
                            "</X3D>\n");
  const std::string located = "use.x3d:4:10: error: USE of undefined name 'Missing'";
  for (const std::string verb : {"convert", "export"}) {
    CAPTURE(verb);
    const fs::path out = tmp.path / (verb + ".x3d");
    const std::string args =
        verb == "convert" ? "convert " + shellQuote(in.string()) + " " + shellQuote(out.string())
                          : "export " + shellQuote(in.string()) + " -o " + shellQuote(out.string());
    auto refused = runHanim(args);
    CHECK(refused.exitCode == 1);
    CHECK(refused.err.find(located) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    auto r = runHanim(args + " --allow-errors");
    INFO(r.err);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(located) != std::string::npos);
    CHECK(r.err.find("--allow-errors") != std::string::npos);
    const std::string text = slurp(out);
    CHECK(text.find("<Transform DEF='A'>") != std::string::npos);
    CHECK(text.find("<Box size='1 2 3'/>") != std::string::npos);
    CHECK(text.find("USE='Missing'") != std::string::npos);
  }
}
