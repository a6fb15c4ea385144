// The X3D field types and access types, with their names in both encodings.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace hanim::parser {

enum class FieldType : std::uint8_t {
  SFBool,
  MFBool,
  SFInt32,
  MFInt32,
  SFFloat,
  MFFloat,
  SFDouble,
  MFDouble,
  SFTime,
  MFTime,
  SFString,
  MFString,
  SFVec2f,
  MFVec2f,
  SFVec2d,
  MFVec2d,
  SFVec3f,
  MFVec3f,
  SFVec3d,
  MFVec3d,
  SFVec4f,
  MFVec4f,
  SFVec4d,
  MFVec4d,
  SFRotation,
  MFRotation,
  SFColor,
  MFColor,
  SFColorRGBA,
  MFColorRGBA,
  SFImage,
  MFImage,
  SFMatrix3f,
  MFMatrix3f,
  SFMatrix3d,
  MFMatrix3d,
  SFMatrix4f,
  MFMatrix4f,
  SFMatrix4d,
  MFMatrix4d,
  SFNode,
  MFNode,
  Unknown,  // field of an unknown node: the value is kept as source text
};

enum class AccessType : std::uint8_t { InitializeOnly, InputOnly, OutputOnly, InputOutput };

std::string_view fieldTypeName(FieldType t);  // "SFVec3f"
std::optional<FieldType> fieldTypeFromName(std::string_view name);

bool isMultiple(FieldType t);     // MF*
FieldType singleOf(FieldType t);  // MFVec3f -> SFVec3f (SF types map to themselves)
bool isNodeType(FieldType t);     // SFNode or MFNode
bool isStringType(FieldType t);   // SFString or MFString
bool isNumericType(FieldType t);  // everything stored in FieldValue::numbers
// Numbers per element: SFVec3f 3, SFRotation 4, SFMatrix4d 16, SFBool 1; 0 for SFImage
// (variable), strings and nodes.
int componentCount(FieldType t);
bool isIntegerType(FieldType t);  // SFInt32/MFInt32 and SFImage/MFImage
bool isBoolType(FieldType t);

// X3D names ("inputOutput") and VRML97 names ("exposedField").
std::string_view accessTypeName(AccessType a);
std::string_view vrml97AccessTypeName(AccessType a);
std::optional<AccessType> accessTypeFromName(std::string_view name);  // accepts both spellings

}  // namespace hanim::parser
