// Upgrading old humanoids to native X3D 4.0 HAnim nodes (`hanim upgrade`). Rewrites a scene in
// place, in this order:
//   1. PROTO instances of H-Anim 1.1 / 200x (Humanoid, Joint, Segment, Site, Displacer, with or
//      without the `HAnim` prefix and with a `name` field, or any PROTO with the H-Anim
//      interface, whatever its body: recogniseHAnimProto() in node_kind.h) become
//      HAnimHumanoid / HAnimJoint / HAnimSegment / HAnimSite / HAnimDisplacer.
//      Every field given, and every PROTO default that differs from the X3D default, is carried
//      over: `humanoidBody` -> `skeleton`, `humanoidVersion` -> an `info` entry
//      "humanoidVersion=…"; values are retyped where X3D spells them differently (MFFloat
//      centerOfMass -> SFVec3f). Fields X3D does not have (OpenHRP's jointType, jointAxis, …) go
//      into a MetadataSet "HAnimProtoFields" in the node's `metadata` (one Metadata* per field).
//      The declarations of those PROTOs are removed; any other PROTO is kept. Instances inside
//      PROTO bodies are converted too.
//   2. `--inline-protos`: every other PROTO / EXTERNPROTO instance is replaced by its body
//      (parser/proto_inline.h).
//   3. `--names 2019`: joints, segments and sites get their ISO/IEC 19774-1:2019 names
//      (name_mapping.h: 1.1 names, prefixes, case variants, the course's French names); DEF
//      names ending in the old name follow (hanim_l_wrist -> hanim_l_radiocarpal), and so do
//      ROUTEs, EXPORTs and HAnimMotion `joints`. A name whose 2019 name another node of the
//      humanoid already has is kept.
//   4. X3D 4.0 content rules: names become NMTOKENs (spaces -> `_`; empty names are removed);
//      children of an HAnimJoint other than joints, segments and PROTO instances move into the
//      joint's only HAnimSegment (same coordinate system), an HAnimDisplacer into `displacers`.
//   5. Per humanoid: `loa` from the joint set (checks.h actualLoa), or the one asked for; then
//      the web export rules (x3d4_export.h prepareForX3d4: unique DEFs, fields X3D 4.0 lacks
//      as metadata, Viewpoints in `viewpoints` and other nodes in `skeleton` wrapped in
//      HAnimSites, filled joints / segments / sites lists, no defaults, so no `version` either
//      since X3D 4.0 allows only its default "2.0"; the X3D 4.0 header with the HAnim
//      component).
// Diagnostics: warnings (located at the node, field or ROUTE) for everything that cannot be
// expressed or was changed in a way a reader should know: "proto-field-as-metadata",
// "proto-field-dropped", "proto-body-dropped", "proto-not-hanim", "name-kept", "name-changed",
// "def-kept", "child-moved", "child-not-allowed", "route-unknown-field",
// "loa-above-content", plus those of inlineProtoInstances and prepareForX3d4.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim {

enum class UpgradeNames : std::uint8_t { Keep, Standard2019 };

struct UpgradeOptions {
  UpgradeNames names = UpgradeNames::Standard2019;
  int loa = -1;  // -1: the LOA the joint set has
  bool inlineProtos = false;
};

struct NameChange {
  std::string kind;  // "joint", "segment", "site"
  std::string from, to;
};

struct UpgradeReport {
  int humanoids = 0, joints = 0, segments = 0, sites = 0, displacers = 0;  // converted
  std::vector<std::string> protosRemoved;  // H-Anim PROTO declarations dropped
  std::vector<std::string> protosKept;     // other PROTO declarations left in the scene
  std::vector<std::string> protosInlined;  // --inline-protos
  int instancesInlined = 0;
  std::vector<NameChange> renamed;
  int defsRenamed = 0, routesRewritten = 0;
  int viewpointsWrapped = 0, childrenMoved = 0, metadataFields = 0;
  std::vector<int> loa;  // per humanoid, as written
  bool x3d4 = false;     // prepareForX3d4 ran (false: a PROTO humanoid was left)
};

// Upgrades `scene` in place (see above). The scene's version becomes 4.0.
UpgradeReport upgradeScene(parser::Scene& scene, const UpgradeOptions& options,
                           parser::Diagnostics& diagnostics);

}  // namespace hanim
