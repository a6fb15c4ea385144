#include <doctest/doctest.h>

#include <algorithm>
#include <limits>

#include "parser/write.h"
#include "tests/support/scene_builder.h"

using namespace hanim::parser;
using namespace hanim::test;

namespace {

using A = AccessType;
using T = FieldType;

// Transform with a shared Box, a ROUTE: the DEF/USE basics.
Scene sharedBoxScene() {
  Scene s;
  s.encoding = Encoding::Classic;
  s.version = "3.3";
  s.profile = "Interchange";
  NodePtr box = set(node("Box", "B"), "size", nums(T::SFVec3f, {1, 2, 3}));
  NodePtr t = node("Transform", "T");
  set(t, "translation", nums(T::SFVec3f, {0.5, -1, 2e-7}));
  set(t, "children",
      kids(T::MFNode, {set(node("Shape"), "geometry", kids(T::SFNode, {box})),
                       set(node("Shape"), "geometry", kids(T::SFNode, {box}))}));
  add(s, t);
  add(s, Route{"T", "translation_changed", "T", "set_translation", {}});
  return s;
}

}  // namespace

TEST_CASE("the classic writer writes DEF on the first occurrence and USE after") {
  Diagnostics d;
  std::string text = writeScene(sharedBoxScene(), Encoding::Classic, d);
  CHECK(text ==
        "#X3D V3.3 utf8\n"
        "PROFILE Interchange\n"
        "DEF T Transform {\n"
        "  translation 0.5 -1 2e-07\n"
        "  children [\n"
        "    Shape {\n"
        "      geometry DEF B Box {\n"
        "        size 1 2 3\n"
        "      }\n"
        "    }\n"
        "    Shape {\n"
        "      geometry USE B\n"
        "    }\n"
        "  ]\n"
        "}\n"
        "ROUTE T.translation_changed TO T.set_translation\n");
  CHECK(d.empty());
}

TEST_CASE("the classic writer spells every field type") {
  Scene s;
  NodePtr n = unknownNode("Everything");
  n->unknownType = false;  // a hand-built node of an unlisted type: typed fields, no info
  set(n, "b", nums(T::SFBool, {1}));
  set(n, "bs", nums(T::MFBool, {0, 1}));
  set(n, "i", nums(T::SFInt32, {-7}));
  set(n, "is", nums(T::MFInt32, {1, 2, 3}));
  set(n, "f", nums(T::SFFloat, {0.25}));
  set(n, "d", nums(T::SFDouble, {0.1}));
  set(n, "t", nums(T::SFTime, {-1}));
  set(n, "s", strs(T::SFString, {"say \"hi\" \\ bye"}));
  set(n, "ss", strs(T::MFString, {"a", "b c"}));
  set(n, "v2", nums(T::MFVec2f, {1, 2, 3, 4}));
  set(n, "r", nums(T::SFRotation, {0, 1, 0, 3.14}));
  set(n, "c4", nums(T::SFColorRGBA, {1, 0, 0, 0.5}));
  set(n, "img", nums(T::SFImage, {2, 1, 1, 255, 0}));
  set(n, "imgs", nums(T::MFImage, {1, 1, 1, 7, 1, 2, 1, 8, 9}));
  set(n, "m3", nums(T::SFMatrix3f, {1, 0, 0, 0, 1, 0, 0, 0, 1}));
  set(n, "empty", nums(T::MFFloat, {}));
  set(n, "none", kids(T::SFNode, {}));
  set(n, "kids", kids(T::MFNode, {}));
  add(s, n);
  Diagnostics d;
  std::string text = writeScene(s, Encoding::Classic, d);
  CHECK(text ==
        "#X3D V3.3 utf8\n"
        "PROFILE Immersive\n"
        "Everything {\n"
        "  b TRUE\n"
        "  bs [ FALSE TRUE ]\n"
        "  i -7\n"
        "  is [ 1 2 3 ]\n"
        "  f 0.25\n"
        "  d 0.1\n"
        "  t -1\n"
        "  s \"say \\\"hi\\\" \\\\ bye\"\n"
        "  ss [ \"a\" \"b c\" ]\n"
        "  v2 [ 1 2, 3 4 ]\n"
        "  r 0 1 0 3.14\n"
        "  c4 1 0 0 0.5\n"
        "  img 2 1 1 255 0\n"
        "  imgs [ 1 1 1 7, 1 2 1 8 9 ]\n"
        "  m3 1 0 0 0 1 0 0 0 1\n"
        "  empty [ ]\n"
        "  none NULL\n"
        "  kids [ ]\n"
        "}\n");
}

TEST_CASE("the classic writer writes PROTO, instances with IS, EXTERNPROTO and Script fields") {
  Scene s;
  s.version = "4.0";
  s.profile = "Immersive";
  s.components.push_back({"HAnim", 1, {}});
  s.units.push_back({"length", "centimetres", 0.01, {}});
  s.metas.push_back({"title", "a \"test\"", {}, {}});
  auto p = std::make_shared<ProtoDecl>();
  p->name = "Joint";
  p->interface.push_back(decl(A::InputOutput, T::SFVec3f, "pos", nums(T::SFVec3f, {0, 0, 0})));
  p->interface.push_back(decl(A::InputOnly, T::SFBool, "go"));
  p->interface.push_back(decl(A::InitializeOnly, T::MFNode, "kids"));
  NodePtr body = node("Transform");
  body->is.push_back({"translation", "pos", {}});
  body->is.push_back({"children", "kids", {}});
  p->body.statements.push_back(body);
  NodePtr script = node("Script", "S");
  set(script, "url", strs(T::MFString, {"ecmascript: function go(v) {}"}));
  script->userFields.push_back(decl(A::InputOnly, T::SFBool, "go"));
  script->userFields.push_back(decl(A::InitializeOnly, T::SFFloat, "k", nums(T::SFFloat, {2})));
  script->is.push_back({"go", "go", {}});
  p->body.statements.push_back(script);
  add(s, p);
  auto e = std::make_shared<ProtoDecl>();
  e->name = "Far";
  e->external = true;
  e->interface.push_back(decl(A::InputOutput, T::SFFloat, "x"));
  e->urls = {"far.x3dv#Far", "http://example.org/far.x3dv"};
  add(s, e);
  NodePtr j = instance(*p, "J");
  set(j, "pos", nums(T::SFVec3f, {1, 2, 3}));
  set(j, "kids", kids(T::MFNode, {instance(*e)}));
  add(s, j);
  add(s, Import{"I", "exported", "local", {}});
  add(s, Export{"J", "", {}});
  Diagnostics d;
  std::string text = writeScene(s, Encoding::Classic, d);
  CHECK(text ==
        "#X3D V4.0 utf8\n"
        "PROFILE Immersive\n"
        "COMPONENT HAnim:1\n"
        "UNIT length centimetres 0.01\n"
        "META \"title\" \"a \\\"test\\\"\"\n"
        "PROTO Joint [\n"
        "  inputOutput SFVec3f pos 0 0 0\n"
        "  inputOnly SFBool go\n"
        "  initializeOnly MFNode kids [ ]\n"
        "]\n"
        "{\n"
        "  Transform {\n"
        "    translation IS pos\n"
        "    children IS kids\n"
        "  }\n"
        "  DEF S Script {\n"
        "    url [ \"ecmascript: function go(v) {}\" ]\n"
        "    inputOnly SFBool go IS go\n"
        "    initializeOnly SFFloat k 2\n"
        "  }\n"
        "}\n"
        "EXTERNPROTO Far [\n"
        "  inputOutput SFFloat x\n"
        "] [ \"far.x3dv#Far\" \"http://example.org/far.x3dv\" ]\n"
        "DEF J Joint {\n"
        "  pos 1 2 3\n"
        "  kids [\n"
        "    Far { }\n"
        "  ]\n"
        "}\n"
        "IMPORT I.exported AS local\n"
        "EXPORT J\n");
  CHECK(d.empty());

  SUBCASE("VRML97 uses its keywords and warns about what it cannot express") {
    Diagnostics w;
    std::string vrml = writeScene(s, Encoding::Vrml97, w);
    CHECK(vrml.rfind("#VRML V2.0 utf8\n# PROFILE Immersive\n# COMPONENT HAnim:1\n"
                     "# UNIT length centimetres 0.01\n# META \"title\" \"a \\\"test\\\"\"\n"
                     "PROTO Joint [\n  exposedField SFVec3f pos 0 0 0\n"
                     "  eventIn SFBool go\n  field MFNode kids [ ]\n]\n",
                     0) == 0);
    CHECK(vrml.find("    eventIn SFBool go IS go\n    field SFFloat k 2\n") != std::string::npos);
    CHECK(vrml.find("  exposedField SFFloat x\n") != std::string::npos);
    CHECK(vrml.find("IMPORT I.exported AS local\nEXPORT J\n") != std::string::npos);
    // profile, COMPONENT, UNIT, META, IMPORT, EXPORT
    int count = 0;
    for (const Diagnostic& x : w.all()) {
      CHECK(x.code == "vrml97-cannot-express");
      CHECK(x.severity == Severity::Warning);
      ++count;
    }
    CHECK(count == 6);
  }
}

TEST_CASE("the VRML97 writer renames X3D fields and warns about X3D-only nodes and types") {
  Scene s;
  s.encoding = Encoding::Vrml97;
  NodePtr sw = node("Switch");
  set(sw, "whichChoice", nums(T::SFInt32, {0}));
  set(sw, "children", kids(T::MFNode, {node("Group")}));
  add(s, sw);
  NodePtr script = node("Script");
  script->userFields.push_back(decl(A::InputOutput, T::SFVec3d, "p", nums(T::SFVec3d, {1, 2, 3})));
  add(s, script);
  NodePtr joint = node("HAnimJoint", "hips", false);
  joint->loc = {4, 5};
  add(s, joint);
  Diagnostics d;
  std::string text = writeScene(s, Encoding::Vrml97, d);
  CHECK(text ==
        "#VRML V2.0 utf8\n"
        "Switch {\n"
        "  whichChoice 0\n"
        "  choice [\n"
        "    Group { }\n"
        "  ]\n"
        "}\n"
        "Script {\n"
        "  exposedField SFVec3d p 1 2 3\n"
        "}\n"
        "DEF hips HAnimJoint { }\n");
  REQUIRE(d.all().size() == 3);
  CHECK(d.all()[0].message.find("SFVec3d") != std::string::npos);
  CHECK(d.all()[1].message.find("inputOutput Script field p") != std::string::npos);
  CHECK(d.all()[2].message.find("HAnimJoint (DEF hips)") != std::string::npos);
  CHECK(d.all()[2].loc.line == 4);
  CHECK(d.all()[2].loc.column == 5);
}

TEST_CASE("the classic writer keeps raw text of unknown fields and names unnamed shared nodes") {
  Scene s;
  NodePtr shared = node("Group");
  NodePtr u = unknownNode("Gadget", "G");
  set(u, "spin", raw("[ 1 2, 3 ]"));
  set(u, "children", kids(T::MFNode, {shared, shared}));
  add(s, u);
  Diagnostics d;
  CHECK(writeScene(s, Encoding::Classic, d) ==
        "#X3D V3.3 utf8\n"
        "PROFILE Immersive\n"
        "DEF G Gadget {\n"
        "  spin [ 1 2, 3 ]\n"
        "  children [\n"
        "    DEF _shared1 Group { }\n"
        "    USE _shared1\n"
        "  ]\n"
        "}\n");
  s.encoding = Encoding::Xml;  // raw text from an XML attribute: a bare word gets quoted
  s.body.statements.clear();
  add(s, set(unknownNode("Gadget"), "mode", raw("FAST")));
  CHECK(writeScene(s, Encoding::Classic, d).find("  mode \"FAST\"\n") != std::string::npos);
}

TEST_CASE("the classic writer wraps long MF values and warns about non-finite numbers") {
  Scene s;
  FieldValue v;
  v.type = T::MFVec3f;
  for (int i = 0; i < 30; ++i) v.numbers.insert(v.numbers.end(), {0.125, 1.5, -2.25});
  NodePtr c = set(node("Coordinate"), "point", v);
  add(s, c);
  Diagnostics d;
  std::string text = writeScene(s, Encoding::Classic, d);
  std::size_t longest = 0, start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == '\n') {
      longest = std::max(longest, i - start);
      start = i + 1;
    }
  CHECK(longest <= 120);
  CHECK(d.empty());
  set(c, "nan", nums(T::SFFloat, {std::numeric_limits<double>::quiet_NaN()}));
  text = writeScene(s, Encoding::Classic, d);
  CHECK(text.find("  nan 0\n") != std::string::npos);
  REQUIRE(d.find("non-finite-number") != nullptr);
  CHECK(d.find("non-finite-number")->message.find("Coordinate.nan") != std::string::npos);
}

TEST_CASE("the classic writer puts each IS in one declaration and leaves out unknown types") {
  Scene s;
  auto p = std::make_shared<ProtoDecl>();
  p->name = "P";
  p->interface.push_back(decl(A::InputOutput, T::SFFloat, "userIn", nums(T::SFFloat, {0})));
  p->interface.push_back(decl(A::InitializeOnly, T::Unknown, "q"));
  NodePtr script = node("Script");
  // X_ITE's initializable reference: the same inputOutput field with IS and with a value.
  script->userFields.push_back(decl(A::InputOutput, T::SFFloat, "in"));
  script->userFields.push_back(decl(A::InputOutput, T::SFFloat, "in", nums(T::SFFloat, {1})));
  script->is.push_back({"in", "userIn", {}});
  p->body.statements.push_back(script);
  add(s, p);
  Diagnostics d;
  CHECK(writeScene(s, Encoding::Classic, d) ==
        "#X3D V3.3 utf8\n"
        "PROFILE Immersive\n"
        "PROTO P [\n"
        "  inputOutput SFFloat userIn 0\n"
        "]\n"
        "{\n"
        "  Script {\n"
        "    inputOutput SFFloat in IS userIn\n"
        "    inputOutput SFFloat in 1\n"
        "  }\n"
        "}\n");
  REQUIRE(d.find("classic-cannot-express") != nullptr);
  CHECK(d.find("classic-cannot-express")->message.find("P.q") != std::string::npos);
}
