// The first line (`#VRML V2.0 utf8`, `#X3D V3.3 utf8`) and the X3D head statements.
#include <charconv>

#include "parser/detail/classic_parser.h"

namespace hanim::parser::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

bool onlyWhiteSpace(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') return false;
  return true;
}

// "V3.3" -> 3, 3.
bool parseVersion(std::string_view w, int& major, int& minor) {
  if (w.size() != 4 || w[0] != 'V' || w[2] != '.') return false;
  if (w[1] < '0' || w[1] > '9' || w[3] < '0' || w[3] > '9') return false;
  major = w[1] - '0';
  minor = w[3] - '0';
  return true;
}

}  // namespace

bool ClassicParser::readHeader() {
  const std::string_view t = text_;
  if (t.size() >= 2 && ((t[0] == '\xFF' && t[1] == '\xFE') || (t[0] == '\xFE' && t[1] == '\xFF'))) {
    error("utf16", {1, 1},
          "the file is UTF-16 (byte-order mark); VRML97 and X3D classic files must be UTF-8");
    return false;
  }
  std::size_t p = t.starts_with("\xEF\xBB\xBF") ? 3 : 0;  // UTF-8 BOM: columns start after it
  if (onlyWhiteSpace(t.substr(p))) {
    error("empty-file", {1, 1}, "empty file: expected '#VRML V2.0 utf8' or '#X3D V4.0 utf8'");
    return false;
  }
  if (t[p] != '#') {
    error("not-vrml", {1, 1},
          t[p] == '<' ? "not a VRML97 or X3D classic file (XML content?): the first line must "
                        "be '#VRML V2.0 utf8' or '#X3D V4.0 utf8'"
                      : "not a VRML97 or X3D classic file: the first line must be "
                        "'#VRML V2.0 utf8' or '#X3D V4.0 utf8'");
    return false;
  }
  std::size_t e = t.find_first_of("\r\n", p);
  if (e == std::string_view::npos) e = t.size();
  const std::string_view line = t.substr(p, e - p);
  auto col = [&](std::size_t i) { return SourceLoc{1, static_cast<std::uint32_t>(i + 1)}; };

  std::size_t i;
  if (line.starts_with("#VRML")) {
    x3d_ = false;
    i = 5;
  } else if (line.starts_with("#X3D")) {
    x3d_ = true;
    i = 4;
  } else {
    error("bad-header", {1, 1},
          "bad header: the first line must be '#VRML V2.0 utf8' or '#X3D V4.0 utf8'");
    return false;
  }
  bool extraSpace = false;
  auto skipBlanks = [&](const char* what) {
    if (i >= line.size() || !isBlank(line[i])) {
      error("bad-header", col(i), std::string("bad header: expected a space and ") + what);
      return false;
    }
    std::size_t s = i;
    while (i < line.size() && isBlank(line[i])) ++i;
    if (i - s > 1 || line[s] == '\t') extraSpace = true;
    return true;
  };
  if (!skipBlanks(x3d_ ? "the version (V3.0 ... V4.1)" : "the version 'V2.0'")) return false;
  std::size_t v = i;
  while (i < line.size() && !isBlank(line[i])) ++i;
  const std::string_view version = line.substr(v, i - v);
  int major = 0, minor = 0;
  bool okVersion = parseVersion(version, major, minor);
  if (!x3d_ && okVersion && major == 1) {
    error("unsupported-version", col(v), "VRML 1.0 is not supported (only VRML97, V2.0)");
    return false;
  }
  if (!okVersion || (!x3d_ && (major != 2 || minor != 0)) || (x3d_ && (major < 3 || major > 4))) {
    error("bad-header", col(v),
          "bad header: expected the version " + std::string(x3d_ ? "V3.0 ... V4.1" : "V2.0") +
              " here, found '" + std::string(version) + "'");
    return false;
  }
  versionMajor_ = major;
  versionMinor_ = minor;
  if (!skipBlanks("the encoding 'utf8'")) return false;
  std::size_t enc = i;
  while (i < line.size() && !isBlank(line[i])) ++i;
  if (line.substr(enc, i - enc) != "utf8") {
    error("bad-header", col(enc),
          "bad header: expected the encoding 'utf8', found '" +
              std::string(line.substr(enc, i - enc)) + "'");
    return false;
  }
  if (extraSpace)
    warning("header-spacing", {1, 1}, "the header words should be separated by single spaces");
  scene_.encoding = x3d_ ? Encoding::Classic : Encoding::Vrml97;
  scene_.version = std::string(version.substr(1));
  headerEnd_ = e;
  headerEndLoc_ = col(e - p);
  return true;
}

void ClassicParser::readX3dHead() {
  const Token& t = lex_->peek();
  if (t.isId("PROFILE")) {
    headStatement(lex_->next());
  } else {
    error("missing-profile", t.loc,
          "PROFILE statement required after the X3D header (e.g. 'PROFILE Immersive')");
  }
  while (!stopped()) {
    const Token& n = lex_->peek();
    if (!(n.isId("COMPONENT") || n.isId("UNIT") || n.isId("META"))) break;
    headStatement(lex_->next());
  }
}

// Consumes the rest of a PROFILE / COMPONENT / UNIT / META statement that began with kw.
bool ClassicParser::headStatement(const Token& kw) {
  if (kw.text == "PROFILE") {
    Token name;
    if (!expectId("a profile name after PROFILE", name)) return true;
    if (!scene_.profile.empty())
      warning("duplicate-profile", kw.loc, "a second PROFILE statement replaces the first");
    scene_.profile = std::string(name.text);
    return true;
  }
  if (kw.text == "COMPONENT") {
    Component c;
    c.loc = kw.loc;
    Token name;
    if (!expectId("a component name after COMPONENT", name)) return true;
    c.name = std::string(name.text);
    if (!lex_->peek().is(TokenKind::Colon)) {
      error("bad-statement", lex_->peek().loc,
            "expected ':' and a level after COMPONENT " + c.name);
      return true;
    }
    lex_->next();
    const Token& lv = lex_->peek();
    int level = 0;
    auto r = std::from_chars(lv.text.data(), lv.text.data() + lv.text.size(), level);
    if (!lv.is(TokenKind::Number) || r.ptr != lv.text.data() + lv.text.size()) {
      error("bad-statement", lv.loc, "expected a component level (an integer) after ':'");
      return true;
    }
    lex_->next();
    c.level = level;
    scene_.components.push_back(std::move(c));
    return true;
  }
  if (kw.text == "UNIT") {
    Unit u;
    u.loc = kw.loc;
    Token cat, name;
    if (!expectId("a unit category after UNIT", cat)) return true;
    if (!expectId("a unit name", name)) return true;
    const Token& f = lex_->peek();
    double factor = 0;
    auto r = std::from_chars(f.text.data(), f.text.data() + f.text.size(), factor);
    if (!f.is(TokenKind::Number) || r.ptr != f.text.data() + f.text.size() || factor <= 0) {
      error("bad-statement", f.loc, "expected a positive conversion factor for UNIT");
      return true;
    }
    lex_->next();
    u.category = std::string(cat.text);
    u.name = std::string(name.text);
    u.conversionFactor = factor;
    scene_.units.push_back(std::move(u));
    return true;
  }
  if (kw.text == "META") {
    Meta m;
    m.loc = kw.loc;
    for (std::string* s : {&m.name, &m.content}) {
      const Token& st = lex_->peek();
      if (!st.is(TokenKind::String)) {
        error("bad-statement", st.loc, "expected two strings after META (name and content)");
        return true;
      }
      *s = unescapeString(lex_->next());
    }
    scene_.metas.push_back(std::move(m));
    return true;
  }
  return false;
}

}  // namespace hanim::parser::detail
