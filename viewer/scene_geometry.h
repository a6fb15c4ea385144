// Generic scene nodes (parser::Node) turned into Coin's VRML97 node classes, for drawing what a
// segment, site, joint or skin holds. Only geometry and its appearance are converted: H-Anim
// nodes are skipped (CoinHumanoid places each converted subtree under its joint's matrix), as
// are sensors, scripts, interpolators and everything else that does not draw.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "parser/scene.h"

class SoNode;
class SoVRMLCoordinate;

namespace hanim::viewer {

// State shared by one conversion run: DEF/USE sharing (a node used twice becomes one Coin node
// with two parents), texture lookups, what was made and what was skipped.
struct GeometryConversion {
  std::string baseDirectory;  // ImageTexture urls resolve against it (the scene's folder)

  std::map<const parser::Node*, SoNode*> converted;  // each parser node, converted once
  // Coordinate nodes, so that the skin can be updated in place.
  std::map<const parser::Node*, SoVRMLCoordinate*> coordinates;
  int shapes = 0;                            // Shape nodes converted with a drawable geometry
  int texturesLoaded = 0;                    // PNG / JPEG ImageTextures read (others skipped)
  std::vector<std::string> skippedTypes;     // geometry/node types not drawn, once each
  std::vector<std::string> missingTextures;  // urls not found or not PNG/JPEG, once each
  std::vector<std::string> warnings;         // one line per problem kind, for the user

  // Every Coin node made is ref'ed here and released by the destructor.
  GeometryConversion() = default;
  GeometryConversion(const GeometryConversion&) = delete;
  GeometryConversion& operator=(const GeometryConversion&) = delete;
  ~GeometryConversion();
};

// The geometry types convertShape draws (X3D names): IndexedFaceSet, IndexedTriangleSet,
// IndexedLineSet, PointSet, Box, Sphere, Cylinder, Cone.
bool isDrawableGeometryType(std::string_view type);

// Converts `node` and what it groups: Shape (Appearance, Material, ImageTexture when a local PNG
// or JPEG),
// Transform, Group and its kin (Anchor, Collision, Billboard, StaticGroup; Switch and LOD keep
// their chosen / first child). Returns nullptr when nothing in it draws, or for H-Anim nodes.
// The returned node is owned by `conversion` (ref'ed there); a parent that adds it refs it too.
SoNode* convertNode(const parser::NodePtr& node, GeometryConversion& conversion);

// Converts the drawable nodes in `nodes` into one group; nullptr when none draws.
SoNode* convertNodes(const std::vector<parser::NodePtr>& nodes, GeometryConversion& conversion);

}  // namespace hanim::viewer
