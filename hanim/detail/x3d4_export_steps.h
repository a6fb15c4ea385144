// Steps of prepareForX3d4 (x3d4_export.h) that live in their own source files.
#pragma once

#include <functional>
#include <string>

#include "hanim/x3d4_export.h"
#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::detail {

// Calls fn on the scene's body and on the body of every PROTO declared in it, nested ones too.
void forEachBody(parser::Body& body, const std::function<void(parser::Body&)>& fn);

// One Metadata* node named `name` holding the value (raw text as a MetadataString); nullptr for
// node values that are not metadata nodes.
parser::NodePtr metadataFor(const std::string& name, const parser::FieldValue& value);

// x3d4_export_fields.cpp. Fields of built-in nodes (in the scene and in PROTO bodies) that X3D
// 4.0 does not have (browser extensions such as H3D's FontStyle.renderType, H-Anim 1.x fields
// on native nodes) move into the node's metadata, one Metadata* node named after the field
// (warning "field-as-metadata"; node values that are not metadata are dropped,
// "field-dropped"). Fields X3D 3 typed differently (CADLayer.visible, an MFBool) get the X3D
// 4.0 type: a list of one value becomes that value, an MFBool several flags their OR; the
// list is kept in the metadata when that loses anything (warning "field-retyped").
void fieldsForX3d4(parser::Scene& scene, parser::Diagnostics& diags, X3d4ExportReport& report);

// x3d4_export_skeleton.cpp. What X3D 4.0 allows in a native humanoid's `viewpoints` (HAnimSite)
// and `skeleton` (HAnimJoint, HAnimSite; PROTO instances are kept):
//   - a Viewpoint in `viewpoints` is wrapped in an HAnimSite "<DEF>_view" (warning
//     "viewpoint-wrapped");
//   - a Group in `skeleton` is replaced by its children (warning "skeleton-group-removed"; an
//     empty one leaves nothing), which then follow the same rules;
//   - any other node (Shape, Transform, Viewpoint, …) in `skeleton` is wrapped in an HAnimSite
//     "<DEF or type>_site": the site has no transform of its own, so nothing moves (warning
//     "skeleton-node-wrapped").
void humanoidContentForX3d4(parser::Node& humanoid, const parser::Scene& scene,
                            parser::Diagnostics& diags, X3d4ExportReport& report);

}  // namespace hanim::detail
