// Facts checked by hand against X3dUnifiedObjectModel-4.0.xml / -4.1.xml.
#include "parser/node_table.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace hanim::parser {
namespace {

const NodeTypeInfo& node(std::string_view name) {
  const NodeTypeInfo* n = findNodeType(name);
  REQUIRE_MESSAGE(n != nullptr, std::string(name));
  return *n;
}

const FieldInfo& field(std::string_view nodeName, std::string_view fieldName) {
  const FieldInfo* f = node(nodeName).findField(fieldName);
  REQUIRE_MESSAGE(f != nullptr, (std::string(nodeName) + "." + std::string(fieldName)));
  return *f;
}

TEST_CASE("node table: 260 X3D 4.0 nodes plus the 5 nodes new in 4.1") {
  // grep -c '<ConcreteNode ' gives 260 (4.0) and 265 (4.1); 4.1 removes none.
  CHECK(allNodeTypes().size() == 265);
  for (std::string_view n :
       {"HAnimPose", "EnvironmentLight", "FontLibrary", "InlineGeometry", "Tangent"})
    CHECK_MESSAGE(findNodeType(n) != nullptr, std::string(n));
  CHECK(node("HAnimPose").component == "HAnim");
  CHECK(node("HAnimPose").level == 2);
}

TEST_CASE("node table: sorted, unique, every node found by its own name") {
  auto all = allNodeTypes();
  for (std::size_t i = 1; i < all.size(); ++i) CHECK(all[i - 1].name < all[i].name);
  for (const NodeTypeInfo& n : all) {
    CHECK(findNodeType(n.name) == &n);
    CHECK(!n.component.empty());
    CHECK(n.level >= 1);
    CHECK(!n.containerField.empty());
    for (const FieldInfo& f : n.fields) {
      CHECK(n.findField(f.name) == &f);
      CHECK(f.type != FieldType::Unknown);
    }
  }
}

TEST_CASE("node table: HAnim nodes") {
  const FieldInfo& center = field("HAnimJoint", "center");
  CHECK(center.type == FieldType::SFVec3f);
  CHECK(center.access == AccessType::InputOutput);
  CHECK(center.defaultValue == "0 0 0");
  CHECK(field("HAnimJoint", "llimit").type == FieldType::MFFloat);
  CHECK(field("HAnimJoint", "llimit").defaultValue == "0 0 0");
  CHECK(field("HAnimJoint", "skinCoordIndex").type == FieldType::MFInt32);
  CHECK(field("HAnimJoint", "skinCoordIndex").defaultValue.empty());
  CHECK(field("HAnimJoint", "skinCoordWeight").type == FieldType::MFFloat);
  CHECK(field("HAnimJoint", "limitOrientation").defaultValue == "0 0 1 0");
  CHECK(field("HAnimHumanoid", "skeletalConfiguration").defaultValue == "BASIC");
  CHECK(field("HAnimHumanoid", "version").defaultValue == "2.0");
  CHECK(field("HAnimSegment", "mass").defaultValue == "0");

  CHECK(node("HAnimHumanoid").containerField == "children");
  CHECK(node("HAnimJoint").containerField == "children");
  CHECK(node("HAnimMotion").containerField == "motions");
  CHECK(node("HAnimDisplacer").containerField == "displacers");
  CHECK(node("HAnimSegment").component == "HAnim");
  CHECK(node("HAnimSegment").level == 1);
  CHECK(node("HAnimJoint").level == 1);
  CHECK(node("HAnimMotion").component == "HAnim");
  CHECK(node("HAnimMotion").level == 2);
  CHECK_FALSE(node("HAnimJoint").inVrml97);

  // 4.1 adds HAnimHumanoid.children to hold HAnimPose nodes; the table takes it.
  CHECK(field("HAnimHumanoid", "children").type == FieldType::MFNode);
}

TEST_CASE("node table: inherited fields are present") {
  const FieldInfo& children = field("Transform", "children");
  CHECK(children.type == FieldType::MFNode);
  CHECK(children.access == AccessType::InputOutput);
  CHECK(field("Transform", "addChildren").access == AccessType::InputOnly);
  CHECK(field("Transform", "bboxSize").defaultValue == "-1 -1 -1");
  CHECK(field("Transform", "bboxSize").access == AccessType::InitializeOnly);
  CHECK(field("Transform", "metadata").type == FieldType::SFNode);      // from X3DNode
  CHECK(field("HAnimJoint", "bboxCenter").type == FieldType::SFVec3f);  // X3DBoundedObject
  CHECK(node("Transform").fields.size() == 13);
}

TEST_CASE("node table: Shape, geometry and appearance nodes") {
  CHECK(field("Shape", "geometry").type == FieldType::SFNode);
  CHECK(field("Shape", "geometry").defaultValue == "NULL");
  CHECK(node("Box").containerField == "geometry");
  CHECK(node("Box").component == "Geometry3D");
  CHECK(field("Box", "size").defaultValue == "2 2 2");
  CHECK(node("Material").containerField == "material");
  CHECK(node("Material").component == "Shape");
  CHECK(node("Coordinate").containerField == "coord");
  CHECK(field("NavigationInfo", "type").type == FieldType::MFString);
  CHECK(field("NavigationInfo", "type").defaultValue == "\"EXAMINE\" \"ANY\"");
  CHECK(field("Switch", "whichChoice").defaultValue == "-1");
  // xs:NMTOKEN in the UOM, an SFString in X3D.
  CHECK(field("FloatVertexAttribute", "name").type == FieldType::SFString);
}

TEST_CASE("node table: pseudo-fields are not fields, FontStyle.style is") {
  const NodeTypeInfo& t = node("Transform");
  for (std::string_view n : {"IS", "DEF", "USE", "class", "id", "style", "containerField"})
    CHECK_MESSAGE(t.findField(n) == nullptr, std::string(n));
  CHECK(node("ComposedShader").findField("IS") == nullptr);
  CHECK(field("FontStyle", "style").defaultValue == "PLAIN");
  CHECK(field("ScreenFontStyle", "style").type == FieldType::SFString);
}

TEST_CASE("node table: set_X and X_changed for inputOutput fields") {
  const NodeTypeInfo& t = node("Transform");
  const FieldInfo* translation = t.findField("translation");
  REQUIRE(translation != nullptr);
  CHECK(t.findField("set_translation") == translation);
  CHECK(t.findField("translation_changed") == translation);
  CHECK(t.findField("set_children") == t.findField("children"));
  // Not inputOutput: no event aliases.
  CHECK(t.findField("set_bboxCenter") == nullptr);
  CHECK(t.findField("bboxCenter_changed") == nullptr);
  CHECK(t.findField("set_addChildren") == nullptr);
  CHECK(t.findField("set_") == nullptr);
  CHECK(t.findField("_changed") == nullptr);
  CHECK(t.findField("set_translation_changed") == nullptr);
  CHECK(t.findField("Translation") == nullptr);  // exact, case-sensitive
  CHECK(t.findField("") == nullptr);

  // Real fields with those spellings match exactly.
  const FieldInfo& setFraction = field("ScalarInterpolator", "set_fraction");
  CHECK(setFraction.type == FieldType::SFFloat);
  CHECK(setFraction.access == AccessType::InputOnly);
  CHECK(field("ScalarInterpolator", "value_changed").access == AccessType::OutputOnly);
  CHECK(field("ScalarInterpolator", "set_key").name == "key");
  CHECK(field("Viewpoint", "set_bind").access == AccessType::InputOnly);
}

TEST_CASE("node table: unknown names") {
  CHECK(findNodeType("") == nullptr);
  CHECK(findNodeType("transform") == nullptr);
  CHECK(findNodeType("NoSuchNode") == nullptr);
  CHECK(findNodeType("Transform ") == nullptr);
  CHECK(findNodeType("AAA") == nullptr);
  CHECK(findNodeType("zzz") == nullptr);
  CHECK(findNodeType("X3DGroupingNode") == nullptr);  // abstract types are not listed
  CHECK(node("Transform").findField("noSuchField") == nullptr);
}

TEST_CASE("node table: VRML97") {
  const std::set<std::string_view> vrml97 = {"Anchor",
                                             "Appearance",
                                             "AudioClip",
                                             "Background",
                                             "Billboard",
                                             "Box",
                                             "Collision",
                                             "Color",
                                             "ColorInterpolator",
                                             "Cone",
                                             "Coordinate",
                                             "CoordinateInterpolator",
                                             "Cylinder",
                                             "CylinderSensor",
                                             "DirectionalLight",
                                             "ElevationGrid",
                                             "Extrusion",
                                             "Fog",
                                             "FontStyle",
                                             "Group",
                                             "ImageTexture",
                                             "IndexedFaceSet",
                                             "IndexedLineSet",
                                             "Inline",
                                             "LOD",
                                             "Material",
                                             "MovieTexture",
                                             "NavigationInfo",
                                             "Normal",
                                             "NormalInterpolator",
                                             "OrientationInterpolator",
                                             "PixelTexture",
                                             "PlaneSensor",
                                             "PointLight",
                                             "PointSet",
                                             "PositionInterpolator",
                                             "ProximitySensor",
                                             "ScalarInterpolator",
                                             "Script",
                                             "Shape",
                                             "Sound",
                                             "Sphere",
                                             "SphereSensor",
                                             "SpotLight",
                                             "Switch",
                                             "Text",
                                             "TextureCoordinate",
                                             "TextureTransform",
                                             "TimeSensor",
                                             "TouchSensor",
                                             "Transform",
                                             "Viewpoint",
                                             "VisibilitySensor",
                                             "WorldInfo"};
  REQUIRE(vrml97.size() == 54);
  for (const NodeTypeInfo& n : allNodeTypes())
    CHECK_MESSAGE(n.inVrml97 == (vrml97.count(n.name) == 1), std::string(n.name));
  CHECK(node("Transform").inVrml97);
  CHECK_FALSE(node("HAnimJoint").inVrml97);

  CHECK(x3dNameOfVrml97Field("Switch", "choice") == "children");
  CHECK(x3dNameOfVrml97Field("LOD", "level") == "children");
  CHECK(x3dNameOfVrml97Field("Collision", "collide") == "enabled");
  CHECK(vrml97NameOfX3dField("Switch", "children") == "choice");
  CHECK(vrml97NameOfX3dField("LOD", "children") == "level");
  CHECK(vrml97NameOfX3dField("Collision", "enabled") == "collide");
  // Not renamed.
  CHECK(x3dNameOfVrml97Field("Transform", "children").empty());
  CHECK(x3dNameOfVrml97Field("Group", "choice").empty());
  CHECK(vrml97NameOfX3dField("Group", "children").empty());
  CHECK(vrml97NameOfX3dField("Switch", "whichChoice").empty());
  // Every rename target exists in the X3D table.
  CHECK(field("Switch", "children").type == FieldType::MFNode);
  CHECK(field("LOD", "children").type == FieldType::MFNode);
  CHECK(field("Collision", "enabled").type == FieldType::SFBool);
}

TEST_CASE("node table: concurrent lookups") {
  std::vector<std::thread> threads;
  std::vector<int> found(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &found] {
      for (int i = 0; i < 1000; ++i)
        for (const NodeTypeInfo& n : allNodeTypes())
          if (findNodeType(n.name) == &n) ++found[t];
    });
  for (std::thread& th : threads) th.join();
  for (int f : found) CHECK(f == 1000 * 265);
}

}  // namespace
}  // namespace hanim::parser
