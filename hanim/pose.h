// The mutable, per-instance state of a humanoid (the model/data split): one local
// translation, rotation and scale per joint, in the order of Humanoid::parents, plus the
// Humanoid's own transform. Joint centres and scaleOrientations stay in the model.
#pragma once

#include <vector>

#include "hanim/humanoid.h"
#include "hanim/transform.h"

namespace hanim {

struct Pose {
  std::vector<Vec3> translation;
  std::vector<Quat> rotation;  // unit quaternions
  std::vector<Vec3> scale;
  TransformFields humanoid;  // the Humanoid node's translation/rotation/scale/... fields
  // Per Humanoid::sites, the site's own transform fields (an animation may drive them); empty
  // means "as authored" (restPose fills them in).
  std::vector<TransformFields> sites;

  int jointCount() const { return static_cast<int>(rotation.size()); }
};

// The pose the file describes: every joint's authored translation/rotation/scale.
Pose restPose(const Humanoid& h);
// Every joint's translation 0, rotation identity, scale 1 (the humanoid transform kept).
Pose identityPose(const Humanoid& h);

}  // namespace hanim
