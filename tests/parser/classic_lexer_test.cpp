#include "parser/classic_lexer.h"

#include <doctest/doctest.h>

#include <vector>

using namespace hanim::parser;

namespace {

std::vector<Token> lexAll(std::string_view text, bool x3d = true) {
  static Diagnostics diags;
  static const std::string file = "t";
  diags = {};
  ClassicLexer lex(text, 0, {1, 1}, x3d, diags, file, 1000000);
  std::vector<Token> out;
  while (!lex.peek().is(TokenKind::End)) out.push_back(lex.next());
  out.push_back(lex.next());
  return out;
}

}  // namespace

TEST_SUITE("parser") {
  TEST_CASE("classic lexer: tokens carry 1-based line and byte column") {
    auto t = lexAll("Group {\n  children [ ]\n}");
    REQUIRE(t.size() == 7);
    CHECK(t[0].isId("Group"));
    CHECK(t[0].loc.line == 1);
    CHECK(t[0].loc.column == 1);
    CHECK(t[1].is(TokenKind::LBrace));
    CHECK(t[1].loc.column == 7);
    CHECK(t[2].isId("children"));
    CHECK(t[2].loc.line == 2);
    CHECK(t[2].loc.column == 3);
    CHECK(t[3].is(TokenKind::LBracket));
    CHECK(t[4].is(TokenKind::RBracket));
    CHECK(t[5].is(TokenKind::RBrace));
    CHECK(t[5].loc.line == 3);
    CHECK(t[6].is(TokenKind::End));
  }

  TEST_CASE("classic lexer: CRLF, commas and comments are white space") {
    auto t = lexAll("a,b # comment, { [\r\n\tc\r\n");
    REQUIRE(t.size() == 4);
    CHECK(t[1].isId("b"));
    CHECK(t[1].loc.column == 3);
    CHECK(t[2].isId("c"));
    CHECK(t[2].loc.line == 2);
    CHECK(t[2].loc.column == 2);  // a tab counts as one column
  }

  TEST_CASE("classic lexer: numbers in every spelling") {
    auto t = lexAll("1 -2 +3 .5 -.5 1e3 1.5E-3 0xFF 0X1a 7.");
    REQUIRE(t.size() == 11);
    for (int i = 0; i < 10; ++i) CHECK(t[i].is(TokenKind::Number));
    CHECK(t[3].text == ".5");
    CHECK(t[7].text == "0xFF");
  }

  TEST_CASE("classic lexer: a period separates ROUTE names, a colon is a token in X3D only") {
    auto t = lexAll("ROUTE a.b TO c.set_d");
    REQUIRE(t.size() == 9);
    CHECK(t[2].is(TokenKind::Period));
    CHECK(t[7].isId("set_d"));
    auto x = lexAll("COMPONENT H-Anim:1");
    REQUIRE(x.size() == 5);
    CHECK(x[1].isId("H-Anim"));
    CHECK(x[2].is(TokenKind::Colon));
    auto v = lexAll("DEF a:b Group", false);
    REQUIRE(v.size() == 4);
    CHECK(v[1].isId("a:b"));
  }

  TEST_CASE("classic lexer: strings keep their escapes until unescaped") {
    auto t = lexAll(R"("a\"b\\c" "x
y")");
    REQUIRE(t.size() == 3);
    CHECK(t[0].is(TokenKind::String));
    CHECK(t[0].escaped);
    CHECK(unescapeString(t[0]) == "a\"b\\c");
    CHECK(unescapeString(t[1]) == "x\ny");
    CHECK(t[2].loc.line == 2);
  }

  TEST_CASE("classic lexer: Xj3D block comments #/* ... */# are skipped, lines counted") {
    auto t = lexAll("a #/* one\ntwo { [ */# b");
    REQUIRE(t.size() == 3);
    CHECK(t[1].isId("b"));
    CHECK(t[1].loc.line == 2);
    auto u = lexAll("a #/* no end\nb");  // without an end it is a line comment
    REQUIRE(u.size() == 3);
    CHECK(u[1].isId("b"));
  }

  TEST_CASE("classic lexer: identifiers may hold UTF-8 and most punctuation") {
    auto t = lexAll("cp_piece_002-FACES n\xC3\xA4me a|b");
    REQUIRE(t.size() == 4);
    CHECK(t[0].isId("cp_piece_002-FACES"));
    CHECK(t[1].isId("n\xC3\xA4me"));
    CHECK(t[2].isId("a|b"));
  }
}
