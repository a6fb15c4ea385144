// What the three writers share: which nodes need a DEF name, which nodes are PROTO instances,
// and value checks that produce the same warnings in every encoding.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "parser/diagnostic.h"
#include "parser/scene.h"
#include "parser/write.h"

namespace hanim::parser::detail::writer {

// DEF names for every node that must carry one: its own name, or a generated "_shared<N>" when
// a hand-built scene shares a node without naming it (sharing must survive the write).
class DefNames {
 public:
  explicit DefNames(const Scene& scene);
  // Empty when the node needs no DEF.
  const std::string& of(const Node& n) const;

 private:
  std::unordered_map<const Node*, std::string> names_;
};

// The DEF/USE state of one name scope (the scene, or one PROTO body): the first occurrence of a
// node in document order is written with DEF, later ones as USE.
struct Scope {
  std::unordered_set<const Node*> written;
  std::unordered_set<std::string> protoNames;  // PROTOs declared so far (visible in nested bodies)
};

// A node is written as a PROTO instance when it points at its declaration, or when it is not a
// built-in type and a PROTO of that name was declared before it.
bool isProtoInstance(const Node& n, const Scope& scope);

// A node the readers made for a USE of an IMPORTed name: no type, only the name. It is always
// written as USE (never DEF), wherever it first appears.
inline bool isImportedReference(const Node& n) { return n.type.empty() && !n.def.empty(); }

// Node type info from the node, or the node table when a hand-built node carries none.
const NodeTypeInfo* typeInfo(const Node& n);

// The type to write a declaration's value as. For a type the reader did not know, the value is
// what the reader made of it: raw text, or nodes.
inline FieldType declValueType(const FieldDecl& f) {
  return f.type == FieldType::Unknown ? f.value.type : f.type;
}

// Shared state of one writeScene call.
struct WriteContext {
  const Scene& scene;
  Diagnostics& diagnostics;
  const WriteOptions& options;
  DefNames defs;
  std::string file;  // for diagnostics: the scene's source path

  WriteContext(const Scene& s, Diagnostics& d, const WriteOptions& o)
      : scene(s), diagnostics(d), options(o), defs(s), file(s.sourcePath) {}
  void warn(std::string code, SourceLoc loc, std::string message) {
    diagnostics.warning(std::move(code), file, loc, std::move(message));
  }
  // Warns once per value holding NaN or an infinity (written as 0).
  void checkFinite(const FieldValue& v, std::string_view where, SourceLoc loc);
};

// "1 2 3" for a tuple of numbers starting at `first`; booleans are spelled by the caller.
void appendNumbers(std::string& out, const FieldValue& v, std::size_t first, std::size_t count);

// The X3D version written in headers: the option, else the scene's when it is 3.x / 4.x, else 3.3.
std::string x3dVersionFor(const Scene& scene, const WriteOptions& options);

std::string writeClassic(const Scene& scene, bool vrml97, Diagnostics& diagnostics,
                         const WriteOptions& options);
std::string writeXml(const Scene& scene, Diagnostics& diagnostics, const WriteOptions& options);
std::string writeJson(const Scene& scene, Diagnostics& diagnostics, const WriteOptions& options);

}  // namespace hanim::parser::detail::writer
