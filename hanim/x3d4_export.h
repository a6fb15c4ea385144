// Preparing a scene for the web viewers: rewrites a parser::Scene in place so that the X3D 4.0
// written from it loads in X_ITE and X3DOM without errors or warnings and validates against the
// X3D 4.0 schema. It lives in hanim/ and not in parser/ because most of the work is H-Anim
// meaning (which nodes are joints, segments, sites, motions of which humanoid); parser/ knows
// nothing of H-Anim.
//
// What it does, in this order:
//   1. DEF names: made valid XML IDs (NCName) and unique in the whole document, PROTO bodies
//      included (XML IDs have one scope; the first node keeps a name, later ones get `_2`,
//      `_3`, …); ROUTEs, IMPORT and EXPORT follow the renames in their own body (a ROUTE names
//      the latest DEF before it, as the readers resolve it).
//      ROUTEs naming no node of the scene, or a field the node's type lacks, are dropped.
//   2. Fields of built-in nodes that X3D 4.0 lacks (browser extensions, older versions' fields)
//      go into the node's metadata; fields X3D 3 typed as lists that 4.0 types as one value
//      (CADLayer.visible) become one value (detail/x3d4_export_steps.h fieldsForX3d4).
//   3. Per native HAnimHumanoid, what X3D 4.0 allows in `viewpoints` and `skeleton`: Viewpoints
//      and other nodes wrapped in HAnimSites, Groups replaced by their children
//      (humanoidContentForX3d4). Then the rules below.
//   4. Per native HAnimHumanoid (a skeleton root listed twice is kept once; a lone Metadata node
//      in the 4.1-only `children` becomes its `metadata`): the `joints`, `segments` and `sites`
//      lists hold a USE of every HAnimJoint / HAnimSegment / HAnimSite of the skeleton (and
//      `viewpoints`). Entries already there keep their order (jointBinding* and skin weights refer
//      to it); missing ones are appended in document order; NULLs and nodes of the wrong kind are
//      dropped. Listed nodes without a DEF get `hanim_<name>` (unique). X_ITE drives skin and
//      HAnimMotion only from `joints`.
//   5. HAnimSite directly under an HAnimJoint (the 4.0 schema allows only HAnimJoint,
//      HAnimSegment and HAnimDisplacer there) moves into an HAnimSegment child of that joint:
//      the first it has, else a new one named `<joint name>_sites` (unique) put where the first
//      site was. Nothing moves in the world: a segment has no transform. Warning
//      "site-under-joint" per site.
//   6. HAnimMotion nodes outside a humanoid move into the `motions` of the only humanoid, and
//      every motion in `motions` is written with containerField='motions'.
//   7. Humanoid fields in a fixed order: plain fields, skeleton, viewpoints, skinBinding*,
//      skinCoord, skinNormal, skin (so skinCoord comes before the skin that USEs it), joints,
//      segments, sites, motions. Node fields of the other node types whose schema content is a
//      fixed sequence (ParticleSystem) in that order.
//   8. HAnimHumanoid `version` (only "2.0" is valid in X3D 4) and every field equal to its X3D
//      4.0 default are removed (node_table.h), in every built-in node outside PROTO bodies.
//   9. Header: version 4.0, the smaller of the Interchange / Immersive profiles that needs the
//      fewest extra `component` statements, plus one for every component (HAnim at the level
//      its nodes need: 2 with HAnimMotion) the profile lacks or has at a lower level
//      (x3d4_export_components.h).
// Numbers need nothing: the writers always use formatNumber (round-trip precision).
//
// PROTO-based (H-Anim 1.1) humanoids are not converted here: they give the error
// "proto-humanoid" and the scene is left unchanged (upgradeScene in upgrade.h makes native
// nodes first; findProtoHumanoid tells whether it is needed).
#pragma once

#include <string>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim {

struct X3d4ExportReport {
  bool ok = false;  // false: a PROTO humanoid, nothing changed
  std::string profile;
  std::vector<parser::Component> components;  // as written into the scene
  int humanoids = 0;
  int listEntriesAdded = 0;  // USE entries added to joints/segments/sites
  int listEntriesDropped = 0;
  int defsAdded = 0;    // DEF names given to listed nodes
  int defsRenamed = 0;  // invalid or duplicate DEF names changed
  int sitesMoved = 0;
  int segmentsAdded = 0;  // HAnimSegments made to hold sites of a joint without one
  int motionsMoved = 0;
  int defaultsRemoved = 0;  // fields dropped because they hold their default value
  int fieldsAsMetadata = 0, fieldsDropped = 0, fieldsRetyped = 0;  // fields X3D 4.0 lacks
  int viewpointsWrapped = 0, skeletonNodesWrapped = 0, skeletonGroupsRemoved = 0;
  std::vector<std::string> unknownNodeTypes;  // node types X3D 4.0 does not define (kept)
};

// Rewrites `scene` for X3D 4.0 web viewers (see above). Diagnostics (all about the scene's
// source file): error "proto-humanoid"; warnings "unknown-node-type", "site-under-joint",
// "motion-outside-humanoid", "list-entry-dropped", "route-dropped", "humanoid-children",
// "field-as-metadata", "field-dropped", "field-retyped", "viewpoint-wrapped",
// "skeleton-node-wrapped", "skeleton-group-removed"; notes "def-renamed".
X3d4ExportReport prepareForX3d4(parser::Scene& scene, parser::Diagnostics& diagnostics);

// The first humanoid of the scene (document order) that is a PROTO instance (H-Anim 1.1 /
// 200x), or nullptr when every humanoid is native.
const parser::Node* findProtoHumanoid(const parser::Scene& scene);

}  // namespace hanim
