// Standard joint names from a skeleton's shape, for skins whose node names say nothing (the
// Khronos samples have "node12" or no names at all). The rest pose of a standing figure, +Y
// up as glTF has it, shows what its joints are: the pelvis is the first joint with two chains
// reaching far down (the legs) and one reaching up (the spine); the spine ends at the chest,
// where two chains go sideways (the arms) and one goes on up (neck and head). The toes show
// which way the figure faces, and so which leg and arm is the left one (H-Anim: left = up ×
// forward). Nothing is named unless the whole shape is found.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "gltf/bone_names.h"

namespace hanim::gltf {

// `parents[i]` (-1 for roots, parents before children) and `rest[i]` (rest world position)
// describe joint i. Fills the joints of `match` whose source is None with source Shape and a
// standard name no other joint has; returns how many were named (0 when the shape is not a
// standing humanoid's). Names: humanoid_root (and sacroiliac when the pelvis is not the root),
// l_/r_ hip, knee, talocrural, metatarsophalangeal_2, vl5, vt1, vc4, skullbase,
// sternoclavicular, shoulder, elbow, radiocarpal.
int nameSkeletonByShape(const std::vector<int>& parents, const std::vector<Eigen::Vector3d>& rest,
                        std::vector<BoneNameMatch>& match);

}  // namespace hanim::gltf
