// Invariants the fuzz targets check on every input. Only properties the readers guarantee:
// a failed check aborts, and libFuzzer keeps the input as a crash.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/read.h"
#include "parser/scene.h"

namespace hanim::fuzz {

// The round-trip targets' reader limits: deep and long enough for real files, never a file
// read from disk.
inline parser::ReadOptions roundTripReadOptions() {
  parser::ReadOptions options;
  options.limits.maxNestingDepth = 200;
  options.limits.maxTokens = 1000 * 1000;
  options.limits.maxProtoDepth = 16;
  options.resolveExternProtos = false;  // the fuzzer must not read files
  return options;
}

[[noreturn]] inline void fail(const char* what, const parser::Diagnostic* d = nullptr) {
  std::fprintf(stderr, "fuzz invariant failed: %s\n", what);
  if (d) std::fprintf(stderr, "  %s [%s]\n", parser::format(*d).c_str(), d->code.c_str());
  std::abort();
}

#define HANIM_FUZZ_CHECK(cond, ...)                                     \
  do {                                                                  \
    if (!(cond)) ::hanim::fuzz::fail(#cond __VA_OPT__(, ) __VA_ARGS__); \
  } while (0)

// Lines a reader may count: '\n', '\r\n' and a lone '\r' each end one.
inline std::size_t lineCount(std::string_view text) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) ++n;
  return n;
}

// Every diagnostic names the file, has a code, and points inside the text. `located`: line and
// column are never 0 (true for the classic and BVH readers, whose lexers track every token;
// libxml2 sometimes reports line 0).
inline void checkDiagnostics(const parser::Diagnostics& diags, std::string_view text,
                             std::string_view file, bool located) {
  const std::size_t lines = lineCount(text);
  std::size_t errors = 0, warnings = 0;
  for (const parser::Diagnostic& d : diags.all()) {
    HANIM_FUZZ_CHECK(!d.code.empty(), &d);
    HANIM_FUZZ_CHECK(d.file == file, &d);
    HANIM_FUZZ_CHECK(!d.message.empty(), &d);
    HANIM_FUZZ_CHECK(d.loc.line <= lines, &d);
    HANIM_FUZZ_CHECK(d.loc.column <= text.size() + 1, &d);
    if (located) HANIM_FUZZ_CHECK(d.loc.line >= 1 && d.loc.column >= 1, &d);
    errors += d.severity == parser::Severity::Error;
    warnings += d.severity == parser::Severity::Warning;
  }
  HANIM_FUZZ_CHECK(errors == diags.errorCount());
  HANIM_FUZZ_CHECK(warnings == diags.warningCount());
}

// The scene graph is acyclic (scene.h promises it) and no bigger than the text could spell:
// every node and every number comes from at least one byte of it. Iterative, so a deep (but
// allowed) graph cannot overflow the checker's own stack.
inline void checkScene(const parser::Scene& scene, std::size_t textSize) {
  using parser::Node;
  std::unordered_map<const Node*, int> color;  // 1 = on the current path, 2 = done
  std::size_t numbers = 0;
  struct Frame {
    const Node* node;
    std::vector<const Node*> children;
    std::size_t next = 0;
  };
  auto childrenOf = [&](const Node& n) {
    std::vector<const Node*> c;
    for (const parser::Field& f : n.fields) {
      numbers += f.value.numbers.size();
      for (const parser::NodePtr& p : f.value.nodes)
        if (p) c.push_back(p.get());
    }
    for (const parser::FieldDecl& f : n.userFields) {
      numbers += f.value.numbers.size();
      for (const parser::NodePtr& p : f.value.nodes)
        if (p) c.push_back(p.get());
    }
    return c;
  };
  auto visit = [&](const Node* root) {
    if (!root || color[root] == 2) return;
    std::vector<Frame> path;
    color[root] = 1;
    path.push_back({root, childrenOf(*root)});
    while (!path.empty()) {
      Frame& f = path.back();
      if (f.next == f.children.size()) {
        color[f.node] = 2;
        path.pop_back();
        continue;
      }
      const Node* c = f.children[f.next++];
      int& cc = color[c];
      if (cc == 1) fail("the scene graph has a cycle");
      if (cc == 0) {
        cc = 1;
        path.push_back({c, childrenOf(*c)});
      }
    }
  };
  std::vector<const parser::Body*> bodies{&scene.body};
  while (!bodies.empty()) {
    const parser::Body* b = bodies.back();
    bodies.pop_back();
    for (const parser::Statement& s : b->statements) {
      if (const parser::NodePtr* n = std::get_if<parser::NodePtr>(&s)) {
        visit(n->get());
      } else if (auto* p = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&s)) {
        HANIM_FUZZ_CHECK(*p != nullptr);
        for (const parser::FieldDecl& d : (*p)->interface) {
          numbers += d.value.numbers.size();
          for (const parser::NodePtr& c : d.value.nodes) visit(c.get());
        }
        bodies.push_back(&(*p)->body);
      }
    }
  }
  HANIM_FUZZ_CHECK(color.size() <= textSize);
  HANIM_FUZZ_CHECK(numbers <= textSize);
}

}  // namespace hanim::fuzz
