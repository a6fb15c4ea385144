// hanim export: X3D 4.0 that the X3D 4.0 XML Schema accepts (xmllint, an independent
// validator), the --html page and its X_ITE files, and the output policy. The loading in
// X_ITE and X3DOM is checked by the web: tests (web/browser, web/xite).
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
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
  fs::path path = fs::temp_directory_path() / ("hanim_export_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path schemaDir() { return hanim::test::sharedDir() / "reference" / "x3d-schema"; }

bool haveXmllint() {
  return std::system("command -v xmllint >/dev/null 2>&1") == 0 &&
         fs::exists(schemaDir() / "x3d-4.0.xsd");
}

// xmllint's verdict per file (one run for many files: loading the schema is the slow part),
// and its messages.
std::pair<std::map<std::string, bool>, std::string> validate(const std::vector<fs::path>& files,
                                                             const std::string& schema) {
  std::map<std::string, bool> ok;
  if (files.empty()) return {ok, ""};
  fs::path log = fs::temp_directory_path() / ("hanim_xmllint_" + std::to_string(::getpid()));
  std::string cmd =
      "xmllint --noout --nonet --schema " + shellQuote((schemaDir() / schema).string());
  for (const fs::path& f : files) cmd += " " + shellQuote(f.string());
  cmd += " >" + shellQuote(log.string()) + " 2>&1";
  (void)std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream all;
  for (std::string line; std::getline(in, line);) {
    all << line << "\n";
    for (const fs::path& f : files) {
      if (line == f.string() + " validates") ok[f.string()] = true;
      if (line == f.string() + " fails to validate") ok[f.string()] = false;
    }
  }
  fs::remove(log);
  return {ok, all.str()};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The schema for a file's own X3D version (for the corpus originals).
std::string schemaFor(const fs::path& file) {
  std::string head = slurp(file).substr(0, 2000);
  if (head.find("version='4.1'") != std::string::npos ||
      head.find("version=\"4.1\"") != std::string::npos)
    return "x3d-4.1.xsd";
  if (head.find("version='4.0'") != std::string::npos ||
      head.find("version=\"4.0\"") != std::string::npos)
    return "x3d-4.0.xsd";
  return "x3d-3.3.xsd";
}

}  // namespace

TEST_CASE("hanim export of every bundled model validates against the X3D 4.0 schema") {
  if (!haveXmllint()) {
    MESSAGE("skipped: xmllint or ../shared/reference/x3d-schema missing (scripts/setup)");
    return;
  }
  TempDir tmp;
  std::vector<fs::path> outs;
  for (const auto& e : fs::directory_iterator(hanim::test::sourceDir() / "models")) {
    if (e.path().extension() != ".x3d") continue;
    fs::path out = tmp.path / e.path().filename();
    auto r = runHanim("export " + shellQuote(e.path().string()) + " -o " +
                      shellQuote(out.string()) + " --json");
    INFO(e.path().string() << "\n" << r.err);
    REQUIRE(r.exitCode == 0);
    nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["profile"] == "Interchange");
    CHECK(j["components"] == nlohmann::json::parse(R"([{"name":"HAnim","level":1}])"));
    std::string text = slurp(out);
    CHECK(text.find("version='4.0'") != std::string::npos);
    CHECK(text.find("containerField='joints'") != std::string::npos);
    outs.push_back(out);
  }
  CHECK(outs.size() >= 4);
  auto [ok, log] = validate(outs, "x3d-4.0.xsd");
  INFO(log);
  for (const fs::path& f : outs) CHECK_MESSAGE(ok[f.string()], f.string());
}

TEST_CASE("hanim export keeps corpus files valid: a file that validates exports valid 4.0") {
  if (!haveXmllint() || !hanim::test::haveShared()) {
    MESSAGE("skipped: xmllint, the schema or ../shared/models/external missing");
    return;
  }
  TempDir tmp;
  std::map<std::string, std::vector<fs::path>> bySchema;
  for (const auto& e : fs::recursive_directory_iterator(hanim::test::external("")))
    if (e.path().extension() == ".x3d") bySchema[schemaFor(e.path())].push_back(e.path());
  std::vector<fs::path> outs;
  for (const auto& [schema, files] : bySchema) {
    auto [valid, log] = validate(files, schema);
    for (const fs::path& f : files) {
      if (!valid[f.string()]) continue;  // invalid to begin with
      fs::path out = tmp.path / (f.parent_path().filename().string() + "_" + f.filename().string());
      auto r = runHanim("export " + shellQuote(f.string()) + " -o " + shellQuote(out.string()));
      if (r.exitCode == 1 && r.err.find("not exported (") != std::string::npos) {
        // Valid for the schema, but with errors it cannot see (a USE before its DEF).
        MESSAGE(f.string() << ": our reader refuses it:\n" << r.err.substr(0, 300));
        continue;
      }
      INFO(f.string() << "\n" << r.err);
      REQUIRE(r.exitCode == 0);
      outs.push_back(out);
    }
  }
  auto [ok, log] = validate(outs, "x3d-4.0.xsd");
  INFO(log.substr(0, 4000));
  for (const fs::path& f : outs) CHECK_MESSAGE(ok[f.string()], f.string());
  // reference/README.md lists 16 corpus files that validate.
  CHECK(outs.size() >= 10);
}

TEST_CASE("hanim export moves sites out of segmentless joints: valid 4.0, sites in place") {
  if (!haveXmllint() || !hanim::test::haveShared()) {
    MESSAGE("skipped: xmllint, the schema or ../shared/models/external missing");
    return;
  }
  TempDir tmp;
  // Both have HAnimSite RootFront directly under the root joint, which has no segment.
  std::vector<fs::path> outs;
  for (std::string rel :
       {"hanimutilitykit/JoeHAnimKick1a.x3d", "hanimutilitykit/JoeDemo5JoeSkin5.x3d"}) {
    fs::path in = hanim::test::external(rel);
    fs::path out = tmp.path / in.filename();
    auto r = runHanim("export " + shellQuote(in.string()) + " -o " + shellQuote(out.string()) +
                      " --json");
    INFO(rel << "\n" << r.err);
    REQUIRE(r.exitCode == 0);
    nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["sitesMoved"] == 1);
    CHECK(j["segmentsAdded"] == 1);
    bool warned = false;
    for (const nlohmann::json& d : j["diagnostics"])
      if (d["code"] == "site-under-joint") {
        warned = true;
        CHECK(d["line"] == 48);  // the <HAnimSite> of the input
        CHECK(d["severity"] == "warning");
      }
    CHECK(warned);
    CHECK(slurp(out).find("_sites'") != std::string::npos);

    // Our forward kinematics puts every site where it was before the move.
    auto sites = [](const fs::path& f) {
      auto fk = runHanim("fk --json " + shellQuote(f.string()));
      REQUIRE(fk.exitCode == 0);
      std::map<std::string, std::vector<double>> positions;
      const nlohmann::json report = nlohmann::json::parse(fk.out);
      for (const nlohmann::json& h : report["humanoids"])
        for (const nlohmann::json& site : h["sites"])
          positions[site["name"]] = site["position"].get<std::vector<double>>();
      return positions;
    };
    auto before = sites(in), after = sites(out);
    REQUIRE(before.size() == 1);
    REQUIRE(after.size() == before.size());
    for (const auto& [name, p] : before) {
      REQUIRE(after.count(name));
      for (int k = 0; k < 3; ++k) CHECK(after[name][k] == doctest::Approx(p[k]).epsilon(1e-12));
    }
    // In JoeHAnimKick1a the root joint is turned and moved, so the site is off the origin
    // (JoeDemo5's stays at it).
    if (rel.find("Kick") != std::string::npos) CHECK(std::abs(before.begin()->second[2]) > 0.1);
    outs.push_back(out);
  }
  auto [ok, log] = validate(outs, "x3d-4.0.xsd");
  INFO(log.substr(0, 4000));
  for (const fs::path& f : outs) CHECK_MESSAGE(ok[f.string()], f.string());
}

TEST_CASE("hanim export --html writes the page and X_ITE's files beside it") {
  TempDir tmp;
  fs::path model = hanim::test::sourceDir() / "models" / "loa1_humanoid.x3d";
  fs::path out = tmp.path / "web" / "loa1.x3d";
  fs::create_directories(out.parent_path());
  auto r = runHanim("export " + shellQuote(model.string()) + " -o " + shellQuote(out.string()) +
                    " --html");
  if (r.exitCode == 2 && r.err.find("x_ite.min.js") != std::string::npos) {
    MESSAGE("skipped: X_ITE's npm files missing (scripts/setup-web)");
    return;
  }
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  fs::path page = tmp.path / "web" / "loa1.html";
  REQUIRE(fs::exists(page));
  std::string html = slurp(page);
  CHECK(html.find("<script src=\"x_ite/x_ite.min.js\"></script>") != std::string::npos);
  // Nothing from the network (the X3D text inside names schema URLs, which nothing loads).
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
  // The scene is in the page, '<' escaped, so no "</" of the X3D can close the <script>.
  CHECK(html.find("\\u003cHAnimHumanoid") != std::string::npos);
  CHECK(html.find("</HAnimHumanoid") == std::string::npos);
  for (const char* f : {"x_ite.min.js", "x_ite.css", "hanim-file-assets.js",
                        "assets/components/HAnimComponent.min.js", "assets/lib/mikktspace_bg.wasm"})
    CHECK_MESSAGE(fs::exists(tmp.path / "web" / "x_ite" / f), f);
  std::string component = slurp(tmp.path / "web" / "x_ite/assets/components/HAnimComponent.min.js");
  CHECK(component.rfind("{\n/* X_ITE v", 0) == 0);  // wrapped in a block

  // The page is an output too: not replaced without --force.
  auto again = runHanim("export " + shellQuote(model.string()) + " -o " +
                        shellQuote((tmp.path / "web" / "other.x3d").string()) + " --html");
  CHECK(again.exitCode == 0);
  fs::remove(out);
  auto refused = runHanim("export " + shellQuote(model.string()) + " -o " +
                          shellQuote(out.string()) + " --html");
  CHECK(refused.exitCode == 1);
  CHECK(refused.err.find("loa1.html") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("hanim export upgrades PROTO humanoids; refuses VRML97 output and an existing output") {
  TempDir tmp;
  // An H-Anim 1.1 PROTO humanoid is upgraded first, with a note (x3d4_schema_test.cpp compares
  // the file with `upgrade` then `export`).
  fs::path wrl = hanim::test::sourceDir() / "models" / "course_skeleton.wrl";
  auto r = runHanim("export " + shellQuote(wrl.string()) + " -o " +
                    shellQuote((tmp.path / "c.x3d").string()));
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("note: humanoid 'Humanoid' is a PROTO instance") != std::string::npos);
  CHECK(slurp(tmp.path / "c.x3d").find("<HAnimHumanoid") != std::string::npos);

  fs::path x3d = hanim::test::sourceDir() / "models" / "loa1_humanoid.x3d";
  CHECK(runHanim("export " + shellQuote(x3d.string()) + " -o " +
                 shellQuote((tmp.path / "c.wrl").string()))
            .exitCode == 2);
  std::ofstream(tmp.path / "keep.x3d") << "keep";
  auto kept = runHanim("export " + shellQuote(x3d.string()) + " -o " +
                       shellQuote((tmp.path / "keep.x3d").string()));
  CHECK(kept.exitCode == 1);
  CHECK(slurp(tmp.path / "keep.x3d") == "keep");
  CHECK(runHanim("export " + shellQuote(x3d.string()) + " -o " +
                 shellQuote((tmp.path / "keep.x3d").string()) + " --force")
            .exitCode == 0);
  CHECK(runHanim("export --help").exitCode == 0);
}
