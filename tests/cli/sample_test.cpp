// hanim sample and the clips part of hanim info, run as a program.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;

TEST_SUITE("cli") {
  TEST_CASE("hanim sample gives the interpolated joint fields at a time, in the fk JSON shape") {
    if (!hanim::test::haveShared()) return;
    const std::string f = hanim::test::external("hanimutilitykit/JoeHAnimKick1a.x3d").string();
    // 0.9325 s of a 3.73 s cycle: fraction 0.25.
    auto r = runHanim("sample " + shellQuote(f) + " --time 0.9325 --json");
    REQUIRE(r.exitCode == 0);
    auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["humanoids"].size() == 1);
    const auto& joints = j["humanoids"][0]["joints"];
    const nlohmann::json* root = nullptr;
    const nlohmann::json* knee = nullptr;
    for (const auto& jt : joints) {
      if (jt["name"] == "HumanoidRoot") root = &jt;
      if (jt["name"] == "r_knee") knee = &jt;
    }
    REQUIRE(root);
    REQUIRE(knee);
    CHECK((*root)["parent"].is_null());
    CHECK((*knee)["parent"] == "r_hip");
    CHECK((*knee)["standard_name"] == "r_knee");
    // r_kneeRotInterp key 0.25 = 0 0 1 0.
    CHECK((*knee)["rotation"][3].get<double>() == doctest::Approx(0).scale(1));
    // whole_bodyTransInterp between 0.2 (0.4 -0.04 -0.4) and 0.6 (-0.18 0.1 0), w = 0.125.
    CHECK((*root)["translation"][0].get<double>() == doctest::Approx(0.3275));
    CHECK((*root)["translation"][1].get<double>() == doctest::Approx(-0.0225));
    CHECK((*root)["translation"][2].get<double>() == doctest::Approx(-0.35));
    CHECK((*root)["matrix"].size() == 4);
    CHECK((*root)["position"].size() == 3);
  }

  TEST_CASE("hanim sample refuses an unknown clip and a bad --space with exit code 2") {
    if (!hanim::test::haveShared()) return;
    const std::string f = hanim::test::external("hanimutilitykit/JoeHAnimKick1a.x3d").string();
    CHECK(runHanim("sample " + shellQuote(f) + " --time 1 --clip Nope").exitCode == 2);
    CHECK(runHanim("sample " + shellQuote(f) + " --time 1 --space moon").exitCode == 2);
    CHECK(runHanim("sample --help").exitCode == 0);
  }

  TEST_CASE("hanim info lists BoxMan's EXTERNPROTO walk as one clip driving 17 joints") {
    if (!hanim::test::haveShared()) return;
    const std::string f = hanim::test::external("h3dapi/BoxMan.x3d").string();
    auto r = runHanim("info " + shellQuote(f) + " --json");
    auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["clips"].size() == 1);
    CHECK(j["clips"][0]["name"] == "TIMER");
    CHECK(j["clips"][0]["duration"] == 2.0);
    CHECK(j["clips"][0]["joints_driven"].size() == 17);
    CHECK(j["clips"][0]["channels"]["translation"] == 1);
    auto t = runHanim("info " + shellQuote(f));
    CHECK(t.out.find("TIMER (TimeSensor): 2 s, loop, 17 joints driven") != std::string::npos);
  }

}  // TEST_SUITE
