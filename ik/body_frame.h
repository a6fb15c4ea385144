// The figure's own directions and proportions, read from its joints. H-Anim figures face +Z
// with +Y up and their left on +X, but avatars read from glTF need not (VRM 0.x faces −Z) and
// come in any size, so motions that mean "forward", "sideways" or "seat height" ask this
// instead of assuming the axes and a 1.75 m figure.
#pragma once

#include "hanim/humanoid.h"
#include "hanim/pose.h"

namespace hanim::ik {

struct BodyFrame {
  // Unit and orthonormal, world space: forward = left × up (+Z, +X, +Y for an H-Anim figure).
  Vec3 up = Vec3::UnitY(), forward = Vec3::UnitZ(), left = Vec3::UnitX();
  double floor = 0;      // world height of the lowest joint centre (≈ the soles)
  double hipHeight = 0;  // mean hip joint centre height above `floor` (0 without hips)
};

// Up is the humanoid's +Y in world space; left is from the right hip to the left hip (else the
// right shoulder to the left one), made orthogonal to up. Heights are along world Y.
BodyFrame bodyFrame(const Humanoid& h, const Pose& pose);

// `worldAxis` in joint j's own rotation frame at `pose`, so that multiplying the joint's
// rotation on the right by a rotation about the returned axis turns the joint about worldAxis.
Vec3 jointLocalAxis(const Humanoid& h, const Pose& pose, int joint, const Vec3& worldAxis);

}  // namespace hanim::ik
