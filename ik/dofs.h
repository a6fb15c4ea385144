// The degrees of freedom inverse kinematics may move, read from a Humanoid: per joint the free
// rotation axes (F = X flexion, T = Y twist, P = Z pivot, in the joint's limitOrientation
// frame) with their limits and stiffness, and optionally the root's translation.
//
// Limits (llimit / ulimit, radians, X Y Z). Rule, per axis k:
//   - no value for k in llimit or ulimit (empty lists, short lists): free;
//   - llimit[k] < ulimit[k]: limited to that range (reversed pairs are swapped);
//   - llimit[k] == ulimit[k]: locked (the course skeleton writes "this joint has no T" so);
//   - except when the two whole vectors are equal (`0 0 0` / `0 0 0` is what X3D 4 writers
//     and X_ITE put on every joint, and the spec says "equal llimit/ulimit means no
//     constraint"): then all three axes are free. DofOptions::equalLimitsMeanFree = false
//     turns that exception off (every equal axis locked).
// Stiffness s (clamped to [0, 1]) scales every step of its axis by (1 − s); s = 1 freezes it.
//
// Rotation parameterisation:
//   - a joint with at least one limited or locked axis uses absolute Euler angles in its limit
//     frame L:  rotation = L · Rx(θx) · Ry(θy) · Rz(θz) · L⁻¹. Each limit is then a box bound
//     on one coordinate (exact, clamping is trivial) and the Jacobian columns are the exact
//     partial derivatives (world axes L·x, L·Rx·y, L·Rx·Ry·z through the joint centre). Locked
//     axes keep the angle the start pose has (normally 0). The angles are absolute (the spec
//     bounds the joint's rotation, not its change from rest); θy ∈ [−π/2, π/2] on decomposition.
//   - a joint with no constraint at all is a ball joint: three incremental rotations about the
//     limit-frame axes fixed in the parent frame, rotation ← L·exp(δ)·L⁻¹·rotation. No gimbal
//     lock, nothing to clamp.
//   - root translation: the root joint's `translation` field, three prismatic DOFs along the
//     parent (humanoid-space) axes.
// Order: DOFs follow the joint order (parents first); within a joint translation X Y Z, then
// rotation X Y Z. Solvers that sweep "nearest the end point first" walk this list backwards:
// a DOF never moves the axis of a DOF before it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/transform.h"

namespace hanim::ik {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class DofKind : std::uint8_t { Euler, Ball, Translation };

struct Dof {
  int joint = -1;  // humanoid joint index
  DofKind kind = DofKind::Euler;
  int axis = 0;                        // 0 X (F), 1 Y (T), 2 Z (P)
  double lower = -kInf, upper = kInf;  // radians (Euler) or metres; ±inf = unbounded
  double gain = 1;                     // 1 − stiffness
  int slot = -1;                       // index into DofSet::joints
};

// One participating joint.
struct JointDofs {
  int joint = -1;
  DofKind rotation = DofKind::Euler;           // Euler or Ball; meaningless when rotationCount == 0
  int firstRotation = -1, rotationCount = 0;   // contiguous rotation DOFs
  std::array<int, 3> rotationDof{-1, -1, -1};  // DOF index of axis X/Y/Z, -1 = locked
  int firstTranslation = -1;                   // three translation DOFs, or -1
  Quat limitOrientation = Quat::Identity();
};

struct DofOptions {
  // Joints whose rotation takes part. Empty = every joint except the roots.
  std::vector<int> joints;
  bool rootRotation = false;     // add the rotation of the root joint(s) (parent −1)
  bool rootTranslation = false;  // add the translation of the root joint(s)
  bool equalLimitsMeanFree = true;
};

struct DofSet {
  std::vector<Dof> dofs;
  std::vector<JointDofs> joints;  // participating joints, in humanoid order
  std::vector<int> slotOfJoint;   // per humanoid joint: index into `joints` or -1
  int size() const { return static_cast<int>(dofs.size()); }
};

// How one axis of a joint is constrained.
struct AxisLimit {
  enum Kind : std::uint8_t { Free, Limited, Locked } kind = Free;
  double lower = -kInf, upper = kInf;  // Limited: the range; Locked: lower == upper
};
AxisLimit axisLimit(const Joint& joint, int axis, bool equalLimitsMeanFree = true);
// (1 − stiffness[axis]), stiffness clamped to [0, 1]; 1 when not given.
double axisGain(const Joint& joint, int axis);

DofSet buildDofSet(const Humanoid& h, const DofOptions& options = {});

// A joint by any name it answers to: `name` as written, DEF, 2019 standard name, or any name
// that maps to the same standard joint (l_wrist, POIGNET G., poignet_g). -1 if none.
int resolveJoint(const Humanoid& h, std::string_view name);
// The joints from `top` down to `bottom` (both included, parents first); empty unless `bottom`
// is `top` or one of its descendants.
std::vector<int> chainJoints(const Humanoid& h, int top, int bottom);
// `top` and every joint below it, parents first.
std::vector<int> subtreeJoints(const Humanoid& h, int top);
// Per joint, one past the last joint of its subtree (the tree is depth first, so a subtree is
// the contiguous range [j, subtreeEnd[j])).
std::vector<int> subtreeEnds(const Humanoid& h);

// L · Rx(a.x) · Ry(a.y) · Rz(a.z) · L⁻¹.
Quat eulerRotation(const Quat& limitOrientation, const Vec3& angles);
// The inverse: angles with θy in [−π/2, π/2], θx and θz in (−π, π].
Vec3 eulerAngles(const Quat& limitOrientation, const Quat& rotation);

}  // namespace hanim::ik
