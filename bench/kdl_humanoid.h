// The DOFs of an ik::IkModel as an Orocos KDL tree, so that KDL's solvers and ours solve the same
// problem. Every DOF becomes one KDL segment, in DOF order (KDL numbers a tree's joints in the
// order segments are added, so KDL joint i is our DOF i):
//   rotation DOF    Joint(RotAxis) about the DOF's world axis through the joint centre, both as
//                   they are in the build pose (every DOF at zero), f_tip = identity (KDL's
//                   Segment stores joint.pose(0)⁻¹ · f_tip, so the segment turns space about the
//                   centre: x ↦ R (x − c) + c);
//   translation DOF Joint(TransAxis) along the world axis.
// A segment hangs from the segment of the previous DOF that moves its joint (the nearest DOF up
// the tree), or from the base. With every upstream DOF at zero each segment's frame is the
// world frame, so rest-pose world axes and centres are what KDL wants.
// q mapping: Euler DOFs (limited joints) are our angles; a ball joint (no limits) is three KDL
// joints whose values are the joint's X·Y·Z Euler angles in its limit frame; translations are
// our values. Joints that carry no DOF keep their rest rotation, as in the IK model.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <span>
#include <string>
#include <vector>

#include "hanim/pose.h"
#include "ik/model.h"
#include "ik/task.h"

namespace hanim::bench {

struct KdlHumanoid {
  KDL::Tree tree{"base"};
  std::vector<std::string> endpoints;  // one fixed segment per effector ("effector0", …)
  KDL::JntArray lower, upper;          // per DOF; free rotations ±freeRange, translations ±1 m
  Pose zeroPose;                       // the build pose: every DOF at zero
};

// `freeRange`: the KDL limits given to free (ball-joint) rotation axes.
KdlHumanoid buildKdlHumanoid(const ik::IkModel& model, std::span<const ik::Effector> effectors,
                             double freeRange = M_PI);
// The chain from the base to effector `e` (the whole model when its DOFs form one chain).
KDL::Chain kdlChain(const KdlHumanoid& k, int e);

// Our pose for KDL joint values q (DOF order).
Pose poseFromQ(const ik::IkModel& model, const KdlHumanoid& k, const KDL::JntArray& q);
// World frame of an effector in `pose`, as a KDL frame.
KDL::Frame effectorFrame(const Humanoid& h, const Pose& pose, const ik::Effector& e);
// |Δp| (metres) and rotation angle (radians) between two frames.
void frameError(const KDL::Frame& a, const KDL::Frame& b, double& position, double& angle);

}  // namespace hanim::bench
