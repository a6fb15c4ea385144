#include "parser/scene_compare.h"

#include <doctest/doctest.h>

#include "tests/support/scene_builder.h"

using namespace hanim::parser;
using namespace hanim::test;

namespace {

using A = AccessType;
using T = FieldType;

// hips with two children; `shareBox` makes both Shapes use one Box node, as DEF/USE would.
Scene humanoid(bool shareBox, double lastSize = 3) {
  Scene s;
  NodePtr box = set(node("Box", "B"), "size", nums(T::SFVec3f, {1, 2, lastSize}));
  NodePtr box2 = shareBox ? box : set(node("Box", "B"), "size", nums(T::SFVec3f, {1, 2, lastSize}));
  NodePtr hips = node("Transform", "hips");
  set(hips, "translation", nums(T::SFVec3f, {0, 1, 0}));
  set(hips, "children",
      kids(T::MFNode, {set(node("Shape"), "geometry", kids(T::SFNode, {box})),
                       set(node("Shape"), "geometry", kids(T::SFNode, {box2}))}));
  add(s, hips);
  add(s, Route{"hips", "translation_changed", "hips", "set_translation", {}});
  return s;
}

std::shared_ptr<ProtoDecl> proto(double defaultX) {
  auto p = std::make_shared<ProtoDecl>();
  p->name = "P";
  p->interface.push_back(decl(A::InputOutput, T::SFFloat, "x", nums(T::SFFloat, {defaultX})));
  p->interface.push_back(decl(A::InitializeOnly, T::MFNode, "kids"));
  NodePtr t = node("Transform");
  t->is.push_back({"children", "kids", {}});
  p->body.statements.push_back(t);
  return p;
}

}  // namespace

TEST_CASE("scenesEqual accepts equal scenes built separately") {
  std::string why = "stale";
  CHECK(scenesEqual(humanoid(true), humanoid(true), &why));
  CHECK(why.empty());
  CHECK(scenesEqual(humanoid(false), humanoid(false)));
}

TEST_CASE("scenesEqual names the first differing value with its path") {
  std::string why;
  CHECK_FALSE(scenesEqual(humanoid(true), humanoid(true, 4), &why));
  CHECK(why ==
        "Scene/Transform[DEF=hips]/children[0]/Shape/geometry/Box[DEF=B]: "
        "field 'size' 1 2 3 vs 1 2 4");
}

TEST_CASE("scenesEqual tells a USE from a copy with the same values") {
  std::string why;
  CHECK_FALSE(scenesEqual(humanoid(true), humanoid(false), &why));
  CHECK(why.find("children[1]/Shape/geometry/Box[DEF=B]: DEF/USE sharing differs") !=
        std::string::npos);
  CHECK_FALSE(scenesEqual(humanoid(false), humanoid(true), &why));
  CHECK(why.find("DEF/USE sharing differs") != std::string::npos);
}

TEST_CASE("scenesEqual compares fields as a set and ignores empty node fields") {
  Scene a, b;
  NodePtr na = node("Transform");
  set(na, "translation", nums(T::SFVec3f, {1, 2, 3}));
  set(na, "scale", nums(T::SFVec3f, {2, 2, 2}));
  set(na, "children", kids(T::MFNode, {}));
  NodePtr nb = node("Transform");
  set(nb, "scale", nums(T::SFVec3f, {2, 2, 2}));
  set(nb, "translation", nums(T::SFVec3f, {1, 2, 3}));
  add(a, na);
  add(b, nb);
  CHECK(scenesEqual(a, b));
  set(nb, "rotation", nums(T::SFRotation, {0, 0, 1, 0}));
  std::string why;
  CHECK_FALSE(scenesEqual(a, b, &why));
  CHECK(why == "Scene/Transform: field 'rotation' only in the second scene");
}

TEST_CASE("scenesEqual compares numbers exactly, with -0 equal to 0") {
  Scene a, b;
  add(a, set(node("Transform"), "translation", nums(T::SFVec3f, {0.1, -0.0, 1})));
  add(b, set(node("Transform"), "translation", nums(T::SFVec3f, {0.1, 0.0, 1})));
  CHECK(scenesEqual(a, b));
  Scene e;
  add(e, set(node("Transform"), "translation", nums(T::SFVec3f, {0.10000000000000002, 0, 1})));
  CHECK_FALSE(scenesEqual(a, e));
  Scene f;
  add(f, set(node("Transform"), "translation", nums(T::SFVec3d, {0.1, 0, 1})));
  std::string why;
  CHECK_FALSE(scenesEqual(a, f, &why));
  CHECK(why == "Scene/Transform: field 'translation' type SFVec3f vs SFVec3d");
}

TEST_CASE("scenesEqual compares raw text after collapsing white space and commas") {
  Scene a, b, c;
  add(a, set(unknownNode("Gadget"), "v", raw("[ 1 2,  3\n 4 ]")));
  add(b, set(unknownNode("Gadget"), "v", raw("[1 2 3 4 ]")));
  add(c, set(unknownNode("Gadget"), "v", raw("[ 1 2 3 5 ]")));
  CHECK_FALSE(scenesEqual(a, b));  // "[1" is not "[ 1"
  Scene d;
  add(d, set(unknownNode("Gadget"), "v", raw("[ 1, 2 3 4 ]")));
  CHECK(scenesEqual(a, d));
  CHECK_FALSE(scenesEqual(a, c));
}

TEST_CASE("scenesEqual walks PROTO declarations, IS connections and user fields") {
  Scene a, b;
  add(a, proto(1));
  add(b, proto(1));
  CHECK(scenesEqual(a, b));
  Scene c;
  add(c, proto(2));
  std::string why;
  CHECK_FALSE(scenesEqual(a, c, &why));
  CHECK(why == "Scene/PROTO P: field 'x' 1 vs 2");

  auto p = proto(1);
  std::get<NodePtr>(p->body.statements[0])->is[0].protoField = "other";
  Scene d;
  add(d, p);
  CHECK_FALSE(scenesEqual(a, d, &why));
  CHECK(why == "Scene/PROTO P/Transform: IS connections children IS kids vs children IS other");

  // A declared MFNode field without a value equals one whose value is empty.
  auto q = proto(1);
  q->interface[1].hasValue = true;
  Scene e;
  add(e, q);
  CHECK(scenesEqual(a, e));

  Scene s1, s2;
  NodePtr script1 = node("Script");
  script1->userFields.push_back(decl(A::InitializeOnly, T::SFInt32, "n", nums(T::SFInt32, {1})));
  NodePtr script2 = node("Script");
  script2->userFields.push_back(decl(A::InputOutput, T::SFInt32, "n", nums(T::SFInt32, {1})));
  add(s1, script1);
  add(s2, script2);
  CHECK_FALSE(scenesEqual(s1, s2, &why));
  CHECK(why == "Scene/Script: declared field 'n' initializeOnly vs inputOutput");
}

TEST_CASE("scenesEqual compares statements in order, and the header only when asked") {
  Scene a = humanoid(true), b = humanoid(true);
  b.version = "4.0";
  b.profile = "Full";
  CHECK(scenesEqual(a, b));
  CompareOptions o;
  o.compareHeader = true;
  std::string why;
  CHECK_FALSE(scenesEqual(a, b, &why, o));
  CHECK(why.find("version") != std::string::npos);
  add(b, Export{"hips", "", {}});
  CHECK_FALSE(scenesEqual(a, b, &why));
  CHECK(why == "Scene: 2 statements vs 3");
  add(a, Route{"hips", "a", "hips", "b", {}});
  CHECK_FALSE(scenesEqual(a, b, &why));
  CHECK(why == "Scene: statement 3: ROUTE vs EXPORT");
}

TEST_CASE("scenesEqual ignores NULL root statements but not NULL slots in MFNode lists") {
  Scene a, b;
  a.body.statements.push_back(NodePtr());
  add(a, node("Group"));
  add(b, node("Group"));
  CHECK(scenesEqual(a, b));
  Scene c, e;
  add(c, set(node("Group"), "children", kids(T::MFNode, {node("Shape"), nullptr})));
  add(e, set(node("Group"), "children", kids(T::MFNode, {node("Shape"), node("Shape")})));
  std::string why;
  CHECK_FALSE(scenesEqual(c, e, &why));
  CHECK(why == "Scene/Group/children[1]: NULL vs a node");
}

TEST_CASE("scenesEqual pairs a field given twice occurrence by occurrence") {
  Scene a, b, c;
  add(a, set(set(unknownNode("Foo"), "s", raw("\"x\"")), "s", raw("[ \"a\" ]")));
  add(b, set(set(unknownNode("Foo"), "s", raw("\"x\"")), "s", raw("[ \"a\" ]")));
  add(c, set(set(unknownNode("Foo"), "s", raw("[ \"a\" ]")), "s", raw("\"x\"")));
  CHECK(scenesEqual(a, b));
  std::string why;
  CHECK_FALSE(scenesEqual(a, c, &why));
  CHECK(why == "Scene/Foo: field 's' '\"x\"' vs '[ \"a\" ]'");
}
