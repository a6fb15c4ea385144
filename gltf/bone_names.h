// Which H-Anim 2019 joint a glTF / VRM node stands for. glTF has no standard bone names; the
// avatars people hold follow a few families, and VRM files say it outright in their humanoid
// extension. Lookups try, in order: the user's table (--map), the VRM humanoid bone of the node,
// then the node's name in the H-Anim vocabulary (hanim/name_mapping.h: 2019 names, 1.1 names,
// the course's French names), Mixamo ("mixamorig:LeftUpLeg"), Blender / Rigify ("upper_arm.L",
// "thigh.R", "DEF-forearm.L", "shin.l_Armature"), Unreal ("upperarm_l", "thigh_r", "spine_01")
// and the BVH tables (anim/bvh_names.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "anim/bvh_names.h"

namespace hanim::gltf {

enum class BoneNameSource : std::uint8_t {
  None,     // no standard joint: the node keeps its own name as a non-standard joint
  User,     // the --map table
  Vrm,      // the VRM humanoid extension (VRM 0.x `VRM.humanoid.humanBones`, 1.0 `VRMC_vrm`)
  HAnim,    // already an H-Anim name (2019, 1.1/200x alias, prefixed, course name)
  Mixamo,   // mixamorig: names
  Blender,  // Blender / Rigify names
  Unreal,   // Unreal Engine mannequin names
  Bvh,      // the BVH naming tables
  Shape,    // the skeleton's shape (gltf/skeleton_shape.h), when no name says anything
};
std::string_view boneNameSourceName(BoneNameSource s);  // "none", "user", "vrm", "hanim", ...

struct BoneNameMatch {
  std::string standard;  // the 2019 joint name; empty when none
  BoneNameSource source = BoneNameSource::None;
  std::string from;  // what matched: the VRM bone name, or the node name as written
};

// The H-Anim joint for a VRM humanoid bone name (VRM 0.x and 1.0 spellings; 0.x thumb
// Proximal/Intermediate/Distal are 1.0 Metacarpal/Proximal/Distal). Empty when none.
std::string_view hanimJointForVrmBone(std::string_view vrmBone, int vrmMajor);

// The VRM 1.0 humanoid bone for an H-Anim 2019 joint name, or empty (for writing VRM).
std::string_view vrmBoneForHanimJoint(std::string_view hanimJoint);
// The same in VRM 0.x spelling.
std::string_view vrm0BoneForHanimJoint(std::string_view hanimJoint);
// The bones VRM 1.0 requires (hips, spine, head, upper/lower legs, feet, upper/lower arms, hands).
const std::vector<std::string_view>& requiredVrmBones();

// The best match of one node name, without context (no VRM, no user table).
BoneNameMatch matchBoneName(std::string_view nodeName);

// Names for a whole skeleton. `names[i]` and `parents[i]` (-1 for roots) describe joint i;
// `vrmBones[i]` is its VRM humanoid bone ("" when none; the vector may be empty); `vrmMajor`
// is 0 or 1. A standard name is given to one joint only: a later joint that would take a name
// already used gets none (the first in `names` order wins, VRM and user matches before names).
std::vector<BoneNameMatch> mapSkeletonNames(const std::vector<std::string>& names,
                                            const std::vector<int>& parents,
                                            const std::vector<std::string>& vrmBones, int vrmMajor,
                                            const anim::BvhNameMap* user);

}  // namespace hanim::gltf
