// A humanoid as an Open Inventor graph, built once and updated per pose. Coin draws; it does
// not do the H-Anim hierarchy: every joint's geometry sits under one SoMatrixTransform that
// update() sets to the joint's world matrix from our forward kinematics (the Humanoid's own
// transform and the Transforms enclosing it included). The graph is
//   root
//   ├─ geometry (SoSeparator)
//   │   ├─ one SoSeparator per joint, named after it: SoMatrixTransform (named after the joint),
//   │   │   the joint's own non-H-Anim children, then per segment / site with geometry a
//   │   │   SoSeparator with the fixed offset (a second SoMatrixTransform) and the geometry
//   │   ├─ sites relative to the humanoid, under the humanoid matrix
//   │   └─ skin: the Humanoid's skin Shapes under the humanoid matrix; update() writes the
//   │      skinned skinCoord points (and skinNormal vectors) into their shared Coordinate
//   └─ overlay (SoSwitch): the skeleton (a sphere per joint centre, a cylinder per bone) and a
//      small cube per site. Shown by default only when the file has no geometry.
#pragma once

#include <Inventor/SbBox.h>
#include <Inventor/SbLinear.h>

#include <string>
#include <vector>

#include "hanim/forward_kinematics.h"
#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "hanim/skin.h"
#include "parser/scene.h"

class SoMatrixTransform;
class SoNode;
class SoSeparator;
class SoSwitch;
class SoVRMLCoordinate;
class SoVRMLNormal;

namespace hanim::viewer {

// A Viewpoint of the file, placed in world space (at the rest pose when inside the humanoid).
struct ViewpointCandidate {
  std::string description, def;
  SbVec3f position{0.0f, 0.0f, 10.0f};
  SbRotation orientation = SbRotation::identity();
  float fieldOfView = 0.785398f;  // radians; the smaller of the image's two angles
};

struct CoinHumanoidStats {
  int segmentShapes = 0;  // Shape nodes drawn from segments, sites and joints' own children
  int skinShapes = 0;     // Shape nodes drawn from the Humanoid's skin field
  int texturesLoaded = 0;
  int skinVertices = 0;  // skinCoord points moved by skinning each update (0: none / static)
  std::vector<std::string> missingTextures;  // urls not found locally or not PNG/JPEG
  std::vector<std::string> skippedTypes;     // node types met but not drawn (Text, ...)
};

// A Coin node name for a joint, segment or site name: characters Coin refuses in names
// (space, . + ' " \ { } and controls) become '_', a leading digit gets a '_' prefix, and an
// empty name becomes `fallback`.
std::string coinName(const std::string& name, const std::string& fallback);

class CoinHumanoid {
 public:
  // Builds the graph and poses it at the rest pose. `scene` is the one `humanoid` was built from
  // (textures resolve against its folder; its top-level Viewpoints become candidates).
  CoinHumanoid(const Humanoid& humanoid, const parser::Scene& scene);
  ~CoinHumanoid();
  CoinHumanoid(const CoinHumanoid&) = delete;
  CoinHumanoid& operator=(const CoinHumanoid&) = delete;

  // Sets every matrix (joints, humanoid, overlay) and the skin from `pose`. False, with the graph
  // unchanged, when the pose does not fit the humanoid.
  bool update(const Pose& pose);

  SoSeparator* root() const { return root_; }
  SoSeparator* geometry() const { return geometry_; }  // file geometry and skin only
  SoSeparator* overlay() const { return overlay_; }    // skeleton and site markers
  void setSkeletonVisible(bool visible);
  bool skeletonVisible() const;
  bool hasGeometry() const { return stats_.segmentShapes + stats_.skinShapes > 0; }

  const Humanoid& humanoid() const { return humanoid_; }
  const Globals& globals() const { return globals_; }  // from the last update
  // The SoMatrixTransform carrying joint j's world matrix, and the separator holding its
  // geometry (for picking: a picked path through jointSeparator(j) belongs to joint j).
  SoMatrixTransform* jointTransform(int joint) const { return jointTransforms_[joint]; }
  SoSeparator* jointSeparator(int joint) const { return jointSeparators_[joint]; }
  // The joint whose separator is on `path`-like node list, -1 if none (for picking).
  int jointOfNode(const SoNode* node) const;

  const std::vector<ViewpointCandidate>& viewpoints() const { return viewpoints_; }
  const CoinHumanoidStats& stats() const { return stats_; }
  // One line per problem (missing textures, node types not drawn); empty when all drew.
  std::vector<std::string> warnings() const;

  // World-space box of what is drawn now (geometry and, when shown, the overlay).
  SbBox3f boundingBox() const;

 private:
  void build(const parser::Scene& scene);
  void buildOverlay();
  void collectViewpoints(const parser::Scene& scene);
  void bindSkinMesh(const std::string& file);
  // Linear blend skinning (hanim/skin.h) of skinCoord / skinNormal from globals_.joints.
  void updateSkin();

  Humanoid humanoid_;
  Globals globals_;
  struct Conversion;
  Conversion* conversion_ = nullptr;  // owns the converted Coin nodes (scene_geometry.h)
  SoSeparator* root_ = nullptr;
  SoSeparator* geometry_ = nullptr;
  SoSeparator* overlay_ = nullptr;
  SoSwitch* overlaySwitch_ = nullptr;
  SoMatrixTransform* humanoidTransform_ = nullptr;  // for sites relative to the humanoid
  SoMatrixTransform* skinTransform_ = nullptr;
  SoVRMLCoordinate* skinCoordinate_ = nullptr;  // the Coordinate shared with skinCoord, if drawn
  SoVRMLNormal* skinNormal_ = nullptr;          // the Normal shared with skinNormal, if drawn
  SkinBinding skinBinding_;
  SkinMatrices skinMatrices_;
  std::vector<Vec3> skinRestPoints_, skinRestNormals_, skinPoints_, skinNormals_;
  std::vector<std::string> skinWarnings_;
  std::vector<SoMatrixTransform*> jointTransforms_;
  std::vector<SoSeparator*> jointSeparators_;
  std::vector<SoNode*> jointMarkers_;    // SoTranslation per joint centre
  std::vector<SoNode*> boneTransforms_;  // SoMatrixTransform per joint with a parent
  std::vector<SoSwitch*> boneSwitches_;  // hides zero-length bones
  std::vector<SoNode*> siteMarkers_;     // SoTranslation per site
  float markerRadius_ = 0.01f;
  std::vector<ViewpointCandidate> viewpoints_;
  CoinHumanoidStats stats_;
};

}  // namespace hanim::viewer
