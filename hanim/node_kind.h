// Which nodes are H-Anim humanoids, joints, segments, sites and displacers, and by which rule.
// One place decides it for every part of the toolkit (the humanoid builder, upgrade, check, the
// viewer, the exports), in this order:
//   1. Native: a built-in X3D node HAnimHumanoid / HAnimJoint / HAnimSegment / HAnimSite /
//      HAnimDisplacer.
//   2. Type name: a node of no known type and no PROTO named Humanoid, Joint, Segment, Site or
//      Displacer (`HAnim` prefix optional).
//   3. PROTO name: an instance of a PROTO / EXTERNPROTO so named whose interface declares a
//      `name` field (a PROTO named Joint with no `name` field is something else).
//   4. PROTO interface: an instance of a PROTO / EXTERNPROTO, whatever it is called, whose
//      interface is the H-Anim 1.1 / 200x one. Every rule needs a string `name` field; then
//        Humanoid   node fields `joints` and `humanoidBody` or `skeleton`;
//        Joint      `center`, `rotation`, `translation`, node field `children`, and at least one
//                   field only a joint has: `llimit`, `ulimit`, `limitOrientation`,
//                   `stiffness`, `skinCoordIndex`, `skinCoordWeight`;
//        Segment    node field `children` and at least two of `mass`, `centerOfMass`,
//                   `momentsOfInertia`;
//        Displacer  `coordIndex` and `displacements`;
//        Site       node field `children`, `translation`, `rotation`, `scale`,
//                   `scaleOrientation`, and no field a Site does not have (its other fields
//                   may be `center`, `bboxCenter`, `bboxSize`, `addChildren`,
//                   `removeChildren`, `metadata`, `description`, `visible`, `bboxDisplay`).
//      The kinds are tried in that order. Fields other than `name` and the node fields must be
//      numeric (any numeric type: some PROTOs declare `centerOfMass` as MFFloat). A PROTO with
//      just `name`, `center`, `children`, `rotation` and `translation` is a named Transform,
//      not a joint; OpenHRP's VisionSensor (name, children, translation, rotation, camera
//      fields) is not a site.
// Anything else is not an H-Anim node.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "parser/scene.h"

namespace hanim {

enum class HAnimKind : std::uint8_t { None, Humanoid, Joint, Segment, Site, Displacer };

enum class HAnimRule : std::uint8_t { None, Native, TypeName, ProtoName, ProtoInterface };

struct HAnimRecognition {
  HAnimKind kind = HAnimKind::None;
  HAnimRule rule = HAnimRule::None;
  // Rules ProtoName and ProtoInterface: the declaration, owned by the scene (or the caller).
  const parser::ProtoDecl* proto = nullptr;
  // ProtoInterface: the interface fields the rule required and found, in the rule's order.
  std::vector<std::string_view> fields;
};

// The rules above applied to a node.
HAnimRecognition recogniseHAnim(const parser::Node& node);
// Rules 3 and 4 applied to a PROTO / EXTERNPROTO declaration.
HAnimRecognition recogniseHAnimProto(const parser::ProtoDecl& decl);
// recogniseHAnim(node).kind.
HAnimKind hanimKind(const parser::Node& node);

// "Humanoid", "Joint", "Segment", "Site", "Displacer" (empty for None).
std::string_view hanimKindName(HAnimKind kind);
// One phrase saying which rule applied: "native HAnimHumanoid", "PROTO 'Humanoid' by its name",
// "PROTO 'Humanoid1_1' by its H-Anim interface (name, joints, humanoidBody)", ...
std::string describeRecognition(const HAnimRecognition& r);
// Short rule names for JSON: "native", "type-name", "proto-name", "proto-interface", "none".
std::string_view hanimRuleName(HAnimRule rule);

}  // namespace hanim
