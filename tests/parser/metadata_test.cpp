#include "parser/metadata.h"

#include <doctest/doctest.h>

#include "parser/scene_build.h"

using namespace hanim::parser;

TEST_CASE("metadata values are found by name, on the node and inside a MetadataSet") {
  NodePtr joint = makeNode("HAnimJoint");
  NodePtr md = makeNode("MetadataString");
  setString(*md, "name", "gltf-node");
  setStrings(*md, "value", {"mixamorig:Hips", "vrm"});
  addChild(*joint, "metadata", md);
  const FieldValue* v = metadataValue(*joint, "gltf-node");
  REQUIRE(v);
  CHECK(v->strings == std::vector<std::string>{"mixamorig:Hips", "vrm"});
  CHECK_FALSE(metadataValue(*joint, "other"));

  NodePtr grouped = makeNode("HAnimJoint");
  NodePtr set = makeNode("MetadataSet");
  NodePtr member = makeNode("MetadataInteger");
  setString(*member, "name", "gltf-primitive");
  setNumbers(*member, "value", FieldType::MFInt32, {3, 0, 1});
  addChild(*set, "value", member);
  addChild(*grouped, "metadata", set);
  const FieldValue* n = metadataValue(*grouped, "gltf-primitive");
  REQUIRE(n);
  CHECK(n->numbers == std::vector<double>{3, 0, 1});
  CHECK_FALSE(metadataValue(*makeNode("HAnimJoint"), "gltf-node"));
}
