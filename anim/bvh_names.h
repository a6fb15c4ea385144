// Which H-Anim 2019 joint a BVH joint stands for, for retargeting. BVH has no standard names,
// and the common families disagree ("LeftShoulder" is the clavicle for CMU and Mixamo but the
// shoulder joint for Biovision-style files), so lookups go through a naming family that can be
// guessed from the whole skeleton.
//
// The table (anim/bvh_names.cpp) maps a BVH joint to the H-Anim joint at the same place that
// rotates the same bone: a BVH joint's rotation turns the bone from it to its child.
// Joints with no H-Anim counterpart map to nothing: CMU LHipJoint/RHipJoint (fixed pelvis
// links at the hip centre), end joints such as Mixamo LeftToe_End/HeadTop_End/…4.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "anim/bvh.h"

namespace hanim::anim {

enum class BvhNaming : std::uint8_t {
  Cmu,        // CMU / Acclaim-derived: Hips LHipJoint LeftUpLeg … LowerBack Spine Spine1 Neck1
  Mixamo,     // MotionBuilder / Mixamo: Hips Spine Spine1 Spine2 … LeftHandIndex1 (mixamorig:)
  Biovision,  // Biovision / mocapbank: Hips Chest Chest2 LeftCollar LeftShoulder LeftElbow …
  Generic,    // unknown: only names that mean the same in every family are mapped
};

std::string_view bvhNamingName(BvhNaming n);

// Guesses the family from names that only one family uses (LHipJoint, LowerBack; Spine2,
// mixamorig:, LeftHandThumb1; Chest, LeftCollar, LeftElbow). Generic when nothing tells.
BvhNaming guessBvhNaming(const std::vector<std::string>& jointNames);

// The joint name without a namespace prefix such as "mixamorig:" or "mixamorig1:".
std::string_view stripBvhNamePrefix(std::string_view name);

// H-Anim 2019 joint name for a BVH joint name (compared ignoring case, after the prefix is
// stripped), or an empty view when the joint has no counterpart in that family.
std::string_view hanimJointForBvh(std::string_view bvhName, BvhNaming naming);

// True when the table knows the name in that family, even if it maps to nothing.
bool bvhJointIsKnown(std::string_view bvhName, BvhNaming naming);

// One H-Anim name per joint of the motion ("" where there is none), with the family guessed.
std::vector<std::string> hanimJointsForBvh(const BvhMotion& m);

}  // namespace hanim::anim
