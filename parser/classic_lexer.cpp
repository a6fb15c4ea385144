#include "parser/classic_lexer.h"

#include <array>

#include "parser/detail/utf8.h"

namespace hanim::parser {
namespace {

// Character classes of the classic grammar (VRML97 §5.1, X3D 19776-2 §5.3).
enum : std::uint8_t {
  kIdRest = 1,   // may continue an identifier
  kIdFirst = 2,  // may start one
  kSpace = 4,    // white space (comma included)
  kNumRest = 8,  // may continue a number token (we read the longest run, then validate)
};

constexpr std::array<std::uint8_t, 256> makeClasses(bool x3d) {
  std::array<std::uint8_t, 256> c{};
  for (int i = 0x21; i < 256; ++i) c[i] = kIdRest | kIdFirst | kNumRest;
  for (unsigned char ch : std::string_view("\"#',.[\\]{}")) c[ch] = 0;
  c[0x7f] = 0;
  c['.'] = kNumRest;
  if (x3d) c[':'] = 0;
  for (unsigned char ch : std::string_view("0123456789+-")) c[ch] &= ~kIdFirst;
  for (unsigned char ch : std::string_view(" \t\r\n,\v\f")) c[ch] = kSpace;
  return c;
}

constexpr auto kVrmlClasses = makeClasses(false);
constexpr auto kX3dClasses = makeClasses(true);

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Length of the well-formed UTF-8 sequence at s[i] (a byte >= 0x80), or 0 (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF).

}  // namespace

bool isClassicIdentifier(std::string_view s, bool x3d) {
  const auto& cls = x3d ? kX3dClasses : kVrmlClasses;
  if (s.empty() || !(cls[static_cast<unsigned char>(s[0])] & kIdFirst)) return false;
  for (char c : s)
    if (!(cls[static_cast<unsigned char>(c)] & kIdRest)) return false;
  return true;
}

std::string unescapeString(const Token& t) {
  if (!t.escaped) return std::string(t.text);
  std::string out;
  out.reserve(t.text.size());
  for (std::size_t i = 0; i < t.text.size(); ++i) {
    char c = t.text[i];
    if (c == '\\' && i + 1 < t.text.size()) c = t.text[++i];
    out += c;
  }
  return out;
}

ClassicLexer::ClassicLexer(std::string_view text, std::size_t offset, SourceLoc start, bool x3d,
                           Diagnostics& diags, const std::string& file, std::size_t maxTokens)
    : text_(text),
      pos_(offset),
      lineStart_(offset + 1 - start.column),
      line_(start.line),
      x3d_(x3d),
      diags_(diags),
      file_(file),
      maxTokens_(maxTokens) {}

void ClassicLexer::fill() {
  ring_[(head_ + count_) % kLookahead] = scan();
  ++count_;
}

Token ClassicLexer::scan() {
  const auto& cls = x3d_ ? kX3dClasses : kVrmlClasses;
  const char* s = text_.data();
  const std::size_t n = text_.size();
  Token t;
  for (;;) {
    // White space and comments.
    while (pos_ < n) {
      unsigned char c = static_cast<unsigned char>(s[pos_]);
      if (cls[c] & kSpace) {
        if (c == '\n') {
          newline(pos_ + 1);
        } else if (c == '\r' && (pos_ + 1 >= n || s[pos_ + 1] != '\n')) {
          newline(pos_ + 1);  // old Mac line end
        }
        ++pos_;
      } else if (c == '#' && pos_ + 2 < n && s[pos_ + 1] == '/' && s[pos_ + 2] == '*' &&
                 text_.find("*/#", pos_ + 3) != std::string_view::npos) {
        // Xj3D's block comment `#/* ... */#`, used by some X3D 3 files. Without its end it
        // is an ordinary line comment.
        const std::size_t stop = text_.find("*/#", pos_ + 3) + 3;
        for (; pos_ < stop; ++pos_) {
          if (s[pos_] == '\n' || (s[pos_] == '\r' && (pos_ + 1 >= n || s[pos_ + 1] != '\n')))
            newline(pos_ + 1);
        }
      } else if (c == '#') {
        while (pos_ < n && s[pos_] != '\n' && s[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
    if (pos_ >= n || limitHit_) {
      endLoc_ = locAt(pos_);
      t.kind = TokenKind::End;
      t.loc = endLoc_;
      t.begin = t.end = static_cast<std::uint32_t>(n);
      return t;
    }
    if (++tokens_ > maxTokens_) {
      limitHit_ = true;
      diags_.error("too-many-tokens", file_, locAt(pos_),
                   "more than " + std::to_string(maxTokens_) + " tokens; reading stopped");
      continue;
    }
    const std::size_t start = pos_;
    const unsigned char c = static_cast<unsigned char>(s[pos_]);
    t.loc = locAt(pos_);
    t.begin = static_cast<std::uint32_t>(start);
    t.escaped = false;
    if (c == ':' && x3d_) {
      t.kind = TokenKind::Colon;
      ++pos_;
      t.text = text_.substr(start, 1);
      t.end = static_cast<std::uint32_t>(pos_);
      return t;
    }
    switch (c) {
      case '{':
        t.kind = TokenKind::LBrace;
        ++pos_;
        break;
      case '}':
        t.kind = TokenKind::RBrace;
        ++pos_;
        break;
      case '[':
        t.kind = TokenKind::LBracket;
        ++pos_;
        break;
      case ']':
        t.kind = TokenKind::RBracket;
        ++pos_;
        break;
      case '"': {
        ++pos_;
        const std::size_t first = pos_;
        bool closed = false;
        bool badUtf8 = false;  // reported once per string
        while (pos_ < n) {
          char ch = s[pos_];
          if (ch == '"') {
            closed = true;
            break;
          }
          if (ch == '\\' && pos_ + 1 < n) {
            t.escaped = true;
            ++pos_;
            ch = s[pos_];
          }
          if (static_cast<unsigned char>(ch) >= 0x80) {
            // Strings are UTF-8 (the header says utf8): kept as written, but say where not.
            const std::size_t len = detail::utf8Length(s, pos_, n);
            if (len == 0 && !badUtf8) {
              badUtf8 = true;
              diags_.warning("invalid-utf8", file_, locAt(pos_),
                             "invalid UTF-8 in a string (byte " +
                                 std::to_string(static_cast<unsigned char>(ch)) +
                                 "); kept as written");
            }
            pos_ += len > 1 ? len - 1 : 0;  // continuation bytes are never '"', '\\' or a line end
          }
          if (ch == '\n') {
            newline(pos_ + 1);
          } else if (ch == '\r' && (pos_ + 1 >= n || s[pos_ + 1] != '\n')) {
            newline(pos_ + 1);
          }
          ++pos_;
        }
        t.kind = TokenKind::String;
        t.text = text_.substr(first, pos_ - first);
        if (closed) {
          ++pos_;
        } else {
          diags_.error("unterminated-string", file_, t.loc,
                       "unterminated string: no closing '\"' before the end of the file");
        }
        break;
      }
      default: {
        const bool numberStart = isDigit(static_cast<char>(c)) ||
                                 ((c == '+' || c == '-' || c == '.') && pos_ + 1 < n &&
                                  (isDigit(s[pos_ + 1]) || (s[pos_ + 1] == '.' && c != '.' &&
                                                            pos_ + 2 < n && isDigit(s[pos_ + 2]))));
        if (numberStart) {
          ++pos_;
          while (pos_ < n && (cls[static_cast<unsigned char>(s[pos_])] & kNumRest)) ++pos_;
          t.kind = TokenKind::Number;
        } else if (c == '.') {
          t.kind = TokenKind::Period;
          ++pos_;
        } else if (cls[c] & kIdFirst) {
          ++pos_;
          while (pos_ < n && (cls[static_cast<unsigned char>(s[pos_])] & kIdRest)) ++pos_;
          t.kind = TokenKind::Identifier;
        } else {
          // Characters that cannot start any token: report once per run and skip them.
          diags_.error("bad-character", file_, t.loc,
                       c < 0x20 || c == 0x7f
                           ? "invalid control character " + std::to_string(c)
                           : std::string("unexpected character '") + static_cast<char>(c) + "'");
          ++pos_;
          while (pos_ < n) {
            unsigned char d = static_cast<unsigned char>(s[pos_]);
            if ((cls[d] & (kIdFirst | kSpace)) || d == '"' || d == '#' || d == '{' || d == '}' ||
                d == '[' || d == ']' || isDigit(static_cast<char>(d)) || d == '\n')
              break;
            ++pos_;
          }
          continue;
        }
        t.text = text_.substr(start, pos_ - start);
        break;
      }
    }
    if (t.kind != TokenKind::String) t.text = text_.substr(start, pos_ - start);
    t.end = static_cast<std::uint32_t>(pos_);
    return t;
  }
}

}  // namespace hanim::parser
