#include "parser/field_type.h"

#include <array>

namespace hanim::parser {
namespace {

constexpr std::array<std::string_view, 43> kNames = {
    "SFBool",     "MFBool",     "SFInt32",    "MFInt32",    "SFFloat",     "MFFloat",
    "SFDouble",   "MFDouble",   "SFTime",     "MFTime",     "SFString",    "MFString",
    "SFVec2f",    "MFVec2f",    "SFVec2d",    "MFVec2d",    "SFVec3f",     "MFVec3f",
    "SFVec3d",    "MFVec3d",    "SFVec4f",    "MFVec4f",    "SFVec4d",     "MFVec4d",
    "SFRotation", "MFRotation", "SFColor",    "MFColor",    "SFColorRGBA", "MFColorRGBA",
    "SFImage",    "MFImage",    "SFMatrix3f", "MFMatrix3f", "SFMatrix3d",  "MFMatrix3d",
    "SFMatrix4f", "MFMatrix4f", "SFMatrix4d", "MFMatrix4d", "SFNode",      "MFNode",
    "Unknown"};

}  // namespace

std::string_view fieldTypeName(FieldType t) { return kNames[static_cast<std::size_t>(t)]; }

std::optional<FieldType> fieldTypeFromName(std::string_view name) {
  for (std::size_t i = 0; i + 1 < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<FieldType>(i);
  return std::nullopt;
}

bool isMultiple(FieldType t) { return t != FieldType::Unknown && (static_cast<int>(t) % 2) == 1; }

FieldType singleOf(FieldType t) {
  return isMultiple(t) ? static_cast<FieldType>(static_cast<int>(t) - 1) : t;
}

bool isNodeType(FieldType t) { return t == FieldType::SFNode || t == FieldType::MFNode; }
bool isStringType(FieldType t) { return t == FieldType::SFString || t == FieldType::MFString; }
bool isNumericType(FieldType t) {
  return t != FieldType::Unknown && !isNodeType(t) && !isStringType(t);
}
bool isIntegerType(FieldType t) {
  FieldType s = singleOf(t);
  return s == FieldType::SFInt32 || s == FieldType::SFImage;
}
bool isBoolType(FieldType t) { return singleOf(t) == FieldType::SFBool; }

int componentCount(FieldType t) {
  switch (singleOf(t)) {
    case FieldType::SFBool:
    case FieldType::SFInt32:
    case FieldType::SFFloat:
    case FieldType::SFDouble:
    case FieldType::SFTime:
      return 1;
    case FieldType::SFVec2f:
    case FieldType::SFVec2d:
      return 2;
    case FieldType::SFVec3f:
    case FieldType::SFVec3d:
    case FieldType::SFColor:
      return 3;
    case FieldType::SFVec4f:
    case FieldType::SFVec4d:
    case FieldType::SFRotation:
    case FieldType::SFColorRGBA:
      return 4;
    case FieldType::SFMatrix3f:
    case FieldType::SFMatrix3d:
      return 9;
    case FieldType::SFMatrix4f:
    case FieldType::SFMatrix4d:
      return 16;
    default:
      return 0;
  }
}

std::string_view accessTypeName(AccessType a) {
  switch (a) {
    case AccessType::InitializeOnly:
      return "initializeOnly";
    case AccessType::InputOnly:
      return "inputOnly";
    case AccessType::OutputOnly:
      return "outputOnly";
    case AccessType::InputOutput:
      return "inputOutput";
  }
  return "initializeOnly";
}

std::string_view vrml97AccessTypeName(AccessType a) {
  switch (a) {
    case AccessType::InitializeOnly:
      return "field";
    case AccessType::InputOnly:
      return "eventIn";
    case AccessType::OutputOnly:
      return "eventOut";
    case AccessType::InputOutput:
      return "exposedField";
  }
  return "field";
}

std::optional<AccessType> accessTypeFromName(std::string_view n) {
  if (n == "initializeOnly" || n == "field") return AccessType::InitializeOnly;
  if (n == "inputOnly" || n == "eventIn") return AccessType::InputOnly;
  if (n == "outputOnly" || n == "eventOut") return AccessType::OutputOnly;
  if (n == "inputOutput" || n == "exposedField") return AccessType::InputOutput;
  return std::nullopt;
}

}  // namespace hanim::parser
