#include "parser/detail/classic_compat.h"

#include "parser/node_table.h"

namespace hanim::parser::detail {
namespace {

struct Rename {
  std::string_view node, old, now;
};

// X3D 3.x field names that X3D 4.0 changed.
constexpr Rename kX3d3Renames[] = {
    {"LoadSensor", "watchList", "children"},
    {"ParticleSystem", "colorRamp", "color"},
    {"ParticleSystem", "texCoordRamp", "texCoord"},
};

}  // namespace

std::string_view currentFieldName(std::string_view nodeType, std::string_view field,
                                  FileVersion v) {
  if (v.vrml97) return x3dNameOfVrml97Field(nodeType, field);
  if (v.major < 4)
    for (const Rename& r : kX3d3Renames)
      if (r.node == nodeType && r.old == field) return r.now;
  return {};
}

std::optional<FieldType> legacyFieldType(std::string_view nodeType, std::string_view x3dField,
                                         FileVersion v) {
  // CADLayer.visible was an MFBool (one flag per child) before X3D 4.0. CADLayer is not a
  // VRML97 node: in a VRML97 file it comes from an X3D 3 scene written as VRML97.
  if ((v.vrml97 || v.major < 4) && nodeType == "CADLayer" && x3dField == "visible")
    return FieldType::MFBool;
  return std::nullopt;
}

}  // namespace hanim::parser::detail
