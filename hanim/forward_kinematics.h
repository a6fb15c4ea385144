// Forward kinematics: joint matrices from a Humanoid (model) and a Pose (data) into
// caller-owned buffers, without allocation.
//   G_j = G_parent(j) · offset_j · L_j,  L_j = x3dTransform(pose_j, centre_j, scaleOrientation_j)
// "Humanoid space" is inside the Humanoid's own transform (X_ITE's joint matrix, semantics
// §4.2); "world" adds the Humanoid's transform and the Transforms enclosing it.
#pragma once

#include <span>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"

namespace hanim {

struct Globals {
  std::vector<Affine> joints;  // humanoid space, per joint
  std::vector<Affine> world;   // world space, per joint
  std::vector<Vec3> centers;   // joint centre positions (G_j · centre_j), humanoid space
  std::vector<Vec3> worldCenters;
  std::vector<Vec3> sites;  // site origins, humanoid space, per Humanoid::sites
  std::vector<Vec3> worldSites;
  Affine humanoidToWorld = Affine::Identity();  // enclosing · x3dTransform(pose.humanoid)
};

// Sizes the buffers for `h` (the only allocation).
void resizeGlobals(const Humanoid& h, Globals& out);

// The hot path: humanoid-space joint matrices only. `out.size()` must be h.jointCount() and the
// pose must match; returns false (and leaves `out` alone) otherwise.
bool computeJointMatrices(const Humanoid& h, const Pose& pose, std::span<Affine> out);

// Everything in Globals. Resizes `out` only when its sizes do not match.
bool computeGlobals(const Humanoid& h, const Pose& pose, Globals& out);

}  // namespace hanim
