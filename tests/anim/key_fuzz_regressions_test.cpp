// Every input in fuzz/regressions/fuzz_keys (and the fuzzer's seeds) is read again against the
// fuzzer's humanoid: no crash, no sanitizer report, located diagnostics, a well-formed clip.
#include <doctest/doctest.h>

#include <filesystem>

#include "anim/key_file.h"
#include "fuzz/keys_humanoid.h"
#include "tests/support/fuzz_regressions.h"

using namespace hanim;

TEST_CASE("every key-file fuzz regression input and seed is read without a crash") {
  std::vector<std::filesystem::path> files = test::fuzzRegressions("fuzz_keys");
  const std::size_t regressions = files.size();
  for (const auto& e :
       std::filesystem::directory_iterator(test::sourceDir() / "fuzz" / "seeds" / "fuzz_keys"))
    files.push_back(e.path());
  MESSAGE(regressions << " inputs in fuzz/regressions/fuzz_keys, " << files.size() - regressions
                      << " seeds");
  const Humanoid h = fuzz::keysHumanoid();
  REQUIRE(h.jointCount() == 5);
  for (const auto& f : files) {
    CAPTURE(f.string());
    const std::string text = test::fuzzInput(f);
    Result<anim::Clip> r = anim::parseKeyFile(text, f.filename().string(), h);
    for (const auto& d : r.diagnostics.all()) {
      CHECK(d.loc.line >= 1);
      CHECK(d.loc.column >= 1);
    }
    for (const anim::Track& t : r.value.tracks) {
      CHECK(t.index >= 0);
      CHECK(t.index < h.jointCount());
      CHECK(std::is_sorted(t.keys.begin(), t.keys.end()));
    }
  }
}
