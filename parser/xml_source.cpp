#include "parser/detail/xml_source.h"

#include <algorithm>
#include <cstring>

namespace hanim::parser::detail {
namespace {

inline bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }
inline bool endsName(char c) { return isSpace(c) || c == '/' || c == '>' || c == '='; }

std::string_view localPart(std::string_view qname) {
  std::size_t colon = qname.find(':');
  return colon == std::string_view::npos ? qname : qname.substr(colon + 1);
}

}  // namespace

XmlSource::XmlSource(std::string_view text) : text_(text) {
  lineStarts_.reserve(text.size() / 32 + 2);
  lineStarts_.push_back(0);
  const char* b = text.data();
  const char* e = b + text.size();
  for (const char* p = b; (p = static_cast<const char*>(std::memchr(p, '\n', e - p))); ++p)
    lineStarts_.push_back(static_cast<std::uint32_t>(p - b + 1));
}

SourceLoc XmlSource::locAt(std::size_t offset) const {
  std::size_t line = lastLine_;  // 0-based index into lineStarts_
  if (offset >= lineStarts_[line]) {
    // Document-order lookups: step forward a few lines, else fall back to bisection.
    std::size_t steps = 0;
    while (line + 1 < lineStarts_.size() && lineStarts_[line + 1] <= offset && steps < 8) {
      ++line;
      ++steps;
    }
    if (line + 1 < lineStarts_.size() && lineStarts_[line + 1] <= offset) {
      auto it = std::upper_bound(lineStarts_.begin() + static_cast<std::ptrdiff_t>(line),
                                 lineStarts_.end(), offset);
      line = static_cast<std::size_t>(it - lineStarts_.begin()) - 1;
    }
  } else {
    auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    line = static_cast<std::size_t>(it - lineStarts_.begin()) - 1;
  }
  lastLine_ = line;
  return {static_cast<std::uint32_t>(line + 1),
          static_cast<std::uint32_t>(offset - lineStarts_[line] + 1)};
}

std::size_t XmlSource::skipMarkup(std::size_t lt) const {
  auto skipTo = [&](std::string_view end, std::size_t from) {
    std::size_t p = text_.find(end, from);
    return p == std::string_view::npos ? text_.size() : p + end.size();
  };
  std::string_view rest = text_.substr(lt);
  if (rest.starts_with("<!--")) return skipTo("-->", lt + 4);
  if (rest.starts_with("<![CDATA[")) return skipTo("]]>", lt + 9);
  if (rest.starts_with("<?")) return skipTo("?>", lt + 2);
  // <!DOCTYPE ...> possibly with an internal subset [...] holding quoted strings.
  std::size_t p = lt + 2;
  int bracket = 0;
  while (p < text_.size()) {
    char c = text_[p];
    if (c == '"' || c == '\'') {
      std::size_t q = text_.find(c, p + 1);
      p = q == std::string_view::npos ? text_.size() : q + 1;
      continue;
    }
    if (c == '[') ++bracket;
    if (c == ']') --bracket;
    if (c == '<' && bracket > 0 && text_.substr(p).starts_with("<!--")) {
      p = skipTo("-->", p + 4);
      continue;
    }
    if (c == '>' && bracket <= 0) return p + 1;
    ++p;
  }
  return p;
}

std::size_t XmlSource::nextStartTag(std::string_view name) {
  attrs_.clear();
  scanned_ = false;
  tagNameEnd_ = npos;
  std::size_t p = cursor_;
  const char* b = text_.data();
  while (p < text_.size()) {
    const void* hit = std::memchr(b + p, '<', text_.size() - p);
    if (!hit) break;
    std::size_t lt = static_cast<const char*>(hit) - b;
    if (lt + 1 >= text_.size()) break;
    char c = text_[lt + 1];
    if (c == '!' || c == '?') {
      p = skipMarkup(lt);
      continue;
    }
    if (c == '/') {  // end tag
      p = lt + 2;
      continue;
    }
    std::size_t e = lt + 1;
    while (e < text_.size() && !endsName(text_[e])) ++e;
    if (localPart(text_.substr(lt + 1, e - lt - 1)) == name) {
      cursor_ = e;
      tagNameEnd_ = e;
      return lt;
    }
    p = e;  // an element the tree walk skipped: keep looking
  }
  return npos;
}

void XmlSource::scanAttributes(std::size_t p) const {
  const std::size_t n = text_.size();
  while (p < n) {
    while (p < n && isSpace(text_[p])) ++p;
    if (p >= n || text_[p] == '>' || text_[p] == '/') break;
    std::size_t nameStart = p;
    while (p < n && !endsName(text_[p])) ++p;
    std::string_view qname = text_.substr(nameStart, p - nameStart);
    while (p < n && isSpace(text_[p])) ++p;
    if (p >= n || text_[p] != '=') break;  // malformed; libxml2 has reported it
    ++p;
    while (p < n && isSpace(text_[p])) ++p;
    if (p >= n || (text_[p] != '"' && text_[p] != '\'')) break;
    std::size_t close = text_.find(text_[p], p + 1);
    if (close == std::string_view::npos) break;
    p = close + 1;
    if (!qname.starts_with("xmlns")) attrs_.push_back({localPart(qname), nameStart});
  }
}

std::size_t XmlSource::attributeOffset(std::string_view name) const {
  if (!scanned_ && tagNameEnd_ != npos) scanAttributes(tagNameEnd_);
  scanned_ = true;
  for (const RawAttr& a : attrs_)
    if (a.localName == name) return a.offset;
  return npos;
}

}  // namespace hanim::parser::detail
