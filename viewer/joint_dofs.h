// A joint's degrees of freedom as the viewer's sliders show them: F/T/P = rotations about the
// X, Y, Z axes of the joint's limitOrientation frame, in degrees, within llimit/ulimit (±180
// when unconstrained; an axis with llimit == ulimit is locked, as the course's models write it).
// The rotation is q = L · Rx(x) · Ry(y) · Rz(z) · L⁻¹ (L = limitOrientation). No Coin, no Qt.
#pragma once

#include <array>

#include "hanim/humanoid.h"

namespace hanim::viewer {

struct DofRange {
  double lower = -180.0, upper = 180.0;  // degrees
  bool locked = false;
};

std::array<DofRange, 3> dofRanges(const Joint& joint);

// The angles (degrees, y in [-90, 90]) of `rotation` in the joint's frame, and back.
std::array<double, 3> dofAngles(const Joint& joint, const Quat& rotation);
Quat rotationFromDofs(const Joint& joint, const std::array<double, 3>& degrees);

}  // namespace hanim::viewer
