#include "parser/field_type.h"

#include <doctest/doctest.h>

using namespace hanim::parser;

TEST_CASE("field type names round-trip and MF types know their SF element") {
  for (int i = 0; i < static_cast<int>(FieldType::Unknown); ++i) {
    auto t = static_cast<FieldType>(i);
    auto back = fieldTypeFromName(fieldTypeName(t));
    REQUIRE(back.has_value());
    CHECK(*back == t);
  }
  CHECK(singleOf(FieldType::MFVec3f) == FieldType::SFVec3f);
  CHECK(isMultiple(FieldType::MFNode));
  CHECK_FALSE(isMultiple(FieldType::SFNode));
  CHECK(componentCount(FieldType::MFRotation) == 4);
  CHECK(componentCount(FieldType::SFMatrix4d) == 16);
  CHECK_FALSE(fieldTypeFromName("SFVec5f").has_value());
}

TEST_CASE("access types accept both the X3D and the VRML97 spelling") {
  CHECK(accessTypeFromName("exposedField") == AccessType::InputOutput);
  CHECK(accessTypeFromName("inputOutput") == AccessType::InputOutput);
  CHECK(accessTypeFromName("eventIn") == AccessType::InputOnly);
  CHECK(accessTypeFromName("eventOut") == AccessType::OutputOnly);
  CHECK(accessTypeFromName("field") == AccessType::InitializeOnly);
  CHECK_FALSE(accessTypeFromName("exposed").has_value());
  CHECK(vrml97AccessTypeName(AccessType::InputOutput) == "exposedField");
}
