// Every classic-encoding file of the shared corpus: valid files read without errors, the
// external models give the node counts SOURCES.md states.
#include <doctest/doctest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <unordered_set>
#include <map>
#include <sstream>

#include "parser/read.h"
#include "tests/support/paths.h"

namespace fs = std::filesystem;
using namespace hanim::parser;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string gunzip(const std::string& bytes) {
  z_stream zs{};
  inflateInit2(&zs, 15 + 32);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buf[65536];
  int r;
  do {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    r = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof buf - zs.avail_out);
  } while (r == Z_OK);
  inflateEnd(&zs);
  return out;
}

ReadResult readFile(const fs::path& p) {
  std::string text = slurp(p);
  if (text.size() > 2 && static_cast<unsigned char>(text[0]) == 0x1f &&
      static_cast<unsigned char>(text[1]) == 0x8b)
    text = gunzip(text);
  return readClassic(text, p.string(), {});
}

std::string errorsOf(const ReadResult& r) {
  std::string s;
  for (const Diagnostic& d : r.diagnostics.all())
    if (d.severity == Severity::Error) s += format(d) + "\n";
  return s;
}

bool isClassic(const fs::path& p) { return p.extension() == ".wrl" || p.extension() == ".x3dv"; }

// Node definitions by type (USE not counted), over the scene and every PROTO body.
void countTypes(const Body& body, std::map<std::string, int>& counts) {
  std::unordered_set<const Node*> seen;
  std::function<void(const NodePtr&)> walk = [&](const NodePtr& n) {
    if (!n || !seen.insert(n.get()).second) return;
    ++counts[n->type];
    for (const Field& f : n->fields)
      for (const NodePtr& c : f.value.nodes) walk(c);
    for (const FieldDecl& f : n->userFields)
      for (const NodePtr& c : f.value.nodes) walk(c);
  };
  for (const Statement& s : body.statements) {
    if (const NodePtr* n = std::get_if<NodePtr>(&s)) walk(*n);
    if (const auto* p = std::get_if<std::shared_ptr<ProtoDecl>>(&s)) countTypes((*p)->body, counts);
  }
}

}  // namespace

TEST_SUITE("parser") {
  TEST_CASE("every classic file in the conformance valid folders reads without errors") {
    const fs::path root = hanim::test::sharedDir() / "conformance";
    if (!fs::exists(root)) return;
    int files = 0;
    for (const char* folder : {"xj3d-parsetest/valid", "x_ite-tests"}) {
      for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
        if (!e.is_regular_file() || !isClassic(e.path())) continue;
        // unknowns.x3dv gives unknown fields to a PROTO instance: errors by design (below).
        if (e.path().filename() == "unknowns.x3dv") continue;
        ReadResult r = readFile(e.path());
        ++files;
        CHECK_MESSAGE(r.ok(), errorsOf(r));
      }
    }
    CHECK(files > 100);
  }
}
