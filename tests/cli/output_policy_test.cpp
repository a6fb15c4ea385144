// The writing verbs share one output policy (cli/output_file.h): an existing file is kept unless
// --force is given, an output never replaces the input, and a failed run leaves nothing behind.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

using hanim::test::runHanim;
using hanim::test::shellQuote;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  // Per process: ctest runs the cases in parallel, and one case's atomic write must not show up
  // as another case's leftover temporary.
  const fs::path dir =
      fs::temp_directory_path() / ("hanim_output_policy_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string model(const char* f) { return (hanim::test::sourceDir() / "models" / f).string(); }

// Leftover temporary files of an atomic write ("." NAME ".tmp.XXXXXX").
int temporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}

}  // namespace

TEST_CASE("convert and reach keep an existing output unless --force") {
  const fs::path out = scratch("kept.x3dv");
  { std::ofstream(out) << "precious"; }
  auto r = runHanim("convert " + shellQuote(model("loa1_humanoid.x3d")) + " " +
                    shellQuote(out.string()));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("use --force") != std::string::npos);
  CHECK(slurp(out) == "precious");

  const fs::path pose = scratch("kept.json");
  { std::ofstream(pose) << "precious"; }
  r = runHanim("reach " + shellQuote(model("loa1_humanoid.x3d")) +
               " --effector l_wrist --target 0.3,1.1,0.2 -o " + shellQuote(pose.string()));
  CHECK(r.exitCode == 1);
  CHECK(slurp(pose) == "precious");

  r = runHanim("convert " + shellQuote(model("loa1_humanoid.x3d")) + " " +
               shellQuote(out.string()) + " --force");
  CHECK(r.exitCode == 0);
  CHECK(slurp(out).rfind("#X3D V", 0) == 0);
  CHECK(temporaries(out.parent_path()) == 0);
}

TEST_CASE("an output never replaces the input, even with --force") {
  const fs::path in = scratch("input.x3d");
  fs::copy_file(model("loa1_humanoid.x3d"), in);
  const std::string before = slurp(in);
  const fs::path alias = in.parent_path() / "." / "input.x3d";
  auto r = runHanim("convert " + shellQuote(in.string()) + " " + shellQuote(alias.string()) +
                    " --force");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("replace the input") != std::string::npos);
  CHECK(slurp(in) == before);
}

TEST_CASE("a failed conversion leaves no output and no temporary file") {
  const fs::path bad = scratch("bad.x3dv");
  {
    std::ofstream(bad)
        << "#X3D V3.3 utf8\nTransform { children [ Shape { geometry Box { size 1 } ] }\n";
  }
  const fs::path out = scratch("never.x3d");
  auto r = runHanim("convert " + shellQuote(bad.string()) + " " + shellQuote(out.string()));
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("bad.x3dv:") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(temporaries(out.parent_path()) == 0);
}
