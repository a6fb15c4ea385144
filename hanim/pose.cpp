#include "hanim/pose.h"

namespace hanim {

Pose restPose(const Humanoid& h) {
  Pose p;
  const int n = h.jointCount();
  p.translation.reserve(n);
  p.rotation.reserve(n);
  p.scale.reserve(n);
  for (const Joint& j : h.joints) {
    p.translation.push_back(j.rest.translation);
    p.rotation.push_back(j.rest.rotation);
    p.scale.push_back(j.rest.scale);
  }
  p.humanoid = h.transform;
  p.sites.reserve(h.sites.size());
  for (const Site& site : h.sites) p.sites.push_back(site.local);
  return p;
}

Pose identityPose(const Humanoid& h) {
  Pose p;
  const auto n = static_cast<std::size_t>(h.jointCount());
  p.translation.assign(n, Vec3::Zero());
  p.rotation.assign(n, Quat::Identity());
  p.scale.assign(n, Vec3::Ones());
  p.humanoid = h.transform;
  return p;
}

}  // namespace hanim
