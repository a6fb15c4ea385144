#include "parser/value_text.h"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "parser/detail/number_range.h"

namespace hanim::parser {
namespace {

// XML attribute separators: white space and commas (X3D allows commas between values).
constexpr auto kSeparators = [] {
  std::array<bool, 256> t{};
  for (unsigned char c : {' ', ',', '\n', '\t', '\r'}) t[c] = true;
  return t;
}();
inline bool isSeparator(char c) { return kSeparators[static_cast<unsigned char>(c)]; }
inline bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

std::string quoted(std::string_view tok) {
  constexpr std::size_t kMax = 40;  // long junk would swamp the message
  std::string s(tok.substr(0, kMax));
  if (tok.size() > kMax) s += "...";
  return "'" + s + "'";
}

void addIssue(std::vector<ValueTextIssue>* issues, Severity s, const char* code, std::size_t offset,
              std::string message) {
  if (issues) issues->push_back({s, code, offset, std::move(message)});
}

enum class NumberStatus { Ok, Bad, NotFinite, Overflow, Underflow };

NumberStatus parseDouble(std::string_view tok, double& v) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  // from_chars rejects a leading '+', which X3D (like strtod) allows.
  if (b != e && *b == '+' && b + 1 != e && *(b + 1) != '-' && *(b + 1) != '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v, std::chars_format::general);
  if (p != e) return NumberStatus::Bad;
  if (ec == std::errc::result_out_of_range) {
    if (detail::decimalOverflows(tok)) return NumberStatus::Overflow;
    v = 0;
    return NumberStatus::Underflow;
  }
  if (ec != std::errc()) return NumberStatus::Bad;
  // from_chars also reads "nan", "inf" and "infinity", which are not X3D numbers.
  return std::isfinite(v) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

// A count or size for a message, without converting an out-of-range double to an integer.
std::string countText(double v) {
  if (v >= 0 && v < 9.0e15) return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool parseInteger(std::string_view tok, double& v) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  bool neg = false;
  if (b != e && (*b == '+' || *b == '-')) {
    neg = *b == '-';
    ++b;
  }
  int base = 10;
  if (e - b > 2 && b[0] == '0' && (b[1] == 'x' || b[1] == 'X')) {  // SFImage pixels: 0xFF8800
    base = 16;
    b += 2;
  }
  if (b == e || *b == '+' || *b == '-') return false;
  std::uint64_t u = 0;
  auto [p, ec] = std::from_chars(b, e, u, base);
  if (ec != std::errc() || p != e) return false;
  v = neg ? -static_cast<double>(u) : static_cast<double>(u);
  return true;
}

// Fast paths for the usual tokens, reading from `p` and stopping at a separator; false when the
// token needs the general path above (which also gives every message). Both give the same
// values: a decimal with at most 19 significant digits whose mantissa m fits in 53 bits and
// whose exponent e is within 22 is m * 10^e or m / 10^-e, one correctly rounded operation on
// two exact doubles (Clinger's fast path), which is what from_chars returns.
constexpr double kExactPowersOf10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline bool isDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

inline bool fastDoubleScalar(const char*& p, const char* e, double& v) {
  const char* q = p;
  bool neg = false;
  if (q != e && (*q == '-' || *q == '+')) neg = *q++ == '-';
  std::uint64_t m = 0;
  int significant = 0, exp10 = 0;
  bool anyDigit = false;
  for (; q != e && isDigit(*q); ++q) {
    anyDigit = true;
    if (m == 0 && *q == '0') continue;
    if (++significant > 19) return false;
    m = m * 10 + static_cast<unsigned>(*q - '0');
  }
  if (q != e && *q == '.') {
    for (++q; q != e && isDigit(*q); ++q) {
      anyDigit = true;
      --exp10;
      if (m == 0 && *q == '0') continue;
      if (++significant > 19) return false;
      m = m * 10 + static_cast<unsigned>(*q - '0');
    }
  }
  if (!anyDigit) return false;
  if (q != e && (*q == 'e' || *q == 'E')) {
    ++q;
    bool negExp = false;
    if (q != e && (*q == '-' || *q == '+')) negExp = *q++ == '-';
    if (q == e || !isDigit(*q)) return false;
    int x = 0;
    for (; q != e && isDigit(*q); ++q)
      if (x < 100000) x = x * 10 + (*q - '0');
    exp10 += negExp ? -x : x;
  }
  if (q != e && !isSeparator(*q)) return false;
  double d;
  if (m == 0) {
    d = 0;
  } else if (m <= (std::uint64_t{1} << 53) && exp10 >= -22 && exp10 <= 22) {
    d = static_cast<double>(m);
    d = exp10 < 0 ? d / kExactPowersOf10[-exp10] : d * kExactPowersOf10[exp10];
  } else {
    return false;
  }
  v = neg ? -d : d;
  p = q;
  return true;
}

// Decimal integers of up to 18 digits (hexadecimal and the rest go the general way).
inline bool fastIntegerScalar(const char*& p, const char* e, double& v) {
  const char* q = p;
  bool neg = false;
  if (q != e && (*q == '-' || *q == '+')) neg = *q++ == '-';
  const char* digits = q;
  std::uint64_t u = 0;
  for (; q != e && isDigit(*q); ++q) u = u * 10 + static_cast<unsigned>(*q - '0');
  if (q == digits || q - digits > 18 || (q != e && !isSeparator(*q))) return false;
  v = neg ? -static_cast<double>(u) : static_cast<double>(u);
  p = q;
  return true;
}

// The same for tokens well inside the text, eight bytes at a time: the length of a digit run is
// found without a loop (whose exit would be mispredicted about once per number, costing as
// much as the rest of the work). Little-endian only; the scalar versions are the reference.
inline std::uint64_t load8(const char* p) {
  std::uint64_t x;
  std::memcpy(&x, p, sizeof x);
  return x;
}

// Number of leading ASCII digits in x (its first byte lowest). A byte outside '0'..'9' gets its
// high bit set in one of the three terms; the borrows and carries of the whole-word arithmetic
// only reach bytes after it, which do not matter.
inline int leadingDigits(std::uint64_t x) {
  const std::uint64_t nonDigit =
      (x | (x + 0x4646464646464646u) | (x - 0x3030303030303030u)) & 0x8080808080808080u;
  return nonDigit ? std::countr_zero(nonDigit) / 8 : 8;
}

// The value of the first n (1..8) bytes of x, all digits: moved to the top so that the bytes
// below are leading zeros, then combined pairwise (2, 4, 8 digits).
inline std::uint64_t digitsValue(std::uint64_t x, int n) {
  x -= 0x3030303030303030u;
  x <<= 8 * (8 - n);
  x = (x * 10 + (x >> 8)) & 0x00FF00FF00FF00FFu;
  x = (x * 100 + (x >> 16)) & 0x0000FFFF0000FFFFu;
  return (x * 10000 + (x >> 32)) & 0xFFFFFFFFu;
}

constexpr bool kSwar = std::endian::native == std::endian::little;

// -d for a non-negative d when `negative` (-0 for 0, as the scalar versions), without a branch.
inline double withSign(double d, bool negative) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(d) |
                               (static_cast<std::uint64_t>(negative) << 63));
}
constexpr std::uint64_t kPowersOf10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};

inline bool fastDouble(const char*& p, const char* e, double& v) {
  // Room for a sign, 7 digits, a point and 8 loaded bytes; exponents and longer runs go the
  // scalar way.
  if (!kSwar || e - p < 24) return fastDoubleScalar(p, e, v);
  const char* q = p;
  const bool neg = *q == '-';
  q += neg || *q == '+';  // no branch: signs come irregularly (coordIndex "-1")
  std::uint64_t x = load8(q);
  const int n1 = leadingDigits(x);
  if (n1 == 8) return fastDoubleScalar(p, e, v);
  std::uint64_t m = n1 ? digitsValue(x, n1) : 0;
  q += n1;
  int n2 = 0;
  if (*q == '.') {
    x = load8(++q);
    n2 = leadingDigits(x);
    if (n2 == 8) return fastDoubleScalar(p, e, v);
    if (n2) m = m * kPowersOf10[n2] + digitsValue(x, n2);
    q += n2;
  }
  if (n1 + n2 == 0) return false;
  if (*q == 'e' || *q == 'E') return fastDoubleScalar(p, e, v);
  if (!isSeparator(*q)) return false;
  // At most 14 digits (below 2^53) over at most 10^7: exact, as in the scalar version.
  v = withSign(static_cast<double>(m) / kExactPowersOf10[n2], neg);
  p = q;
  return true;
}

inline bool fastInteger(const char*& p, const char* e, double& v) {
  if (!kSwar || e - p < 16) return fastIntegerScalar(p, e, v);
  const char* q = p;
  const bool neg = *q == '-';
  q += neg || *q == '+';
  const std::uint64_t x = load8(q);
  const int n = leadingDigits(x);
  if (n == 0 || n == 8) return fastIntegerScalar(p, e, v);
  q += n;
  if (!isSeparator(*q)) return false;
  v = withSign(static_cast<double>(digitsValue(x, n)), neg);
  p = q;
  return true;
}

std::string ordinalCount(double n, std::string_view what) {
  return countText(n) + " " + std::string(what) + (n == 1 ? "" : "s");
}

bool parseNumbers(std::string_view text, FieldType type, FieldValue& out,
                  std::vector<ValueTextIssue>* issues) {
  const bool isBool = isBoolType(type);
  const bool isInt = isIntegerType(type);
  const bool isImage = singleOf(type) == FieldType::SFImage;
  // SF values know their size; for lists a typical "0.1234 " token is about 6 bytes.
  out.numbers.reserve(!isMultiple(type) && !isImage ? static_cast<std::size_t>(componentCount(type))
                                                    : text.size() / 6 + 4);
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  const char* p = begin;
  bool ok = true;
  bool warnedCase = false;
  for (;;) {
    if (end - p >= 2) {  // the usual " " or ", " without a loop
      p += isSeparator(p[0]);
      p += isSeparator(p[0]);
    }
    while (p != end && isSeparator(*p)) ++p;
    if (p == end) break;
    double v = 0;
    if (!isBool && (isInt ? fastInteger(p, end, v) : fastDouble(p, end, v))) {
      out.numbers.push_back(v);
      continue;
    }
    // The general path, on the whole token.
    const std::size_t at = static_cast<std::size_t>(p - begin);
    const char* t = p;
    while (t != end && !isSeparator(*t)) ++t;
    const std::string_view tok(p, static_cast<std::size_t>(t - p));
    p = t;
    if (isBool) {
      if (tok == "true" || tok == "false") {
        v = tok[0] == 't' ? 1 : 0;
      } else if (tok == "TRUE" || tok == "FALSE") {
        v = tok[0] == 'T' ? 1 : 0;
        if (!warnedCase)
          addIssue(issues, Severity::Warning, "uppercase-bool", at,
                   quoted(tok) + " should be written in lower case in XML");
        warnedCase = true;
      } else {
        addIssue(issues, Severity::Error, "bad-bool", at, quoted(tok) + " is not true or false");
        return false;
      }
    } else if (isInt) {
      if (!parseInteger(tok, v)) {
        addIssue(issues, Severity::Error, "bad-number", at, quoted(tok) + " is not an integer");
        return false;
      }
    } else {
      switch (parseDouble(tok, v)) {
        case NumberStatus::Ok:
          break;
        case NumberStatus::Underflow:
          addIssue(issues, Severity::Warning, "number-underflow", at,
                   quoted(tok) + " is too close to zero for a double; read as 0");
          break;
        case NumberStatus::Overflow:
          addIssue(issues, Severity::Error, "bad-number", at,
                   quoted(tok) + " is out of range (too large for a double)");
          return false;
        case NumberStatus::NotFinite:
          addIssue(issues, Severity::Error, "bad-number", at,
                   quoted(tok) + " is not a number (X3D has no NaN or infinity)");
          return false;
        case NumberStatus::Bad:
          addIssue(issues, Severity::Error, "bad-number", at, quoted(tok) + " is not a number");
          return false;
      }
    }
    out.numbers.push_back(v);
  }
  const std::size_t n = out.numbers.size();
  if (isImage) {
    // width height components, then width*height pixels; MFImage repeats that.
    std::size_t i = 0;
    do {
      if (n - i < 3) {
        addIssue(issues, Severity::Error, "wrong-count", text.size(),
                 "SFImage needs width, height and components");
        return false;
      }
      double w = out.numbers[i], h = out.numbers[i + 1];
      if (w < 0 || h < 0 || out.numbers[i + 2] < 0 || out.numbers[i + 2] > 4) {
        addIssue(issues, Severity::Error, "wrong-count", 0, "bad SFImage header");
        return false;
      }
      double pixels = w * h;
      if (pixels > static_cast<double>(n - i - 3)) {
        addIssue(issues, Severity::Error, "wrong-count", text.size(),
                 "SFImage " + countText(w) + "x" + countText(h) + " needs " +
                     ordinalCount(pixels, "pixel") + ", got " + std::to_string(n - i - 3));
        return false;
      }
      i += 3 + static_cast<std::size_t>(pixels);
      if (!isMultiple(type) && i != n) {
        addIssue(issues, Severity::Error, "wrong-count", text.size(),
                 "SFImage has " + std::to_string(n - i) + " numbers too many");
        return false;
      }
    } while (i < n);
    return ok;
  }
  const std::size_t c = static_cast<std::size_t>(componentCount(type));
  if (!isMultiple(type) ? n != c : n % c != 0) {
    std::string msg =
        isMultiple(type)
            ? "expected a multiple of " + std::to_string(c) + " numbers, got " + std::to_string(n)
            : "expected " + ordinalCount(c, isBool ? "value" : "number") + ", got " +
                  std::to_string(n);
    addIssue(issues, Severity::Error, "wrong-count", text.size(), std::move(msg));
    return false;
  }
  return ok;
}

// MFString: "a" "b" with \" and \\ escapes, separated by white space or commas.
bool parseMFString(std::string_view text, FieldValue& out, std::vector<ValueTextIssue>* issues) {
  std::size_t i = 0;
  while (i < text.size() && isSpace(text[i])) ++i;
  if (i == text.size()) return true;  // empty list
  if (text[i] != '"') {
    // Forgiven authoring mistake (url='x.wrl', type='EXAMINE'): the whole text is one string.
    std::size_t end = text.size();
    while (end > i && isSpace(text[end - 1])) --end;
    out.strings.emplace_back(text.substr(i, end - i));
    addIssue(issues, Severity::Warning, "unquoted-mfstring", i,
             "MFString value without quotes, read as the single string " +
                 quoted(text.substr(i, end - i)));
    return true;
  }
  while (i < text.size()) {
    while (i < text.size() && isSeparator(text[i])) ++i;
    if (i >= text.size()) break;
    if (text[i] != '"') {
      addIssue(issues, Severity::Error, "bad-string", i,
               "expected a quoted string, found " + quoted(text.substr(i)));
      return false;
    }
    const std::size_t open = i++;
    std::string s;
    std::size_t run = i;  // copy unescaped runs in one go
    bool closed = false;
    while (i < text.size()) {
      char ch = text[i];
      if (ch == '\\' && i + 1 < text.size()) {
        s.append(text.data() + run, i - run);
        s += text[i + 1];
        i += 2;
        run = i;
      } else if (ch == '"') {
        s.append(text.data() + run, i - run);
        ++i;
        closed = true;
        break;
      } else {
        ++i;
      }
    }
    if (!closed) {
      s.append(text.data() + run, text.size() - run);
      out.strings.push_back(std::move(s));
      addIssue(issues, Severity::Error, "unterminated-string", open,
               "unterminated string in MFString");
      return false;
    }
    out.strings.push_back(std::move(s));
  }
  return true;
}

}  // namespace

bool parseValueText(std::string_view text, FieldType type, FieldValue& out,
                    std::vector<ValueTextIssue>* issues) {
  out.type = type;
  out.numbers.clear();
  out.strings.clear();
  out.nodes.clear();
  out.raw.clear();
  switch (type) {
    case FieldType::Unknown:
      out.raw.assign(text);
      return true;
    case FieldType::SFString:
      out.strings.emplace_back(text);
      return true;
    case FieldType::MFString:
      return parseMFString(text, out, issues);
    case FieldType::SFNode:
    case FieldType::MFNode: {
      std::size_t b = 0, e = text.size();
      while (b < e && isSpace(text[b])) ++b;
      while (e > b && isSpace(text[e - 1])) --e;
      std::string_view t = text.substr(b, e - b);
      if (t.empty() || t == "NULL" || t == "null") return true;
      addIssue(issues, Severity::Error, "bad-node", b,
               quoted(t) +
                   " is not a node value (nodes are child elements; only NULL may be "
                   "written as text)");
      return false;
    }
    default:
      return parseNumbers(text, type, out, issues);
  }
}

FieldValue valueFromText(std::string_view text, FieldType type) {
  FieldValue v;
  parseValueText(text, type, v, nullptr);
  return v;
}

}  // namespace hanim::parser
