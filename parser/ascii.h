// ASCII-only text helpers shared by the readers: keywords and names in VRML, BVH and HAnimMotion
// are ASCII, and locale-dependent std::tolower must not decide what matches.
#pragma once

#include <string_view>

namespace hanim::parser {

constexpr char asciiLower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

constexpr bool equalsIgnoreAsciiCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (asciiLower(a[i]) != asciiLower(b[i])) return false;
  return true;
}

constexpr bool startsWithIgnoreAsciiCase(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && equalsIgnoreAsciiCase(s.substr(0, prefix.size()), prefix);
}

}  // namespace hanim::parser
