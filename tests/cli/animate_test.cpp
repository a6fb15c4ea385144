// hanim animate, run as a program on the bundled key files and on small ones written here: the
// output re-read by `hanim sample` gives the rotations worked out by hand from the keys.
#include <doctest/doctest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

double rad(double d) { return d * std::numbers::pi / 180; }
Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rad(degrees), axis));
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hanim_animate_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return file(name);
  }
};

std::string model(const char* rel) { return shellQuote((hanim::test::sourceDir() / rel).string()); }

// `hanim sample FILE --time T --json`: joint name → its JSON entry.
std::map<std::string, nlohmann::json> sample(const std::string& file, double t) {
  auto r = runHanim("sample " + shellQuote(file) + " --time " + std::to_string(t) + " --json");
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::map<std::string, nlohmann::json> out;
  for (const auto& jt : j["humanoids"][0]["joints"]) out[jt["name"].get<std::string>()] = jt;
  return out;
}

// The angle between a sampled rotation [x, y, z, angle] and the expected one.
double off(const nlohmann::json& joint, const Eigen::Quaterniond& expected) {
  const auto& r = joint["rotation"];
  const Eigen::Vector3d axis(r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(r[3].get<double>(), axis.normalized()));
  return q.angularDistance(expected);
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kZ = Eigen::Vector3d::UnitZ();

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("hanim animate writes the course wave in all three encodings; sample plays it back") {
    TempDir dir;
    for (const char* ext : {"x3d", "x3dv", "wrl"}) {
      INFO(ext);
      const std::string out = dir.file(std::string("wave.") + ext);
      auto r = runHanim("animate " + model("models/course_skeleton.wrl") + " " +
                        model("models/course_wave.keys.json") + " -o " + shellQuote(out));
      INFO(r.err);
      REQUIRE(r.exitCode == 0);
      CHECK(r.err.empty());
      CHECK(r.out.find("clip 'wave' (4 s, loop, 4 joints)") != std::string::npos);
      // t = 0.4: half-way from the rest pose to EPAULE D. P = −150° at 0.8 s; COUDE D. holds
      // its first key (F = −20° at 0.8 s); POIGNET D. a fifth of the way to −25° about Z.
      auto a = sample(out, 0.4);
      CHECK(off(a["EPAULE D."], about(kZ, -75)) < 1e-6);
      CHECK(off(a["COUDE D."], about(kX, -20)) < 1e-6);
      CHECK(off(a["POIGNET D."], about(kZ, -5)) < 1e-6);
      // t = 1.0: COUDE D. half-way from −20° (0.8 s) to −70° (1.2 s); the root half-way up.
      auto b = sample(out, 1.0);
      CHECK(off(b["EPAULE D."], about(kZ, -150)) < 1e-6);
      CHECK(off(b["COUDE D."], about(kX, -45)) < 1e-6);
      CHECK(b["HumanoidRoot"]["translation"][1].get<double>() == doctest::Approx(0.01));
      // Looping: 4 s later it is the same.
      auto c = sample(out, 5.0);
      CHECK(off(c["COUDE D."], about(kX, -45)) < 1e-6);
    }
  }

  TEST_CASE("hanim animate --motion writes an HAnimMotion sampled at --fps") {
    TempDir dir;
    const std::string out = dir.file("walk.x3dv");
    auto r = runHanim("animate " + model("models/loa1_humanoid.x3d") + " " +
                      model("models/loa1_walk.keys.json") + " -o " + shellQuote(out) +
                      " --motion --fps 30 --json");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["as"] == "HAnimMotion");
    CHECK(j["motion"]["frames"] == 37);  // 1.2 s at 30 frames per second, both ends
    CHECK(j["clip"]["joints"].size() == 11);
    CHECK(j["ok"] == true);
    // 0.6 s is frame 18: l_hip's key F = 20°; 0.31 s is between frames 9 and 10, where the
    // key line from −25° (0 s) to 20° (0.6 s) is at −1.75°; l_knee's key at 0.3 s is 12°.
    auto a = sample(out, 0.6);
    CHECK(off(a["l_hip"], about(kX, 20)) < 1e-6);
    CHECK(off(a["r_hip"], about(kX, -25)) < 1e-6);
    auto b = sample(out, 0.31);
    CHECK(off(b["l_hip"], about(kX, -1.75)) < 1e-6);
    CHECK(off(sample(out, 0.3)["l_knee"], about(kX, 12)) < 1e-6);
    auto info = runHanim("info " + shellQuote(out) + " --json");
    const nlohmann::json clips = nlohmann::json::parse(info.out)["clips"];
    REQUIRE(clips.size() == 1);
    CHECK(clips[0]["name"] == "walk");
    CHECK(clips[0]["source"] == "HAnimMotion");
    CHECK(clips[0]["duration"].get<double>() == doctest::Approx(1.2));
  }

  TEST_CASE("hanim info lists a written clip with its duration and the joints it drives") {
    TempDir dir;
    const std::string out = dir.file("wave.x3d");
    REQUIRE(runHanim("animate " + model("models/course_skeleton.wrl") + " " +
                     model("models/course_wave.keys.json") + " -o " + shellQuote(out))
                .exitCode == 0);
    auto r = runHanim("info " + shellQuote(out) + " --json");
    REQUIRE(r.exitCode == 0);
    const nlohmann::json clips = nlohmann::json::parse(r.out)["clips"];
    REQUIRE(clips.size() == 1);
    CHECK(clips[0]["name"] == "wave");
    CHECK(clips[0]["source"] == "TimeSensor");
    CHECK(clips[0]["duration"] == 4.0);
    CHECK(clips[0]["loop"] == true);
    CHECK(clips[0]["joints_driven"] ==
          nlohmann::json({"HumanoidRoot", "EPAULE D.", "COUDE D.", "POIGNET D."}));
    CHECK(clips[0]["channels"]["rotation"] == 3);
    CHECK(clips[0]["channels"]["translation"] == 1);
    auto text = runHanim("info " + shellQuote(out));
    CHECK(
        text.out.find("wave (TimeSensor): 4 s, loop, 4 joints driven (3 rotation, 1 translation") !=
        std::string::npos);
  }

  TEST_CASE("hanim animate clamps keys outside the joint limits and says where they are") {
    TempDir dir;
    const std::string keys = dir.write("clamp.json", R"({"duration": 1, "joints": {
  "COUDE D.": [{"time": 0, "F": 20}, {"time": 1, "F": -170}]
}})");
    const std::string out = dir.file("clamp.x3d");
    auto r = runHanim("animate " + model("models/course_skeleton.wrl") + " " + shellQuote(keys) +
                      " -o " + shellQuote(out));
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.find(keys + ":2:33: warning: COUDE D. at 0 s: F = 20") != std::string::npos);
    CHECK(r.err.find(keys + ":2:55: warning: COUDE D. at 1 s: F = -170") != std::string::npos);
    CHECK(r.err.find("clamped to -150") != std::string::npos);
    CHECK(off(sample(out, 0)["COUDE D."], Eigen::Quaterniond::Identity()) < 1e-9);
    // The file's llimit is −2.618 rad.
    const Eigen::Quaterniond low(Eigen::AngleAxisd(-2.618, kX));
    CHECK(off(sample(out, 1)["COUDE D."], low) < 1e-6);
  }

  TEST_CASE("hanim animate rejects bad key files with located errors and writes nothing") {
    TempDir dir;
    const std::string unknown = dir.write("unknown.json", R"({"joints": {
  "COUDEE D.": [{"time": 1, "F": -20}],
  "EPAULE D.": [{"time": "late", "P": -20}]
}})");
    const std::string out = dir.file("bad.x3d");
    auto r = runHanim("animate " + model("models/course_skeleton.wrl") + " " + shellQuote(unknown) +
                      " -o " + shellQuote(out));
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(
              unknown +
              ":2:3: error: the humanoid has no joint 'COUDEE D.'; did you mean 'COUDE D.'?") !=
          std::string::npos);
    CHECK(r.err.find(unknown + ":3:26: error: EPAULE D.: \"time\" must be a number") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(out));

    const std::string syntax =
        dir.write("syntax.json", "{\"joints\": {\n  \"l_knee\": [{\"time\" 1}]\n}}");
    r = runHanim("animate " + model("models/loa1_humanoid.x3d") + " " + shellQuote(syntax) +
                 " -o " + shellQuote(out) + " --json");
    CHECK(r.exitCode == 1);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["ok"] == false);
    REQUIRE(j["diagnostics"].size() == 1);
    CHECK(j["diagnostics"][0]["code"] == "keys-json");
    CHECK(j["diagnostics"][0]["line"] == 2);
    CHECK(j["diagnostics"][0]["column"] == 22);  // the 1 where ':' was expected
    CHECK_FALSE(fs::exists(out));

    r = runHanim("animate " + model("models/loa1_humanoid.x3d") + " " +
                 shellQuote(dir.file("missing.json")) + " -o " + shellQuote(out));
    CHECK(r.exitCode == 2);
    CHECK_FALSE(fs::exists(out));
  }

  TEST_CASE("hanim animate keeps an existing output unless --force, and refuses impossible jobs") {
    TempDir dir;
    const std::string out = dir.write("taken.x3d", "keep me");
    const std::string args = "animate " + model("models/loa1_humanoid.x3d") + " " +
                             model("models/loa1_walk.keys.json") + " -o " + shellQuote(out);
    auto r = runHanim(args);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("output file exists; use --force") != std::string::npos);
    std::ifstream in(out);
    std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(kept == "keep me");
    CHECK(runHanim(args + " --force").exitCode == 0);
    CHECK(sample(out, 0.6).count("l_hip") == 1);

    // VRML97 has no HAnimMotion; an H-Anim 1.1 PROTO humanoid cannot hold one either.
    r = runHanim("animate " + model("models/loa1_humanoid.x3d") + " " +
                 model("models/loa1_walk.keys.json") + " -o " + shellQuote(dir.file("m.wrl")) +
                 " --motion");
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("VRML97 has no HAnimMotion") != std::string::npos);
    r = runHanim("animate " + model("models/course_skeleton.wrl") + " " +
                 model("models/course_wave.keys.json") + " -o " + shellQuote(dir.file("m.x3d")) +
                 " --motion");
    CHECK(r.exitCode == 1);
    CHECK(r.err.find("error: HAnimMotion 'wave' needs an X3D 4 HAnimHumanoid") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(dir.file("m.x3d")));
    CHECK(runHanim("animate --help").exitCode == 0);
  }

}  // TEST_SUITE
