// The whole body's centre of mass as an IK task (TaskKind::CenterOfMass).
//
// Masses, per joint (what moves with the joint's frame):
//   - when the file gives segment masses (HAnimSegment.mass > 0 on some segment), those: a
//     joint's mass is the sum of its segments', placed at their centerOfMass (in the segment's
//     coordinates, i.e. the joint's with the segment's enclosing Transforms); a centerOfMass of
//     exactly 0 0 0 (the X3D default, "not given") is replaced by the bone midpoint below;
//   - otherwise a stand-in, not anthropometry: each joint's bone runs from its centre to the
//     mean centre of its children (at the rest pose), its mass is proportional to the bone's
//     length and sits at the bone's midpoint; a joint without children (head, hands, feet at
//     low LOA) continues its parent's bone by half that bone's length.
// The shares are normalised to sum to 1 (only the weighted mean matters to the task).
//
// Jacobian (centre_of_mass.cpp): for a rotation DOF about axis a through o, moving the
// subtree S of its joint, ∂c/∂θ = a × (Σ_{j∈S} m_j p_j − (Σ_{j∈S} m_j) o); for a translation
// DOF along a, (Σ_{j∈S} m_j) a. Subtree sums are accumulated leaves-first once per build.
#pragma once

#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "ik/task.h"

namespace hanim::ik {

struct MassDistribution {
  std::vector<double> mass;  // per joint, summing to 1 (all 0 when the humanoid has none)
  std::vector<Vec3> centre;  // per joint, in the joint's own coordinates
  bool fromFile = false;     // segment masses from the file (else the length stand-in)
};

MassDistribution massDistribution(const Humanoid& h);

// World position of the centre of mass of `pose`.
Vec3 centerOfMass(const Humanoid& h, const Pose& pose, const MassDistribution& m);

// A task moving the centre of mass to `target` (world).
Task centerOfMassTask(const MassDistribution& m, const Vec3& target, int priority = 1,
                      double weight = 1);
Task centerOfMassTask(const Humanoid& h, const Vec3& target, int priority = 1, double weight = 1);

}  // namespace hanim::ik
