#include "parser/value_text.h"

#include <doctest/doctest.h>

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
