// Retargeting a BVH motion onto an existing H-Anim humanoid (`hanim import-bvh --onto`).
//
// The BVH and the humanoid disagree in four ways, each handled once (docs/bvh.md has figures):
//
// 1. Names. Each BVH joint gets an H-Anim name from the tables of bvh_names.h (user table
//    first); it drives the humanoid joint of that name. Humanoid joints nobody drives keep
//    their rest rotation; BVH joints whose H-Anim joint the humanoid lacks (a LOA 1 body has no
//    vt10 or vc4) drive nothing, and the swing correction of step 3 folds their bend into the
//    nearest driven joint above them.
//
// 2. Axes and size. Both sides are given a body frame: up = hip midpoint → head (skullbase),
//    left = right hip → left hip. M = F_humanoid · F_bvhᵀ, snapped to the nearest rotation
//    that permutes axes (mocap frames are axis-aligned; a slightly leaning model must not tilt
//    the motion), turns BVH world vectors into humanoid space: identity for Y-up files whose
//    actor faces +Z at rest (CMU, Mixamo), a half turn for files facing −Z. s = (sum of the
//    humanoid's thigh and shank lengths) / (the same in the BVH) turns file units into metres
//    at the humanoid's size (the height ratio when the legs are not mapped).
//
// 3. Rest poses. A BVH rest pose (all channels 0) has every global rotation = identity, and
//    is usually a T-pose; an H-Anim rest pose has arms down. A joint's motion is carried over
//    as a world-space rotation W applied to the humanoid's rest pose: R_j(f) = W_j(f) · R⁰_j,
//    R⁰_j the humanoid joint's rest global rotation. For a joint j driven by BVH joint b with
//    an aim child k (the next driven joint below j, b_k its BVH joint):
//      d_h = c_k − c_j                (humanoid bone at rest, joint centres)
//      d_b = M (P⁰_{b_k} − P⁰_b)        (BVH bone at rest, sums of OFFSETs)
//      A_j = the shortest-arc rotation taking d_h to d_b   (rest-pose compensation)
//      W_j(f) = S_j(f) · M Q_b(f) Mᵀ · A_j
//    where Q_b(f) is b's BVH global rotation at frame f. At a BVH rest frame W = A: the humanoid
//    takes the BVH's T-pose. S_j(f) is the shortest-arc rotation taking M Q_b Mᵀ A_j d_h to the
//    BVH's actual bone direction M (P_{b_k}(f) − P_b(f)); it is the identity (to rounding) when
//    b is b_k's parent, and otherwise brings in the bend of the BVH joints between b and b_k
//    that the humanoid does not have. Joints without an aim child (no driven joint below, or
//    several on both sides such as a wrist with fingers) use their parent's A and no S; the
//    root uses A = identity, since M already aligned the bodies. Twist about the bone follows
//    Q_b, the minimal-rotation choice of A adding none. The humanoid's local rotation is then
//    rot_j(f) = (R_parent(f) · offset_j)⁻¹ · R_j(f).
//
// 4. Root translation. The hip midpoint H (centre between the hip joints) is what moves the
//    same on both bodies (the BVH Hips joint and humanoid_root sit at different heights). Its
//    target position is H*(f) = O_h + s · (M H_bvh(f) − O_b), with O_b = M H_bvh(first frame)
//    with its height replaced by the BVH ground (the lowest foot point, joints and End Sites
//    below the hips, over the whole clip) and O_h = the humanoid's rest hip midpoint with its
//    height replaced by its rest sole (the lowest joint centre or site below the hips). So the
//    clip starts where the humanoid stands, the lowest foot contact of the clip lands on the
//    humanoid's floor, and heights and strides scale with the legs. The root's translation is
//    its rest translation + H*(f) − H(f), H(f) the hip midpoint after the rotations.
//
// The result is a Clip with one key per BVH frame (keys f / (frames − 1), cycleInterval =
// (frames − 1) · Frame Time, looping), a rotation track per driven joint and a translation
// track for the root.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "anim/bvh.h"
#include "anim/bvh_names.h"
#include "anim/clip.h"
#include "hanim/humanoid.h"
#include "parser/diagnostic.h"

namespace hanim::anim {

// How the root height follows the BVH (step 4 above).
//   Clip: one constant mapping of heights for the whole clip (the lowest foot point of the
//     clip lands on the floor). Faithful to the capture, but the foot geometries differ (the CMU
//     skeleton's ankle is 1.5 cm above its toe joint standing, an H-Anim body's 6.5 cm) and
//     the capture floor may be off level, so stance feet float or sink by several centimetres.
//   Contact (default): after step 4, the body is lifted or lowered at each frame so that its
//     lowest foot point (joint centres and sites below the hips) is as high above the floor as
//     the BVH's lowest foot point is above the BVH floor, where heights within the contact band
//     (contactBand × leg length) count as 0: a foot that is down stays on the floor, flight
//     phases (jumps, a runner's float) keep their height minus the band.
enum class BvhGround : std::uint8_t { Contact, Clip };

struct BvhRetargetOptions {
  BvhGround ground = BvhGround::Contact;
  double contactBand = 0.1;           // fraction of the humanoid's leg length (hip → ankle)
  const BvhNameMap* names = nullptr;  // the user's table, looked up first
  std::string clipName = "bvh";
  bool loop = true;
  bool snapAxes = true;  // snap M to an axis permutation (false: the exact body-frame rotation)
  // Called after each frame with (frames done, frame count); for progress bars.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct BvhRetargetResult {
  Clip clip;
  parser::Diagnostics diagnostics;
  double scale = 1;                                    // s: metres (humanoid) per BVH unit
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // M: BVH world → humanoid space
  std::vector<int> humanoidJoint;       // per BVH joint: the humanoid joint it drives, or -1
  std::vector<std::string> hanimNames;  // per BVH joint: its H-Anim name from the tables
  double bvhGround = 0;                 // BVH floor height at x = z = 0 (file units, after M)
  double floorTilt = 0;       // degrees: the BVH floor's tilt that was corrected (0 = flat)
  double humanoidGround = 0;  // the humanoid's rest sole height (metres)
  bool ok() const { return !diagnostics.hasErrors(); }
};

// Diagnostics (file = `file`, no line): error retarget-no-joint (no BVH joint drives any
// humanoid joint), retarget-no-frames; warning retarget-no-legs (scale from the height ratio);
// notes retarget-joint-absent (a BVH joint's H-Anim joint is not in the humanoid).
BvhRetargetResult retargetBvh(const BvhMotion& m, const Humanoid& h,
                              const BvhRetargetOptions& options = {}, const std::string& file = {});

}  // namespace hanim::anim
