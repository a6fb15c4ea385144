// Field values: typed (every X3D field type) and generic (fields of unknown nodes, kept as the
// source text, or as nodes when they are nodes).
#include <charconv>

#include "parser/detail/classic_parser.h"
#include "parser/detail/number_range.h"

namespace hanim::parser::detail {
namespace {

const char* ordinal(int i) {
  static const char* const k[] = {"1st", "2nd",  "3rd",  "4th",  "5th",  "6th",  "7th",  "8th",
                                  "9th", "10th", "11th", "12th", "13th", "14th", "15th", "16th"};
  return i >= 0 && i < 16 ? k[i] : "next";
}

// Decimal or 0x hexadecimal integer, optionally signed.
bool parseInteger(std::string_view s, double& out) {
  bool neg = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  }
  if (s.empty()) return false;
  std::uint64_t v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
  out = neg ? -static_cast<double>(v) : static_cast<double>(v);
  return true;
}

// `range`: set when the number is well formed but out of a double's range (1e400, 1e-400).
bool parseDouble(std::string_view s, double& out, bool* range = nullptr) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty() || s[0] == '+') return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  if (range && r.ec == std::errc::result_out_of_range && r.ptr == s.data() + s.size())
    *range = true;
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool isBoolWord(std::string_view s) { return s == "TRUE" || s == "FALSE"; }

}  // namespace

bool ClassicParser::parseNumber(FieldType single, double& out, const Token& nameTok,
                                int component) {
  const Token& t = lex_->peek();
  const int count = componentCount(single);
  auto what = [&]() {
    std::string w = "a number for ";
    if (count > 1) w += std::string("the ") + ordinal(component) + " component of ";
    w += std::string(fieldTypeName(single)) + " '" + std::string(nameTok.text) + "' (started at " +
         std::to_string(nameTok.loc.line) + ":" + std::to_string(nameTok.loc.column) + ")";
    return w;
  };
  if (!t.is(TokenKind::Number)) {
    if (t.is(TokenKind::End)) {
      if (!stopped()) error("unexpected-eof", t.loc, "unexpected end of file: expected " + what());
    } else {
      error("bad-value", t.loc, "expected " + what() + ", found " + tokenText(t));
    }
    return false;
  }
  bool ok;
  if (isIntegerType(single)) {
    ok = parseInteger(t.text, out);
    if (!ok) {
      double d;
      if (parseDouble(t.text, d)) {
        error("bad-value", t.loc,
              "expected an integer for " + std::string(fieldTypeName(single)) + " '" +
                  std::string(nameTok.text) + "', found '" + std::string(t.text) + "'");
        return false;
      }
    }
  } else {
    bool range = false;
    ok = parseDouble(t.text, out, &range);
    if (range && !decimalOverflows(t.text)) {
      warning("number-underflow", t.loc,
              "number '" + std::string(t.text) + "' is too close to zero for a double; read as 0");
      out = 0;
      ok = true;
    } else if (range) {
      error("bad-number", t.loc,
            "number '" + std::string(t.text) + "' is out of range (too large for a double)");
      return false;
    }
  }
  if (!ok) {
    error("bad-number", t.loc, "bad number '" + std::string(t.text) + "'");
    return false;
  }
  lex_->next();
  return true;
}

bool ClassicParser::parseImage(FieldValue& v, const Token& nameTok) {
  double head[3];
  for (int i = 0; i < 3; ++i)
    if (!parseNumber(FieldType::SFImage, head[i], nameTok, i)) return false;
  for (double h : head) v.numbers.push_back(h);
  if (head[0] < 0 || head[1] < 0 || head[2] < 0 || head[2] > 4) {
    error("bad-value", nameTok.loc,
          "bad SFImage header for '" + std::string(nameTok.text) +
              "': width, height >= 0 and 0..4 components expected");
    return false;
  }
  const double pixels = head[0] * head[1];
  if (pixels > static_cast<double>(text_.size())) {  // each pixel needs at least 2 bytes
    error("bad-value", nameTok.loc, "SFImage '" + std::string(nameTok.text) + "' is too large");
    return false;
  }
  v.numbers.reserve(v.numbers.size() + static_cast<std::size_t>(pixels));
  for (std::size_t i = 0; i < static_cast<std::size_t>(pixels); ++i) {
    double px;
    if (!parseNumber(FieldType::SFInt32, px, nameTok, 0)) return false;
    v.numbers.push_back(px);
  }
  return true;
}

bool ClassicParser::parseNumericElement(FieldType single, FieldValue& v, const Token& nameTok) {
  if (single == FieldType::SFImage) return parseImage(v, nameTok);
  if (single == FieldType::SFBool) {
    const Token& t = lex_->peek();
    if (t.is(TokenKind::Identifier) && isBoolWord(t.text)) {
      v.numbers.push_back(t.text == "TRUE" ? 1.0 : 0.0);
      lex_->next();
      return true;
    }
    error(t.is(TokenKind::End) ? "unexpected-eof" : "bad-value", t.loc,
          "expected TRUE or FALSE for SFBool '" + std::string(nameTok.text) + "', found " +
              tokenText(t));
    return false;
  }
  const int c = componentCount(single);
  for (int i = 0; i < c; ++i) {
    double d;
    if (!parseNumber(single, d, nameTok, i)) return false;
    v.numbers.push_back(d);
  }
  return true;
}

bool ClassicParser::skipToListEnd() {
  int depth = 0;
  while (!stopped()) {
    const Token& t = lex_->peek();
    if (t.is(TokenKind::End)) return false;
    if (depth == 0 && t.is(TokenKind::RBrace)) return false;
    if (depth == 0 && t.is(TokenKind::RBracket)) {
      lex_->next();
      return true;
    }
    if (t.is(TokenKind::LBrace) || t.is(TokenKind::LBracket)) ++depth;
    if (t.is(TokenKind::RBrace) || t.is(TokenKind::RBracket)) --depth;
    lex_->next();
  }
  return false;
}

// An MF list or a single element (when `[` is absent); `element` reads one element.
template <typename Element, typename ListError>
static bool readList(ClassicLexer& lex, Element&& element, bool& noBrackets,
                     ListError&& listError) {
  if (!lex.peek().is(TokenKind::LBracket)) {
    noBrackets = true;
    return element();
  }
  Token open = lex.next();
  for (;;) {
    const Token& t = lex.peek();
    if (t.is(TokenKind::RBracket)) {
      lex.next();
      return true;
    }
    if (t.is(TokenKind::RBrace) || t.is(TokenKind::End)) {
      listError(open, t);
      return false;
    }
    if (!element()) return false;
  }
}

bool ClassicParser::parseValue(FieldType type, FieldValue& v, const Token& nameTok) {
  v.type = type;
  if (isNodeType(type)) return parseNodeField(type, v, nameTok);
  if (isStringType(type)) return parseStringField(type, v, nameTok);
  if (!isMultiple(type)) return parseNumericElement(type, v, nameTok);
  const FieldType single = singleOf(type);
  auto listError = [&](const Token& open, const Token& t) {
    if (t.is(TokenKind::End))
      unexpectedEof("']'", open.loc);
    else
      error("unbalanced", t.loc,
            "expected ']' to close the '[' at " + std::to_string(open.loc.line) + ":" +
                std::to_string(open.loc.column) + ", found '}'");
  };
  bool inList = lex_->peek().is(TokenKind::LBracket);
  bool ok = readList(
      *lex_, [&]() { return parseNumericElement(single, v, nameTok); }, mfWithoutBrackets_,
      listError);
  if (!ok && inList) skipToListEnd();
  return ok;
}

bool ClassicParser::parseStringField(FieldType type, FieldValue& v, const Token& nameTok) {
  auto one = [&]() {
    const Token& t = lex_->peek();
    if (!t.is(TokenKind::String)) {
      error(t.is(TokenKind::End) ? "unexpected-eof" : "bad-value", t.loc,
            "expected a string for " + std::string(fieldTypeName(type)) + " '" +
                std::string(nameTok.text) + "', found " + tokenText(t));
      return false;
    }
    v.strings.push_back(unescapeString(lex_->next()));
    return true;
  };
  if (type == FieldType::SFString) return one();
  bool inList = lex_->peek().is(TokenKind::LBracket);
  bool ok = readList(*lex_, one, mfWithoutBrackets_, [&](const Token& open, const Token& t) {
    if (t.is(TokenKind::End))
      unexpectedEof("']'", open.loc);
    else
      error("unbalanced", t.loc,
            "expected ']' to close the '[' at " + std::to_string(open.loc.line) + ":" +
                std::to_string(open.loc.column) + ", found '}'");
  });
  if (!ok && inList) skipToListEnd();
  mfWithoutBrackets_ = false;  // a second string is not mistaken for a field name anyway
  return ok;
}

bool ClassicParser::parseNodeField(FieldType type, FieldValue& v, const Token& nameTok) {
  v.type = type;
  auto one = [&](bool inList) {
    const Token& t = lex_->peek();
    if (t.isId("NULL")) {
      Token nullTok = lex_->next();
      // NULL inside an MFNode list is not X3D, but X_ITE writes and reads it (USE-NULL.x3d):
      // kept as an empty slot, as the XML reader keeps <NULL/>.
      if (inList) {
        warning("null-in-list", nullTok.loc, "NULL in an MFNode list is kept as an empty slot");
        v.nodes.push_back(nullptr);
      }
      return true;
    }
    if (t.is(TokenKind::Identifier) && !isBoolWord(t.text) && t.text != "IS") {
      bool ok = true;
      if (NodePtr n = parseNodeValue(ok)) v.nodes.push_back(std::move(n));
      return ok;
    }
    error(t.is(TokenKind::End) ? "unexpected-eof" : "bad-value", t.loc,
          std::string("expected a node") + (inList ? "" : " or NULL") + " for " +
              std::string(fieldTypeName(type)) + " '" + std::string(nameTok.text) + "', found " +
              tokenText(t));
    return false;
  };
  if (type == FieldType::SFNode) return one(false);
  bool inList = lex_->peek().is(TokenKind::LBracket);
  bool dummy = false;
  bool closedByBrace = false;
  bool ok = readList(
      *lex_, [&]() { return one(true); }, dummy,
      [&](const Token& open, const Token& t) {
        if (t.is(TokenKind::End)) {
          unexpectedEof("']'", open.loc);
          return;
        }
        error("unbalanced", t.loc,
              "expected ']' to close the '[' at " + std::to_string(open.loc.line) + ":" +
                  std::to_string(open.loc.column) + ", found '}'");
        // Taken as the list's end: a '}' written for ']' leaves the enclosing node open.
        lex_->next();
        closedByBrace = true;
      });
  if (closedByBrace) return true;
  if (!ok && inList && !stopped()) skipToListEnd();
  return ok;
}

bool ClassicParser::parseGenericValue(FieldValue& v, const Token& nameTok) {
  v.type = FieldType::Unknown;
  const Token& t = lex_->peek();
  auto rawRun = [&](TokenKind kind) {
    std::uint32_t begin = t.begin, end = t.end;
    while (lex_->peek().is(kind)) end = lex_->next().end;
    v.raw = std::string(lex_->slice(begin, end));
    return true;
  };
  switch (t.kind) {
    case TokenKind::Number:
      return rawRun(TokenKind::Number);
    case TokenKind::String:
      return rawRun(TokenKind::String);
    case TokenKind::LBracket: {
      const Token& first = lex_->peek(1);
      if (first.is(TokenKind::Identifier) && !isBoolWord(first.text)) {
        return parseNodeField(FieldType::MFNode, v, nameTok);
      }
      std::uint32_t begin = t.begin, end = t.end;
      const SourceLoc openLoc = t.loc;
      int depth = 0;
      do {
        Token n = lex_->next();
        end = n.end;
        if (n.is(TokenKind::End)) {
          unexpectedEof("']'", openLoc);
          return false;
        }
        if (n.is(TokenKind::LBracket) || n.is(TokenKind::LBrace)) ++depth;
        if (n.is(TokenKind::RBracket) || n.is(TokenKind::RBrace)) --depth;
      } while (depth > 0 && !stopped());
      v.raw = std::string(lex_->slice(begin, end));
      return true;
    }
    case TokenKind::Identifier:
      if (isBoolWord(t.text)) {
        v.raw = std::string(lex_->next().text);
        return true;
      }
      if (t.text == "NULL" || t.text == "USE" || t.text == "DEF" ||
          lex_->peek(1).is(TokenKind::LBrace)) {
        // The field's type is unknown: one node is kept as a list of one, as the XML reader
        // keeps the child elements of an unknown field.
        const bool ok = parseNodeField(FieldType::SFNode, v, nameTok);
        v.type = FieldType::MFNode;
        return ok;
      }
      [[fallthrough]];
    default:
      error(t.is(TokenKind::End) ? "unexpected-eof" : "bad-value", t.loc,
            "expected a value for '" + std::string(nameTok.text) + "', found " + tokenText(t));
      return false;
  }
}

}  // namespace hanim::parser::detail
