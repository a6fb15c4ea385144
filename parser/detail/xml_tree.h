// A light tree of an XML document, built straight from libxml2's SAX2 callbacks: elements with
// their attributes, text, CDATA and entity references, all in one arena. It replaces libxml2's
// own tree (xmlDoc), whose building and freeing cost more than the parse itself: one malloc per
// element, attribute, text and name-space node, and ID/ref bookkeeping we never use.
//
// What it keeps is what libxml2's tree would hold for the reader (see parser/xml_tree.cpp for
// how each SAX2 event maps), so the reader's walk and every diagnostic stay as they were:
// - element names are local names ("p:name" when the prefix p is not declared, as libxml2);
// - attribute values with character and predefined entity references decoded and any other
//   entity reference kept as "&name;" (what the reader wrote back from the tree's entity
//   reference nodes); attributes defaulted by a DTD are left out;
// - adjacent text, and adjacent CDATA, coalesce into one child as in the tree; comments and
//   processing instructions are not kept but still separate the text around them;
// - line numbers from libxml2's input at each event (an element's is where its start tag ends).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "parser/diagnostic.h"

namespace hanim::parser::detail {

enum class XmlKind : std::uint8_t { Element, Text, Cdata, EntityRef };

struct XmlAttr {
  std::string_view name;    // local name ("p:name" when the prefix is undeclared)
  std::string_view prefix;  // the prefix when it names a declared name space (xml:lang), else ""
  std::string_view value;   // decoded as described above
};

struct XmlNode {
  XmlKind kind = XmlKind::Element;
  std::uint32_t line = 0;
  std::uint32_t attrCount = 0;
  std::string_view name;  // Element: local name; EntityRef: the entity's name
  std::string_view text;  // Text / Cdata: the content
  const XmlAttr* attrs = nullptr;
  const XmlNode* children = nullptr;  // first child
  const XmlNode* next = nullptr;      // next sibling

  bool isElement() const { return kind == XmlKind::Element; }
  std::span<const XmlAttr> attributes() const { return {attrs, attrCount}; }
};

// Bump allocation for the tree: everything in it is trivially destructible and dies together.
class XmlArena {
 public:
  explicit XmlArena(std::size_t firstBlock = 64 * 1024) : nextBlock_(firstBlock) {}
  void* allocate(std::size_t bytes, std::size_t align);
  template <typename T>
  T* make() {
    return new (allocate(sizeof(T), alignof(T))) T();
  }
  template <typename T>
  T* makeArray(std::size_t n) {
    T* p = static_cast<T*>(allocate(sizeof(T) * n, alignof(T)));
    for (std::size_t i = 0; i < n; ++i) new (p + i) T();
    return p;
  }
  std::string_view copy(std::string_view s);

 private:
  std::vector<std::unique_ptr<std::byte[]>> blocks_;
  std::byte* cur_ = nullptr;
  std::size_t left_ = 0;
  std::size_t nextBlock_;
};

struct XmlTree {
  const XmlNode* root = nullptr;  // the document element
  XmlArena arena;
  // libxml2's parser context: element names point into its dictionary, so it lives as long as
  // the tree (freed by ~XmlTree).
  void* ctxt = nullptr;

  // The arena's first block fits a typical document of that size (values are most of it).
  explicit XmlTree(std::size_t textSize = 0) : arena(textSize + textSize / 2 + 64 * 1024) {}
  XmlTree(const XmlTree&) = delete;
  XmlTree& operator=(const XmlTree&) = delete;
  ~XmlTree();
};

// Locations of a tree built from another encoding's text (X3D JSON, parser/json_to_xml.cpp):
// the reader takes them from here instead of scanning XML source.
struct XmlTreeLocations {
  std::unordered_map<const XmlNode*, SourceLoc> elements;
  std::unordered_map<const XmlAttr*, SourceLoc> attributes;
};

// Parses `text` with libxml2 (flags: XML_PARSE_*) into `tree`. libxml2's errors and warnings
// go to `diagnostics` as `file:line:column` XML diagnostics. Returns false when the document
// is not well-formed (the tree is then empty), like xmlReadMemory returning no document.
bool parseXmlTree(std::string_view text, int flags, const std::string& file,
                  Diagnostics& diagnostics, XmlTree& tree);

}  // namespace hanim::parser::detail
