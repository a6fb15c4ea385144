// H-Anim PROTO humanoids whose PROTOs have other names (hanim/node_kind.h), run as a user would:
// `check` and `info` see every humanoid and say which rule recognised it; X_ITE, which runs the
// PROTO bodies (web/xite/proto_points.js), puts every joint and site where `fk` does; upgraded,
// the file validates against the X3D 4.0 schema and keeps its three humanoids.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/support/proto_humanoid_files.h"
#include "tests/support/run_command.h"
#include "tests/support/xite_run.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

struct Files {
  fs::path dir, xml, wrl;
};

// The two files of proto_humanoid_files.h, and the library file that resolves the classic one's
// EXTERNPROTO ExtJoint (the MyJoint PROTO under the name Joint).
Files writeFiles() {
  Files f;
  f.dir = fs::temp_directory_path() / ("hanim_proto_humanoid_" + std::to_string(::getpid()));
  fs::create_directories(f.dir);
  f.xml = f.dir / "three.x3d";
  f.wrl = f.dir / "robot.wrl";
  std::ofstream(f.xml) << hanim::test::kProtoHumanoidsXml;
  const std::string wrl = hanim::test::kProtoHumanoidWrl;
  std::ofstream(f.wrl) << wrl;
  const std::size_t a = wrl.find("PROTO MyJoint"), b = wrl.find("PROTO MySegment");
  std::ofstream(f.dir / "joint_library.wrl")
      << "#VRML V2.0 utf8\nPROTO Joint" << wrl.substr(a + 13, b - a - 13);
  return f;
}

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// name -> world position, for joints and sites, from `hanim fk --space world --json`.
std::map<std::string, std::vector<double>> fkPoints(const fs::path& file) {
  auto r = runHanim("fk --space world --json " + shellQuote(file.string()));
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::map<std::string, std::vector<double>> out;
  for (const nlohmann::json& h : j["humanoids"]) {
    for (const nlohmann::json& x : h["joints"])
      out[h["name"].get<std::string>() + "/" + x["name"].get<std::string>()] =
          x["position"].get<std::vector<double>>();
    for (const nlohmann::json& x : h["sites"])
      out[h["name"].get<std::string>() + "/" + x["name"].get<std::string>()] =
          x["position"].get<std::vector<double>>();
  }
  return out;
}

std::vector<nlohmann::json> runProtoPoints(const std::vector<fs::path>& files) {
  std::string cmd =
      "node " + shellQuote((hanim::test::sourceDir() / "web/xite/proto_points.js").string());
  for (const fs::path& f : files) cmd += " " + shellQuote(f.string());
  cmd += " 2>/dev/null";
  std::vector<nlohmann::json> out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  std::string text;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  ::pclose(p);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line, nullptr, false));
  return out;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == 3);
  REQUIRE(b.size() == 3);
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

}  // namespace

TEST_CASE("check: two Humanoid1_1 PROTO instances and a native humanoid, each with its rule") {
  const Files f = writeFiles();
  auto r = runHanim("check " + shellQuote(f.xml.string()));
  INFO(r.out << r.err);
  CHECK(r.exitCode == 0);
  CHECK(countOf(r.out, "declared LOA") == 3);
  const std::string who = f.xml.string() + ": humanoid '";
  CHECK(r.out.find(who + "alpha': declared LOA -1, actual LOA 0; 3 joints") != std::string::npos);
  CHECK(r.out.find(who + "beta': declared LOA -1, actual LOA 0; 2 joints") != std::string::npos);
  CHECK(r.out.find(who + "gamma': declared LOA -1, actual LOA 0; 2 joints") != std::string::npos);
  CHECK(r.out.find(who +
                   "alpha': recognised as H-Anim Humanoid PROTO 'Humanoid1_1', by its interface "
                   "(name, joints, humanoidBody)\n") != std::string::npos);
  CHECK(r.out.find(who + "beta': joints recognised as H-Anim Joint PROTO 'Joint1_1', by its "
                         "interface (name, center, children, rotation, translation, llimit, "
                         "ulimit, limitOrientation, stiffness)\n") != std::string::npos);
  CHECK(r.out.find(who + "gamma': recognised as native HAnimHumanoid\n") != std::string::npos);

  auto j = runHanim("check --json " + shellQuote(f.xml.string()));
  REQUIRE(j.exitCode == 0);
  const nlohmann::json hs = nlohmann::json::parse(j.out)["files"][0]["humanoids"];
  REQUIRE(hs.size() == 3);
  CHECK(hs[0]["recognised_by"]["rule"] == "proto-interface");
  CHECK(hs[0]["recognised_by"]["kind"] == "Humanoid");
  CHECK(hs[0]["recognised_by"]["proto"] == "Humanoid1_1");
  CHECK(hs[0]["recognised_by"]["fields"] ==
        nlohmann::json::array({"name", "joints", "humanoidBody"}));
  REQUIRE(hs[0]["part_protos"].size() == 3);
  CHECK(hs[0]["part_protos"][0]["proto"] == "Joint1_1");
  CHECK(hs[0]["part_protos"][1]["proto"] == "Segment1_1");
  CHECK(hs[0]["part_protos"][2]["proto"] == "Site1_1");
  CHECK(hs[2]["recognised_by"]["rule"] == "native");
  CHECK(hs[2]["part_protos"].empty());
  CHECK(hs[1]["joints"]["total"] == 2);
  fs::remove_all(f.dir);
}

TEST_CASE("info lists the three humanoids of the ProtoDeclare file") {
  const Files f = writeFiles();
  auto r = runHanim("info " + shellQuote(f.xml.string()));
  INFO(r.out << r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("humanoid 'alpha' version 1.1: LOA declared -1, actual 0; 3 joints, 1 "
                   "segments, 1 sites") != std::string::npos);
  CHECK(r.out.find("humanoid 'beta' version 1.1: LOA declared -1, actual 0; 2 joints") !=
        std::string::npos);
  CHECK(r.out.find("humanoid 'gamma': LOA declared -1, actual 0; 2 joints") != std::string::npos);
  fs::remove_all(f.dir);
}

TEST_CASE("check on a classic PROTO MyHumanoid: Wheel is no joint, Camera no site") {
  const Files f = writeFiles();
  auto r = runHanim("check " + shellQuote(f.wrl.string()));
  INFO(r.out << r.err);
  CHECK(r.exitCode == 0);
  const std::string who = f.wrl.string() + ": humanoid 'robot': ";
  CHECK(r.out.find(who + "recognised as H-Anim Humanoid PROTO 'MyHumanoid', by its interface") !=
        std::string::npos);
  CHECK(r.out.find(who + "joints recognised as H-Anim Joint EXTERNPROTO 'ExtJoint', by its "
                         "interface (name, center, children, rotation, translation, ulimit)\n") !=
        std::string::npos);
  CHECK(r.out.find(who + "displacers recognised as H-Anim Displacer PROTO 'MyDisplacer'") !=
        std::string::npos);
  CHECK(r.out.find("'Wheel'") == std::string::npos);
  CHECK(r.out.find("'Camera'") == std::string::npos);
  CHECK(r.out.find(who + "declared LOA -1, actual LOA 0; 3 joints (3 standard, 0 non-standard, 3 "
                         "listed), 1 segments, 1 sites") != std::string::npos);
  fs::remove_all(f.dir);
}

TEST_CASE("X_ITE, running the PROTO bodies, puts every joint and site where fk does") {
  if (!hanim::test::haveXite()) {
    MESSAGE("web/xite (scripts/setup-web) is missing: skipped");
    return;
  }
  const Files f = writeFiles();
  const std::vector<nlohmann::json> x = runProtoPoints({f.xml, f.wrl});
  REQUIRE(x.size() == 2);
  // Hand-derived (proto_humanoid_files.h) for the joints and sites; Wheel and Camera absent.
  const std::map<std::string, std::vector<double>> hand[2] = {
      {{"alpha/HumanoidRoot", {1, 1, 0}},
       {"alpha/l_hip", {1.1, 0.9, 0}},
       {"alpha/l_knee", {1.5, 0.9, 0}},
       {"alpha/l_knee_pt", {1.5, 0.9, 0.05}},
       {"beta/HumanoidRoot", {0, 1, -2}},
       {"beta/skullbase", {0, 1, -1.4}},
       {"gamma/humanoid_root", {0, 1.8, 0}},
       {"gamma/sacroiliac", {0, 1.9, 0}}},
      {{"robot/HumanoidRoot", {0, 1.5, 0}},
       {"robot/vl5", {0, 1.7, 0}},
       {"robot/skullbase", {0, 1.7, 0.4}},
       {"robot/navel_pt", {0.1, 1.4, 0}}}};
  const fs::path files[2] = {f.xml, f.wrl};
  for (int i = 0; i < 2; ++i) {
    INFO(files[i]);
    REQUIRE(x[i].value("ok", false));
    CHECK(x[i]["errors"].empty());
    const auto ours = fkPoints(files[i]);
    CHECK(ours.size() == hand[i].size());
    for (const auto& [key, want] : hand[i]) {
      INFO(key);
      REQUIRE(ours.count(key));
      CHECK(distance(ours.at(key), want) < 1e-12);
    }
    // X_ITE names instances, not humanoids: match on DEF-less names within the file.
    int compared = 0;
    for (const nlohmann::json& inst : x[i]["instances"]) {
      const std::string proto = inst["proto"];
      if (proto.find("Humanoid") != std::string::npos || proto.find("Segment") != std::string::npos)
        continue;
      const std::string name = inst["name"];
      const std::string def = inst["DEF"].is_string() ? inst["DEF"].get<std::string>() : "";
      INFO(proto << " " << name << " DEF " << def);
      if (proto == "Wheel" || proto == "Camera") {
        for (const auto& [key, p] : ours) CHECK(key.substr(key.find('/') + 1) != name);
        continue;
      }
      // The humanoid is the DEF prefix in the XML file (alpha_root) and 'robot' in the other.
      const std::string humanoid = i == 1 ? "robot" : def.substr(0, def.find('_'));
      const std::string key = humanoid + "/" + name;
      REQUIRE(ours.count(key));
      CHECK(distance(ours.at(key), inst["point"].get<std::vector<double>>()) < 1e-12);
      ++compared;
    }
    CHECK(compared == (i == 0 ? 6 : 4));  // every PROTO joint and site
  }
  fs::remove_all(f.dir);
}

TEST_CASE("upgrade of the ProtoDeclare file: schema-valid X3D 4.0 with three native humanoids") {
  const Files f = writeFiles();
  const fs::path out = f.dir / "three_up.x3d";
  auto r = runHanim("upgrade --names keep " + shellQuote(f.xml.string()) + " -o " +
                    shellQuote(out.string()));
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  auto c = runHanim("check --json " + shellQuote(out.string()));
  const nlohmann::json hs = nlohmann::json::parse(c.out)["files"][0]["humanoids"];
  REQUIRE(hs.size() == 3);
  for (const nlohmann::json& h : hs) CHECK(h["recognised_by"]["rule"] == "native");
  CHECK(hs[0]["joints"]["total"] == 3);
  const auto before = fkPoints(f.xml), after = fkPoints(out);
  REQUIRE(before.size() == after.size());
  for (const auto& [key, p] : before) {
    INFO(key);
    REQUIRE(after.count(key));
    CHECK(distance(after.at(key), p) < 1e-12);
  }
  const fs::path xsd = hanim::test::sharedDir() / "reference/x3d-schema/x3d-4.0.xsd";
  if (fs::exists(xsd) && std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    const std::string cmd = "xmllint --noout --nonet --schema " + shellQuote(xsd.string()) + " " +
                            shellQuote(out.string()) + " >/dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  }
  fs::remove_all(f.dir);
}
