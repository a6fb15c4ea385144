#include "parser/value_text.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace hanim::parser;

namespace {
FieldValue parseOk(std::string_view text, FieldType t) {
  FieldValue v;
  std::vector<ValueTextIssue> issues;
  CHECK(parseValueText(text, t, v, &issues));
  CHECK(issues.empty());
  return v;
}
ValueTextIssue parseIssue(std::string_view text, FieldType t, bool expectOk = false) {
  FieldValue v;
  std::vector<ValueTextIssue> issues;
  CHECK(parseValueText(text, t, v, &issues) == expectOk);
  REQUIRE(issues.size() == 1);
  return issues[0];
}
}  // namespace

TEST_CASE("numbers are separated by white space and commas") {
  FieldValue v = parseOk(" 0 1, 0 ,\n1.5e1\t-2 +3 .5", FieldType::MFFloat);
  CHECK(v.numbers == std::vector<double>{0, 1, 0, 15, -2, 3, 0.5});
  CHECK(parseOk("0 1 0 3.14159", FieldType::SFRotation).numbers.size() == 4);
  CHECK(parseOk("1 2 3, 4 5 6,", FieldType::MFVec3f).size() == 2);
  CHECK(parseOk("", FieldType::MFInt32).numbers.empty());
  CHECK(parseOk("0 1 -1 0x1F", FieldType::MFInt32).numbers == std::vector<double>{0, 1, -1, 31});
}

TEST_CASE("a bad number is reported at its offset") {
  ValueTextIssue i = parseIssue("(0.5 0.5 0.5)", FieldType::SFColor);
  CHECK(std::string(i.code) == "bad-number");
  CHECK(i.offset == 0);
  i = parseIssue("1 2 x", FieldType::SFVec3f);
  CHECK(i.offset == 4);
  i = parseIssue("1.5", FieldType::SFInt32);
  CHECK(std::string(i.code) == "bad-number");
}

TEST_CASE("SF values need exactly their component count and MF values a multiple of it") {
  CHECK(std::string(parseIssue("0 0", FieldType::SFVec3f).code) == "wrong-count");
  CHECK(std::string(parseIssue("0 0 0 0", FieldType::SFVec3f).code) == "wrong-count");
  CHECK(std::string(parseIssue("1 2 3 4", FieldType::MFVec3f).code) == "wrong-count");
}

TEST_CASE("booleans are true/false, and TRUE/FALSE is accepted with a warning") {
  CHECK(parseOk("true false", FieldType::MFBool).numbers == std::vector<double>{1, 0});
  ValueTextIssue w = parseIssue("TRUE", FieldType::SFBool, true);
  CHECK(w.severity == Severity::Warning);
  CHECK(std::string(w.code) == "uppercase-bool");
  CHECK(std::string(parseIssue("yes", FieldType::SFBool).code) == "bad-bool");
}

TEST_CASE("SFString is the raw text and MFString is a list of quoted strings with escapes") {
  CHECK(parseOk("a \"b\" c", FieldType::SFString).strings == std::vector<std::string>{"a \"b\" c"});
  FieldValue v = parseOk(R"("a b", "c\"d" "e\\f" "")", FieldType::MFString);
  CHECK(v.strings == std::vector<std::string>{"a b", "c\"d", "e\\f", ""});
  CHECK(parseOk("  ", FieldType::MFString).strings.empty());
}

TEST_CASE("an MFString without quotes is one string, with a warning") {
  FieldValue v;
  std::vector<ValueTextIssue> issues;
  CHECK(parseValueText("MIDDLE", FieldType::MFString, v, &issues));
  CHECK(v.strings == std::vector<std::string>{"MIDDLE"});
  REQUIRE(issues.size() == 1);
  CHECK(std::string(issues[0].code) == "unquoted-mfstring");
  CHECK(issues[0].severity == Severity::Warning);
}

TEST_CASE("an unclosed MFString quote is an error at the quote") {
  ValueTextIssue i = parseIssue("\"a\" \"ControllableTimeSensor.x3dv", FieldType::MFString);
  CHECK(std::string(i.code) == "unterminated-string");
  CHECK(i.offset == 4);
  CHECK(std::string(parseIssue("\"a\" b", FieldType::MFString).code) == "bad-string");
}

TEST_CASE("SFImage is width height components and the pixels") {
  FieldValue v = parseOk("2 1 3 0xFF0000 0x00FF00", FieldType::SFImage);
  CHECK(v.numbers == std::vector<double>{2, 1, 3, 0xFF0000, 0x00FF00});
  CHECK(parseOk("1 1 1 0 2 1 1 3 4", FieldType::MFImage).size() == 2);
  CHECK(std::string(parseIssue("2 2 1 0 0 0", FieldType::SFImage).code) == "wrong-count");
}

TEST_CASE("node fields accept only NULL as text; Unknown keeps the raw text") {
  CHECK(parseOk("NULL", FieldType::SFNode).nodes.empty());
  CHECK(std::string(parseIssue("Box", FieldType::SFNode).code) == "bad-node");
  CHECK(parseOk("1, two", FieldType::Unknown).raw == "1, two");
  CHECK(valueFromText("0 1 0", FieldType::SFVec3f).numbers == std::vector<double>{0, 1, 0});
}

TEST_CASE("every number reads as std::from_chars and strtod read it, fast path or not") {
  // The reader takes a short cut for common decimals (exact mantissa and power of ten); it
  // must agree bit for bit with the full conversions on every shape of token, including the
  // edges of the short cut: 19/20 significant digits, 2^53, exponents 22/23, zeros, signs.
  std::vector<std::string> tokens = {"0",
                                     "-0",
                                     "+0",
                                     "0.0",
                                     "-0.0",
                                     ".5",
                                     "5.",
                                     "-.5",
                                     "+.5",
                                     "1e0",
                                     "1E5",
                                     "1e+5",
                                     "1e-5",
                                     "0.1",
                                     "0.2",
                                     "0.3",
                                     "1.7976931348623157e308",
                                     "2.2250738585072014e-308",
                                     "4.9e-324",
                                     "9007199254740992",
                                     "9007199254740993",
                                     "9007199254740991.5",
                                     "1e22",
                                     "1e23",
                                     "1e-22",
                                     "1e-23",
                                     "123456789012345678",
                                     "1234567890123456789",
                                     "12345678901234567890",
                                     "0.1234567890123456789",
                                     "0.00000000000000000000000001",
                                     "00000000000000000000000123.5",
                                     "3.14159265358979323846",
                                     "1.000000000000000000000000",
                                     "-1.5e-7",
                                     "6.02214076e23",
                                     "0.000123",
                                     "100000000000000000000000",
                                     "7e-10",
                                     "0.30000000000000004",
                                     "1e308",
                                     "0e999"};
  std::uint64_t state = 0x9E3779B97F4A7C15u;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  for (int i = 0; i < 20000; ++i) {
    // Random digits, point and exponent: mostly inside the short cut, many just outside.
    std::string t;
    if (next() % 4 == 0) t += '-';
    int intDigits = static_cast<int>(next() % 12), fracDigits = static_cast<int>(next() % 14);
    for (int d = 0; d < intDigits; ++d) t += static_cast<char>('0' + next() % 10);
    if (fracDigits > 0 || intDigits == 0) {
      t += '.';
      for (int d = 0; d < std::max(fracDigits, 1); ++d) t += static_cast<char>('0' + next() % 10);
    }
    if (next() % 3 == 0) t += "e" + std::to_string(static_cast<int>(next() % 61) - 30);
    tokens.push_back(t);
  }
  std::string list;
  for (const std::string& t : tokens) list += t + ' ';
  FieldValue v = parseOk(list, FieldType::MFDouble);
  REQUIRE(v.numbers.size() == tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    double expected = std::strtod(t.c_str(), nullptr);
    CAPTURE(t);
    CHECK(std::memcmp(&v.numbers[i], &expected, sizeof expected) == 0);  // -0 too
  }
  // Integers likewise, against strtod of the same digits (exact below 2^53, rounded alike above).
  std::vector<std::string> intTokens;
  std::string intList;
  for (int i = 0; i < 20000; ++i) {
    std::string t = next() % 5 == 0 ? "-" : next() % 9 == 0 ? "+" : "";
    const int digits = 1 + static_cast<int>(next() % (next() % 4 == 0 ? 19 : 9));
    for (int d = 0; d < digits; ++d) t += static_cast<char>('0' + next() % 10);
    intTokens.push_back(t);
    intList += t + (next() % 2 ? ", " : " ");
  }
  FieldValue parsedInts = parseOk(intList, FieldType::MFInt32);
  REQUIRE(parsedInts.numbers.size() == intTokens.size());
  for (std::size_t i = 0; i < intTokens.size(); ++i) {
    double expected = std::strtod(intTokens[i].c_str(), nullptr);
    CAPTURE(intTokens[i]);
    CHECK(std::memcmp(&parsedInts.numbers[i], &expected, sizeof expected) == 0);
  }
  // Integers: the short cut stops at 18 digits; hexadecimal goes the long way.
  FieldValue ints = parseOk("0 -0 7 +7 -123456789012345678 1234567890123456789 0x10 2147483647",
                            FieldType::MFInt32);
  CHECK(ints.numbers == std::vector<double>{0, 0, 7, 7, -123456789012345678.0,
                                            1234567890123456789.0, 16, 2147483647});
  CHECK(std::signbit(ints.numbers[1]));
}
