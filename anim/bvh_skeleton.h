// An H-Anim skeleton made from a BVH hierarchy, and the BVH frames as an HAnimMotion that
// drives it directly (`hanim import-bvh FILE.bvh` without --onto).
//
// The skeleton: one HAnimJoint per BVH joint, nested as in the file, named by the joint-name
// table (bvh_names.h; joints without an H-Anim counterpart keep their BVH name, prefix
// stripped), with `center` = the joint's rest position (the sum of the OFFSETs from the root)
// × metresPerUnit and identity rest rotations. Because BVH rest rotations are the identity as
// well, the joint's local rotation at a frame is exactly the BVH local rotation, and the root's
// translation field is its position channels × metresPerUnit (X3D: translation is added to the
// centre, as BVH adds the channels to the OFFSET). So the HAnimMotion is the BVH's own channel
// list and values, positions scaled, rotations in degrees as written.
//
// Each joint gets an HAnimSegment with one thin cylinder per bone (to each child joint and End
// Site) so that the result can be looked at (named after the standard segment of a standard
// joint); each End Site becomes an HAnimSite `<joint>_tip`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/bvh.h"
#include "anim/hanim_motion.h"
#include "parser/scene.h"

namespace hanim::anim {

// What a BVH length unit is in metres. BVH does not say; guessBvhUnits looks at the height of
// the rest pose (highest minus lowest joint or End Site along Y) and picks the unit, among
// metre, centimetre, millimetre, inch and the CMU/Acclaim unit (1/0.45 inch, used by the CMU
// database conversions), that makes it closest to 1.7 m on a log scale. The rest pose of all
// common exporters is standing (T-pose or A-pose), so its height is the body's height; a
// skeleton under 1e-9 tall stays in metres.
struct BvhUnits {
  double metresPerUnit = 1;
  std::string_view name = "m";  // "m", "cm", "mm", "in", "cmu", or "custom"
  double restHeight = 0;        // in file units
};
BvhUnits guessBvhUnits(const BvhMotion& m);
// "m", "cm", "mm", "in" / "inch", "cmu", or a positive number of metres per unit.
std::optional<BvhUnits> bvhUnitsFromName(std::string_view name);

// Rest positions (sum of OFFSETs) of the joints and End Sites, in file units.
void bvhRestPositions(const BvhMotion& m, std::vector<Eigen::Vector3d>& joints,
                      std::vector<Eigen::Vector3d>& endSites);

struct BvhSkeletonOptions {
  double metresPerUnit = 1;
  std::string name = "bvh_humanoid";  // the HAnimHumanoid's name; DEFs are prefixed with it
  double boneRadius = 0.012;          // metres; 0 = no segment geometry
};

struct BvhSkeleton {
  parser::Scene scene;                  // X3D 4.0, profile Immersive, component HAnim 1
  parser::NodePtr humanoid;             // the HAnimHumanoid node (motions go into its `motions`)
  std::vector<std::string> jointNames;  // per BVH joint, its HAnimJoint's name
};

// `hanimNames` has one entry per BVH joint ("" = no H-Anim name), as hanimJointsForBvh gives.
BvhSkeleton buildBvhSkeleton(const BvhMotion& m, const std::vector<std::string>& hanimNames,
                             const BvhSkeletonOptions& options = {});

// The frames as an HAnimMotion for the skeleton: one channel group per BVH joint that has
// channels, named jointNames[j], the channels as in the file, position values × metresPerUnit,
// frameDuration = Frame Time, endFrame = frames − 1, loop as given.
HAnimMotion bvhToMotion(const BvhMotion& m, const std::vector<std::string>& jointNames,
                        double metresPerUnit, const std::string& name, bool loop = true);

}  // namespace hanim::anim
