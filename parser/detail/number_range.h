// Telling overflow from underflow when std::from_chars says "out of range" for a decimal number
// (it says so for both): 1e400 is an error, 1e-400 is read as 0 with a warning.
#pragma once

#include <cstdint>
#include <string_view>

namespace hanim::parser::detail {

// True when `tok`, a syntactically valid decimal number that from_chars found out of range, is
// too large in magnitude (rather than too close to zero) for a double.
inline bool decimalOverflows(std::string_view tok) {
  std::size_t i = 0;
  if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) ++i;
  // Decimal exponent of the first non-zero digit: "123" -> 3, "0.001" -> -2.
  std::int64_t lead = 0;
  bool seenNonZero = false, afterPoint = false;
  for (; i < tok.size() && tok[i] != 'e' && tok[i] != 'E'; ++i) {
    const char c = tok[i];
    if (c == '.') {
      afterPoint = true;
    } else if (!seenNonZero && c == '0') {
      if (afterPoint) --lead;
    } else if (!seenNonZero) {
      seenNonZero = true;
      if (!afterPoint) lead = 1;
    } else if (!afterPoint) {
      ++lead;
    }
  }
  std::int64_t exp = 0;
  bool negExp = false;
  if (i < tok.size()) {
    ++i;
    if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) negExp = tok[i++] == '-';
    for (; i < tok.size() && tok[i] >= '0' && tok[i] <= '9'; ++i)
      if (exp < 1000000) exp = exp * 10 + (tok[i] - '0');  // far beyond any double's range
  }
  return lead + (negExp ? -exp : exp) > 0;
}

}  // namespace hanim::parser::detail
