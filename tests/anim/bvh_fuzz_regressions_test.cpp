// Every input in fuzz/regressions/fuzz_bvh is read again: no crash, no sanitizer report, and a
// structurally sound motion even after errors.
#include <doctest/doctest.h>

#include "anim/bvh.h"
#include "tests/support/fuzz_regressions.h"

using namespace hanim::anim;

TEST_CASE("every BVH fuzz regression input is read without a crash") {
  const auto files = hanim::test::fuzzRegressions("fuzz_bvh");
  MESSAGE(files.size() << " inputs in fuzz/regressions/fuzz_bvh");
  BvhReadLimits fuzzer;  // as in fuzz/fuzz_bvh.cpp
  fuzzer.maxJoints = 2000;
  fuzzer.maxValues = 1000 * 1000;
  for (const auto& f : files) {
    CAPTURE(f.string());
    const std::string text = hanim::test::fuzzInput(f);
    for (const BvhReadLimits& limits : {fuzzer, BvhReadLimits{}}) {
      BvhReadResult r = readBvh(text, f.filename().string(), limits);
      std::string why;
      CHECK_MESSAGE(checkBvhMotion(r.motion, &why), why);
      CHECK(r.motion.frameCount <= limits.maxValues);
      for (const auto& d : r.diagnostics.all()) CHECK(d.loc.line >= 1);
    }
  }
}
