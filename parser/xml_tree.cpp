// libxml2's SAX2 events into the light XmlTree (parser/detail/xml_tree.h).
//
// The handler is libxml2's default SAX2 one (xmlNewParserCtxt) with the tree-building events
// replaced, so the document node, the DTD's internal subset and entity declarations are still
// libxml2's: entity lookups, its entity loop and amplification checks and its depth limit work
// exactly as when it built the whole tree. Two details keep that true:
// - libxml2 parses an internal entity's content once, in a second parser context, to check it
//   and keep the result as the entity's children. Events from any context but ours go to the
//   default SAX2 tree builders, so that content is built as before and never enters our tree
//   (with entity substitution off, a reference is an entity reference, not its content).
// - libxml2's element depth limit lives in nodePush, which its tree builder calls per element;
//   we call nodePush too (with a placeholder node that nothing reads) so that "Excessive depth"
//   comes at the same element and position.
#include "parser/detail/xml_tree.h"

#include <libxml/SAX2.h>
#include <libxml/entities.h>
#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/xmlerror.h>

#include <climits>
#include <cstring>

namespace hanim::parser::detail {

void* XmlArena::allocate(std::size_t bytes, std::size_t align) {
  std::size_t pad = (align - reinterpret_cast<std::uintptr_t>(cur_) % align) % align;
  if (!cur_ || pad + bytes > left_) {
    std::size_t size = std::max(nextBlock_, bytes + align);
    blocks_.push_back(std::make_unique_for_overwrite<std::byte[]>(size));
    cur_ = blocks_.back().get();
    left_ = size;
    nextBlock_ = std::min<std::size_t>(nextBlock_ * 2, std::size_t{4} << 20);
    pad = (align - reinterpret_cast<std::uintptr_t>(cur_) % align) % align;
  }
  void* p = cur_ + pad;
  cur_ += pad + bytes;
  left_ -= pad + bytes;
  return p;
}

std::string_view XmlArena::copy(std::string_view s) {
  if (s.empty()) return {};
  char* p = static_cast<char*>(allocate(s.size(), 1));
  std::memcpy(p, s.data(), s.size());
  return {p, s.size()};
}

XmlTree::~XmlTree() {
  if (ctxt) xmlFreeParserCtxt(static_cast<xmlParserCtxtPtr>(ctxt));
}

namespace xml_tree_sax {

inline std::string_view view(const xmlChar* s) {
  return s ? std::string_view(reinterpret_cast<const char*>(s)) : std::string_view();
}

struct Builder {
  xmlParserCtxtPtr ctxt = nullptr;
  Diagnostics* diagnostics = nullptr;
  const std::string* file = nullptr;
  XmlArena* arena = nullptr;
  XmlNode* root = nullptr;
  struct Open {
    XmlNode* node;
    XmlNode* last;  // its last child so far
  };
  std::vector<Open> open;
  xmlNode placeholder{};  // what ctxt->node points at while we are inside an element
  // Text or CDATA not yet stored: libxml2 hands it over in pieces that coalesce.
  std::string pending;
  XmlKind pendingKind = XmlKind::Text;
  bool hasPending = false;
  std::uint32_t pendingLine = 0;
  std::string decoded;  // scratch for attribute values with references

  std::uint32_t line() const {
    return ctxt->input && ctxt->input->line > 0 ? static_cast<std::uint32_t>(ctxt->input->line) : 0;
  }

  void link(XmlNode* n) {
    if (open.empty()) {
      if (!root && n->isElement()) root = n;
      return;
    }
    Open& o = open.back();
    if (o.last)
      o.last->next = n;
    else
      o.node->children = n;
    o.last = n;
  }

  void flush() {
    if (!hasPending) return;
    hasPending = false;
    XmlNode* n = arena->make<XmlNode>();
    n->kind = pendingKind;
    n->line = pendingLine;
    n->text = arena->copy(pending);
    pending.clear();
    link(n);
  }

  void text(XmlKind kind, const xmlChar* ch, int len) {
    if (open.empty()) return;  // outside the root element: libxml2's tree drops it too
    if (!hasPending || pendingKind != kind) {
      flush();
      hasPending = true;
      pendingKind = kind;
      pendingLine = line();
    }
    pending.append(reinterpret_cast<const char*>(ch), static_cast<std::size_t>(len));
  }

  // An attribute value that libxml2 copied (it held references or white space to normalise),
  // decoded as libxml2's tree does (xmlStringLenGetNodeList): character references and
  // predefined entities become their characters, other entity references stay "&name;".
  std::string_view decode(const char* p, const char* end) {
    decoded.clear();
    auto utf8 = [&](unsigned long c) {
      if (c == 0) return;
      if (c < 0x80) {
        decoded += static_cast<char>(c);
      } else if (c < 0x800) {
        decoded += static_cast<char>(0xC0 | (c >> 6));
        decoded += static_cast<char>(0x80 | (c & 0x3F));
      } else if (c < 0x10000) {
        decoded += static_cast<char>(0xE0 | (c >> 12));
        decoded += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        decoded += static_cast<char>(0x80 | (c & 0x3F));
      } else {
        decoded += static_cast<char>(0xF0 | (c >> 18));
        decoded += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        decoded += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        decoded += static_cast<char>(0x80 | (c & 0x3F));
      }
    };
    while (p < end && *p) {
      if (*p != '&') {
        const char* run = p;
        while (p < end && *p && *p != '&') ++p;
        decoded.append(run, static_cast<std::size_t>(p - run));
        continue;
      }
      if (p + 1 < end && p[1] == '#') {
        const bool hex = p + 2 < end && p[2] == 'x';
        p += hex ? 3 : 2;
        unsigned long c = 0;
        for (; p < end && *p != ';'; ++p) {
          int d = *p >= '0' && *p <= '9'          ? *p - '0'
                  : hex && *p >= 'a' && *p <= 'f' ? *p - 'a' + 10
                  : hex && *p >= 'A' && *p <= 'F' ? *p - 'A' + 10
                                                  : -1;
          if (d < 0) {
            c = 0;
            break;
          }
          c = c * (hex ? 16 : 10) + static_cast<unsigned long>(d);
          if (c > 0x10FFFF) c = 0x110000;  // libxml2 checked the reference; no overflow here
        }
        if (p < end && *p == ';') ++p;
        if (c <= 0x10FFFF) utf8(c);
        continue;
      }
      const char* name = p + 1;
      const char* semi = name;
      while (semi < end && *semi && *semi != ';') ++semi;
      if (semi >= end || !*semi) break;  // unterminated: libxml2 stops there too
      std::string n(name, semi);
      xmlEntityPtr ent = xmlGetDocEntity(ctxt->myDoc, reinterpret_cast<const xmlChar*>(n.c_str()));
      if (ent && ent->etype == XML_INTERNAL_PREDEFINED_ENTITY && ent->content)
        decoded += reinterpret_cast<const char*>(ent->content);
      else
        decoded.append(p, static_cast<std::size_t>(semi + 1 - p));
      p = semi + 1;
    }
    return decoded;
  }

  void startElement(const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri,
                    int nbAttributes, int nbDefaulted, const xmlChar** attributes) {
    flush();
    // libxml2's depth limit ("Excessive depth in document"): it halts the parser.
    if (nodePush(ctxt, &placeholder) < 0) return;
    XmlNode* n = arena->make<XmlNode>();
    n->line = line();
    const xmlChar* name = localname;
    if (prefix && !uri) {  // an undeclared prefix: libxml2 names the element "p:name"
      if (const xmlChar* full = xmlDictQLookup(ctxt->dict, prefix, localname)) name = full;
    }
    n->name = view(name);
    // DTD-defaulted attributes come last; libxml2's tree leaves them out unless asked to.
    if (nbDefaulted != 0 && (ctxt->loadsubset & XML_COMPLETE_ATTRS) == 0)
      nbAttributes -= nbDefaulted;
    if (nbAttributes > 0) {
      XmlAttr* attrs = arena->makeArray<XmlAttr>(static_cast<std::size_t>(nbAttributes));
      for (int i = 0; i < nbAttributes; ++i) {
        const xmlChar** a = attributes + 5 * i;  // localname, prefix, URI, value, end
        XmlAttr& out = attrs[i];
        out.name = view(a[0]);
        if (a[1] && !a[2]) {
          if (const xmlChar* full = xmlDictQLookup(ctxt->dict, a[1], a[0])) out.name = view(full);
        } else if (a[1]) {
          out.prefix = view(a[1]);
        }
        const char* v = reinterpret_cast<const char*>(a[3]);
        const char* e = reinterpret_cast<const char*>(a[4]);
        // libxml2 points into its input (ending at the quote) unless it made a copy, which
        // ends with a 0.
        out.value = arena->copy(*e != 0 ? std::string_view(v, static_cast<std::size_t>(e - v))
                                        : decode(v, e));
      }
      n->attrs = attrs;
      n->attrCount = static_cast<std::uint32_t>(nbAttributes);
    }
    link(n);
    open.push_back({n, nullptr});
  }

  void endElement() {
    flush();
    nodePop(ctxt);
    if (!open.empty()) open.pop_back();
  }

  void reference(const xmlChar* name) {
    flush();
    if (open.empty() || !name || name[0] == '#') return;  // '#': a character reference node
    XmlNode* n = arena->make<XmlNode>();
    n->kind = XmlKind::EntityRef;
    n->line = line();
    n->name = arena->copy(view(name));
    link(n);
  }
};

// Our builder when the event comes from our own parser context, nullptr when it comes from
// libxml2's context for an entity's content.
Builder* ours(void* ctx) {
  auto* c = static_cast<xmlParserCtxtPtr>(ctx);
  auto* b = static_cast<Builder*>(c->_private);
  return b && b->ctxt == c ? b : nullptr;
}

void onStartElement(void* ctx, const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri,
                    int nbNamespaces, const xmlChar** namespaces, int nbAttributes, int nbDefaulted,
                    const xmlChar** attributes) {
  if (Builder* b = ours(ctx))
    b->startElement(localname, prefix, uri, nbAttributes, nbDefaulted, attributes);
  else
    xmlSAX2StartElementNs(ctx, localname, prefix, uri, nbNamespaces, namespaces, nbAttributes,
                          nbDefaulted, attributes);
}

void onEndElement(void* ctx, const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri) {
  if (Builder* b = ours(ctx))
    b->endElement();
  else
    xmlSAX2EndElementNs(ctx, localname, prefix, uri);
}

void onCharacters(void* ctx, const xmlChar* ch, int len) {
  if (Builder* b = ours(ctx))
    b->text(XmlKind::Text, ch, len);
  else
    xmlSAX2Characters(ctx, ch, len);
}

void onCdata(void* ctx, const xmlChar* ch, int len) {
  if (Builder* b = ours(ctx))
    b->text(XmlKind::Cdata, ch, len);
  else
    xmlSAX2CDataBlock(ctx, ch, len);
}

void onReference(void* ctx, const xmlChar* name) {
  if (Builder* b = ours(ctx))
    b->reference(name);
  else
    xmlSAX2Reference(ctx, name);
}

// Comments and processing instructions are not kept, but separate the text around them.
void onComment(void* ctx, const xmlChar* value) {
  if (Builder* b = ours(ctx))
    b->flush();
  else
    xmlSAX2Comment(ctx, value);
}

void onProcessingInstruction(void* ctx, const xmlChar* target, const xmlChar* data) {
  if (Builder* b = ours(ctx))
    b->flush();
  else
    xmlSAX2ProcessingInstruction(ctx, target, data);
}

void onXmlError(void* data, xmlErrorPtr e) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(data);
  auto* b = ctxt ? static_cast<Builder*>(ctxt->_private) : nullptr;
  if (!b || !e) return;
  std::string msg = e->message ? e->message : "XML error";
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  const char* code = "xml-syntax";
  if (msg.find("Excessive depth") != std::string::npos) {
    code = "too-deep";
    msg = "elements are nested too deeply (libxml2 stops at 256 levels): " + msg;
  } else if (e->code == XML_ERR_ENTITY_LOOP) {
    code = "entity-loop";
  }
  SourceLoc loc{static_cast<std::uint32_t>(e->line > 0 ? e->line : 0),
                static_cast<std::uint32_t>(e->int2 > 0 ? e->int2 : 0)};
  Severity s = e->level == XML_ERR_WARNING ? Severity::Warning : Severity::Error;
  if (s == Severity::Warning) code = "xml-warning";
  b->diagnostics->add(s, code, *b->file, loc, "XML: " + msg);
}

}  // namespace xml_tree_sax

bool parseXmlTree(std::string_view text, int flags, const std::string& file,
                  Diagnostics& diagnostics, XmlTree& tree) {
  using namespace xml_tree_sax;
  xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
  if (!ctxt) {
    diagnostics.error("xml-syntax", file, {}, "cannot create an XML parser");
    return false;
  }
  tree.ctxt = ctxt;
  Builder b;
  b.ctxt = ctxt;
  b.diagnostics = &diagnostics;
  b.file = &file;
  b.arena = &tree.arena;
  b.placeholder.type = XML_ELEMENT_NODE;
  b.open.reserve(64);
  ctxt->_private = &b;
  xmlSAXHandler* sax = ctxt->sax;
  sax->serror = onXmlError;
  sax->error = nullptr;
  sax->warning = nullptr;
  sax->startElementNs = onStartElement;
  sax->endElementNs = onEndElement;
  sax->characters = onCharacters;
  // The same function: libxml2 then does not try to tell ignorable white space apart.
  sax->ignorableWhitespace = onCharacters;
  sax->cdataBlock = onCdata;
  sax->reference = onReference;
  sax->comment = onComment;
  sax->processingInstruction = onProcessingInstruction;
  xmlDocPtr doc =
      xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), nullptr, nullptr, flags);
  b.flush();
  ctxt->_private = nullptr;
  if (!doc) {  // not well-formed: libxml2 gives no document, we keep no tree
    tree.root = nullptr;
    return false;
  }
  xmlFreeDoc(doc);  // the document node and the DTD only
  tree.root = b.root;
  return true;
}

}  // namespace hanim::parser::detail
