// Number text for the writers: the shortest decimal that reads back (strtod) as the same double.
#include <charconv>
#include <cmath>
#include <string>

#include "parser/write.h"

namespace hanim::parser {

std::string formatNumber(double v) {
  // NaN and infinities cannot come from a valid read and have no spelling in any encoding;
  // the writers warn about them (code "non-finite-number") and write 0 so the output parses.
  if (!std::isfinite(v)) return "0";
  char buf[64];
  // Without a precision, to_chars gives the shortest text that round-trips, choosing fixed or
  // scientific notation by length; integers come out without ".0" and -0.0 as "-0".
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "0";
  return std::string(buf, end);
}

}  // namespace hanim::parser
