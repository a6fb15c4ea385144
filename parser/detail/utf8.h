// UTF-8 well-formedness, shared by the classic lexer (which warns about bad strings) and the XML
// writer (which must never write bytes an XML parser rejects).
#pragma once

#include <cstddef>
#include <string_view>

namespace hanim::parser::detail {

// Length of the well-formed UTF-8 sequence starting at s[i] with a lead byte ≥ 0x80 (2 to 4), or
// 0 when it is malformed: a stray continuation byte, an overlong form, a surrogate, a code point
// above U+10FFFF, or a truncated sequence.
inline std::size_t utf8Length(const char* s, std::size_t i, std::size_t n) {
  auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = at(0);
  std::size_t len;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > n || at(1) < lo || at(1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k)
    if (at(k) < 0x80 || at(k) > 0xBF) return 0;
  return len;
}

inline std::size_t utf8Length(std::string_view s, std::size_t i) {
  return utf8Length(s.data(), i, s.size());
}

}  // namespace hanim::parser::detail
