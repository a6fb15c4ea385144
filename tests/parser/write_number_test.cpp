#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "parser/write.h"

using hanim::parser::formatNumber;

namespace {

bool readsBackExactly(double v) {
  std::string text = formatNumber(v);
  char* end = nullptr;
  double back = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::memcmp(&back, &v, sizeof v) == 0;
}

}  // namespace

TEST_CASE("formatNumber gives the shortest text, integers without a fraction") {
  CHECK(formatNumber(0) == "0");
  CHECK(formatNumber(3) == "3");
  CHECK(formatNumber(-7) == "-7");
  CHECK(formatNumber(0.1) == "0.1");
  CHECK(formatNumber(1e-7) == "1e-07");
  CHECK(formatNumber(0.5) == "0.5");
  CHECK(formatNumber(123456789012345678.0) == "123456789012345680");
  CHECK(formatNumber(-0.0) == "-0");
}

TEST_CASE("formatNumber text reads back bit for bit") {
  for (double v : {0.1, 1e-300, 5e-324, -0.0, 123456789012345678.0, 1.0 / 3, 2.0 / 3, 1e300,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   -1.5707963267948966, 0.30000000000000004, 16777217.0, 1e23}) {
    CAPTURE(v);
    CHECK(readsBackExactly(v));
  }
}

TEST_CASE("formatNumber writes 0 for NaN and infinities, which have no spelling") {
  CHECK(formatNumber(std::numeric_limits<double>::quiet_NaN()) == "0");
  CHECK(formatNumber(std::numeric_limits<double>::infinity()) == "0");
  CHECK(formatNumber(-std::numeric_limits<double>::infinity()) == "0");
}
