// Locations in X3D XML source text. libxml2 tells only the line of an element, so the reader
// walks the source once, in document order, alongside the XmlTree: every start tag is found by a
// forward scan from the previous one (comments, CDATA, PIs and the DOCTYPE are skipped), which
// gives exact line:column for elements and their attributes in linear time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "parser/diagnostic.h"

namespace hanim::parser::detail {

class XmlSource {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  explicit XmlSource(std::string_view text);

  // Line and column (1-based, bytes) of a byte offset.
  SourceLoc locAt(std::size_t offset) const;

  // Moves to the next start tag whose local name is `name` (see attributeOffset for its
  // attributes). Returns the offset of its '<', or npos when it cannot be found.
  std::size_t nextStartTag(std::string_view name);

  // Offset of the name of attribute `name` (local name) of the tag found last, or npos. The
  // attributes are scanned on the first call for a tag (ROUTEs and the like never need them).
  std::size_t attributeOffset(std::string_view name) const;

 private:
  struct RawAttr {
    std::string_view localName;
    std::size_t offset;
  };
  void scanAttributes(std::size_t pos) const;
  std::size_t skipMarkup(std::size_t lt) const;  // past a comment / CDATA / PI / declaration

  std::string_view text_;
  std::vector<std::uint32_t> lineStarts_;
  mutable std::size_t lastLine_ = 0;  // index of the line found last: lookups mostly go forward
  std::size_t cursor_ = 0;
  // The attributes of the last tag found, from tagNameEnd_, once asked for. The scan for the
  // next tag need not skip them: '<' cannot appear in an attribute value.
  std::size_t tagNameEnd_ = npos;
  mutable bool scanned_ = false;
  mutable std::vector<RawAttr> attrs_;
};

}  // namespace hanim::parser::detail
