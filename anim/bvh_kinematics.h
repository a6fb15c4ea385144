// Rotation math and forward kinematics of a BVH skeleton, in the file's units.
//
// Conventions (the Biovision ones, as in Meredith & Maddock, "Motion Capture File Formats
// Explained", and every common reader):
// - A joint's local transform is T · R: translate, then rotate. Points of the child are mapped
//   to the parent by p_parent = T + R · p_child; global = global(parent) · local.
// - R composes the rotation channels in the order they are listed, angles in degrees:
//   `CHANNELS 3 Zrotation Xrotation Yrotation` gives R = Rz · Rx · Ry (R_first · R_second ·
//   R_third; each about the joint's own, already rotated, axes). Rotation and position channels
//   may come in any order; positions only ever contribute to T.
// - T = OFFSET + (Xposition, Yposition, Zposition) by default (Meredith & Maddock: "for the
//   root … the sum of the offset data and the translation data"). Blender's importer instead
//   treats position channels as absolute (they replace OFFSET); choose that with
//   BvhTranslation::ReplaceOffset. The two agree whenever the OFFSET of a joint with position
//   channels is zero, as in every file of our corpus (CMU, mocapbank, bvh_anim, pybvh).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <vector>

#include "anim/bvh.h"

namespace hanim::anim {

enum class BvhTranslation : std::uint8_t { AddOffset, ReplaceOffset };

// Pass as the frame to get the rest pose (every channel 0; offsets only).
inline constexpr std::size_t kBvhRestFrame = std::numeric_limits<std::size_t>::max();

// Unit quaternion of the joint's rotation channels at a frame (identity without any).
Eigen::Quaterniond bvhLocalRotation(const BvhMotion& m, std::size_t frame, std::size_t joint);
// The joint's local translation at a frame: OFFSET and its position channels.
Eigen::Vector3d bvhLocalTranslation(const BvhMotion& m, std::size_t frame, std::size_t joint,
                                    BvhTranslation mode = BvhTranslation::AddOffset);
// One rotation R = R_axis(angle) for a single rotation channel; angle in degrees.
Eigen::Quaterniond bvhAxisRotation(BvhChannel c, double degrees);

// Output of forward kinematics; the caller keeps one and reuses it across frames.
struct BvhGlobals {
  std::vector<Eigen::Quaterniond> rotations;  // per joint, relative to the file's world frame
  std::vector<Eigen::Vector3d> positions;     // per joint origin
  std::vector<Eigen::Vector3d> endSites;      // per End Site
};

// Global rotation and position of every joint and End Site at a frame (or kBvhRestFrame).
void computeBvhGlobals(const BvhMotion& m, std::size_t frame, BvhGlobals& out,
                       BvhTranslation mode = BvhTranslation::AddOffset);

}  // namespace hanim::anim
