// What inverse kinematics is asked to do: tasks on end effectors (a joint centre or a site, or
// any point fixed to a joint), each with a priority level (1 = most important) and a weight.
// Targets are in world space (the scene's coordinates: the Humanoid's own transform and the
// Transforms enclosing it applied), metres and radians.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "hanim/transform.h"

namespace hanim::ik {

// A frame rigidly attached to a joint: G_joint · (localPoint, localRotation).
struct Effector {
  int joint = -1;  // humanoid joint; -1 = fixed in humanoid space (a site outside the tree)
  Vec3 localPoint = Vec3::Zero();
  Quat localRotation = Quat::Identity();
  std::string name;  // for reports
};

// A joint centre (any name resolveJoint accepts) or a site (name as written, DEF or standard
// site name such as l_dactylion_tip). Joints are tried first.
std::optional<Effector> findEffector(const Humanoid& h, std::string_view name);
Effector jointCentre(const Humanoid& h, int joint);

enum class TaskKind : std::uint8_t {
  Position,     // 3 rows: effector point → targetPosition
  Orientation,  // 3 rows: effector frame → targetOrientation
  Frame,        // 6 rows: both
  Posture,      // one row per DOF: every DOF → its value in `posture` (redundancy resolution)
  // 3 rows: the whole body's centre of mass → targetPosition (ik/center_of_mass.h)
  CenterOfMass,
};

struct Task {
  TaskKind kind = TaskKind::Position;
  Effector effector;
  Vec3 targetPosition = Vec3::Zero();
  Quat targetOrientation = Quat::Identity();
  // Posture: the preferred pose (rotations / translations per humanoid joint).
  std::vector<Quat> postureRotations;
  std::vector<Vec3> postureTranslations;
  // CenterOfMass: per humanoid joint, its share of the mass (summing to 1) and where that mass
  // sits in the joint's own coordinates (massDistribution, ik/center_of_mass.h).
  std::vector<double> masses;
  std::vector<Vec3> massCentres;
  int priority = 1;   // 1 first; larger numbers are solved in the null space of smaller ones
  double weight = 1;  // scales the task's rows (within a level, and in solvers without levels)
};

Task positionTask(const Effector& e, const Vec3& target, int priority = 1, double weight = 1);
Task orientationTask(const Effector& e, const Quat& target, int priority = 1, double weight = 1);
Task frameTask(const Effector& e, const Vec3& position, const Quat& orientation, int priority = 1,
               double weight = 1);
Task postureTask(const Pose& preferred, int priority = 2, double weight = 1);

// Where the effector is in `pose` (world space), and its world orientation.
Vec3 effectorPosition(const Humanoid& h, const Pose& pose, const Effector& e);
Quat effectorOrientation(const Humanoid& h, const Pose& pose, const Effector& e);
// A fixed point: keep the effector where it is in `pose` (a support point).
Task fixedPointTask(const Humanoid& h, const Pose& pose, const Effector& e, int priority = 1,
                    double weight = 1);

// A target per time, for motion editing: sampled to one Task per frame. Positions are
// interpolated linearly, orientations by slerp; times ascending; clamped outside the range.
struct TrajectoryTask {
  TaskKind kind = TaskKind::Position;  // Position, Orientation or Frame
  Effector effector;
  std::vector<double> times;
  std::vector<Vec3> positions;     // Position / Frame
  std::vector<Quat> orientations;  // Orientation / Frame
  int priority = 1;
  double weight = 1;
};
// The task at time t; nullopt when the trajectory is empty or its arrays disagree in length.
std::optional<Task> taskAt(const TrajectoryTask& trajectory, double t);

}  // namespace hanim::ik
