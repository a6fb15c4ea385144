// Tokens of the VRML97 / X3D classic encoding. Tokens are views into the source text (no
// allocation per token) and carry their 1-based line and byte column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "parser/diagnostic.h"

namespace hanim::parser {

enum class TokenKind : std::uint8_t {
  End,
  Identifier,
  Number,
  String,  // text: the characters between the quotes, escapes not yet resolved
  LBrace,
  RBrace,
  LBracket,
  RBracket,
  Period,
  Colon,  // X3D only (COMPONENT name:level, UNIT); VRML97 allows ':' inside identifiers
};

struct Token {
  TokenKind kind = TokenKind::End;
  bool escaped = false;  // String holding a backslash
  std::string_view text;
  SourceLoc loc;
  std::uint32_t begin = 0;  // byte offsets of the token in the source (quotes included)
  std::uint32_t end = 0;

  bool is(TokenKind k) const { return kind == k; }
  bool isId(std::string_view s) const { return kind == TokenKind::Identifier && text == s; }
};

// The value of a string token: `\x` stands for `x` (the classic encoding escapes `"` and `\`).
std::string unescapeString(const Token& t);

// Whether `s` reads back as one identifier token (in X3D, ':' ends one). Writers check names
// that came from XML, which allows any text.
bool isClassicIdentifier(std::string_view s, bool x3d);

class ClassicLexer {
 public:
  // Lexes text[offset..]; `start` is the location of text[offset]. Lexical errors
  // (unterminated string, invalid character, token limit) go to `diags`.
  ClassicLexer(std::string_view text, std::size_t offset, SourceLoc start, bool x3d,
               Diagnostics& diags, const std::string& file, std::size_t maxTokens);

  // The k-th token ahead (k < kLookahead).
  const Token& peek(int k = 0) {
    while (count_ <= k) fill();
    return ring_[(head_ + k) % kLookahead];
  }
  Token next() {
    Token t = peek();
    head_ = (head_ + 1) % kLookahead;
    --count_;
    return t;
  }
  std::string_view text() const { return text_; }
  std::string_view slice(std::uint32_t begin, std::uint32_t end) const {
    return text_.substr(begin, end - begin);
  }
  // Where the text ends (for "unexpected end of file").
  SourceLoc endLoc() const { return endLoc_; }
  bool limitHit() const { return limitHit_; }
  std::size_t tokenCount() const { return tokens_; }

  static constexpr int kLookahead = 4;

 private:
  void fill();
  Token scan();
  void newline(std::size_t nextLineStart) {
    ++line_;
    lineStart_ = nextLineStart;
  }
  SourceLoc locAt(std::size_t pos) const {
    return {line_, static_cast<std::uint32_t>(pos - lineStart_ + 1)};
  }

  std::string_view text_;
  std::size_t pos_;
  std::size_t lineStart_;
  std::uint32_t line_;
  bool x3d_;
  Diagnostics& diags_;
  const std::string& file_;
  std::size_t maxTokens_;
  std::size_t tokens_ = 0;
  bool limitHit_ = false;
  SourceLoc endLoc_;
  Token ring_[kLookahead];
  int head_ = 0;
  int count_ = 0;
};

}  // namespace hanim::parser
