#include "ik/body_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hanim/forward_kinematics.h"
#include "ik/dofs.h"

namespace hanim::ik {
namespace {

// The mean height of the pair's joint centres, or NaN when either is missing.
double meanHeight(const Humanoid& h, const Globals& g, const char* l, const char* r) {
  const int a = resolveJoint(h, l), b = resolveJoint(h, r);
  if (a < 0 || b < 0) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (g.worldCenters[a].y() + g.worldCenters[b].y());
}

// Right-to-left vector of the first pair found, or zero.
Vec3 sideways(const Humanoid& h, const Globals& g) {
  for (auto [l, r] : {std::pair{"l_hip", "r_hip"}, std::pair{"l_shoulder", "r_shoulder"}}) {
    const int a = resolveJoint(h, l), b = resolveJoint(h, r);
    if (a >= 0 && b >= 0) return g.worldCenters[a] - g.worldCenters[b];
  }
  return Vec3::Zero();
}

}  // namespace

BodyFrame bodyFrame(const Humanoid& h, const Pose& pose) {
  BodyFrame f;
  Globals g;
  if (h.jointCount() == 0 || !computeGlobals(h, pose, g)) return f;
  f.up = (g.humanoidToWorld.linear() * Vec3::UnitY()).normalized();
  f.left = (g.humanoidToWorld.linear() * Vec3::UnitX()).normalized();
  Vec3 side = sideways(h, g);
  side -= side.dot(f.up) * f.up;
  if (side.norm() > 1e-9) {
    f.left = side.normalized();
  } else {
    f.left = (f.left - f.left.dot(f.up) * f.up).normalized();
  }
  f.forward = f.left.cross(f.up);
  f.floor = std::numeric_limits<double>::infinity();
  for (const Vec3& c : g.worldCenters) f.floor = std::min(f.floor, c.y());
  const double hips = meanHeight(h, g, "l_hip", "r_hip");
  if (!std::isnan(hips)) f.hipHeight = hips - f.floor;
  return f;
}

Vec3 jointLocalAxis(const Humanoid& h, const Pose& pose, int joint, const Vec3& worldAxis) {
  Globals g;
  if (joint < 0 || joint >= h.jointCount() || !computeGlobals(h, pose, g)) return worldAxis;
  return (g.world[joint].linear().inverse() * worldAxis).normalized();
}

}  // namespace hanim::ik
