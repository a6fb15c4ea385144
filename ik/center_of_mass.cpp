#include "ik/center_of_mass.h"

#include <algorithm>
#include <cmath>

#include "hanim/forward_kinematics.h"
#include "ik/detail/kinematics.h"

namespace hanim::ik {

MassDistribution massDistribution(const Humanoid& h) {
  const int n = h.jointCount();
  MassDistribution m;
  m.mass.assign(static_cast<std::size_t>(n), 0.0);
  m.centre.assign(static_cast<std::size_t>(n), Vec3::Zero());
  if (n == 0) return m;
  Globals g;
  computeGlobals(h, restPose(h), g);
  // The bone of each joint, in humanoid space at rest: centre → mean child centre.
  std::vector<Vec3> tip(static_cast<std::size_t>(n));
  std::vector<int> children(static_cast<std::size_t>(n), 0);
  std::vector<Vec3> childSum(static_cast<std::size_t>(n), Vec3::Zero());
  for (int j = 0; j < n; ++j)
    if (int p = h.parents[j]; p >= 0) {
      ++children[p];
      childSum[p] += g.centers[j];
    }
  for (int j = 0; j < n; ++j) {  // parents first: a leaf continues its parent's bone
    if (children[j] > 0) {
      tip[j] = childSum[j] / children[j];
    } else if (int p = h.parents[j]; p >= 0) {
      tip[j] = g.centers[j] + 0.5 * (tip[p] - g.centers[p]);
    } else {
      tip[j] = g.centers[j];
    }
  }
  auto local = [&](int j, const Vec3& humanoidPoint) {
    return Vec3(g.joints[j].inverse() * humanoidPoint);
  };
  std::vector<Vec3> midpoint(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) midpoint[j] = local(j, 0.5 * (g.centers[j] + tip[j]));

  double fileMass = 0;
  for (const Segment& s : h.segments)
    if (s.joint >= 0 && s.mass > 0) fileMass += s.mass;
  if (fileMass > 0) {
    m.fromFile = true;
    std::vector<Vec3> moment(static_cast<std::size_t>(n), Vec3::Zero());
    for (const Segment& s : h.segments) {
      if (s.joint < 0 || !(s.mass > 0)) continue;
      const Vec3 c =
          s.centerOfMass == Vec3::Zero() ? midpoint[s.joint] : Vec3(s.offset * s.centerOfMass);
      m.mass[s.joint] += s.mass;
      moment[s.joint] += s.mass * c;
    }
    for (int j = 0; j < n; ++j) {
      if (m.mass[j] > 0) m.centre[j] = moment[j] / m.mass[j];
      m.mass[j] /= fileMass;
    }
    return m;
  }
  double total = 0;
  for (int j = 0; j < n; ++j) {
    m.mass[j] = (tip[j] - g.centers[j]).norm();
    m.centre[j] = midpoint[j];
    total += m.mass[j];
  }
  if (total > 0)
    for (double& x : m.mass) x /= total;
  return m;
}

Vec3 centerOfMass(const Humanoid& h, const Pose& pose, const MassDistribution& m) {
  Globals g;
  computeGlobals(h, pose, g);
  Vec3 c = Vec3::Zero();
  for (int j = 0; j < h.jointCount(); ++j) c += m.mass[j] * (g.world[j] * m.centre[j]);
  return c;
}

Task centerOfMassTask(const MassDistribution& m, const Vec3& target, int priority, double weight) {
  Task t;
  t.kind = TaskKind::CenterOfMass;
  t.effector.name = "center_of_mass";
  t.targetPosition = target;
  t.masses = m.mass;
  t.massCentres = m.centre;
  t.priority = priority;
  t.weight = weight;
  return t;
}

Task centerOfMassTask(const Humanoid& h, const Vec3& target, int priority, double weight) {
  return centerOfMassTask(massDistribution(h), target, priority, weight);
}

namespace detail {

Vec3 centerOfMassOf(const Task& task, const IkData& data) {
  Vec3 c = Vec3::Zero();
  for (std::size_t j = 0; j < data.joints.size(); ++j)
    if (task.masses[j] != 0) c += task.masses[j] * (data.joints[j] * task.massCentres[j]);
  return data.toWorld * c;
}

void centerOfMassRows(const IkModel& model, const Task& task, IkData& data, int row,
                      const SolveOptions& options) {
  const Humanoid& h = *model.humanoid;
  const auto n = data.joints.size();
  data.subtreeMass.resize(n);
  data.subtreeMoment.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    data.subtreeMass[j] = task.masses[j];
    data.subtreeMoment[j] =
        task.masses[j] * (data.toWorld * (data.joints[j] * task.massCentres[j]));
  }
  for (std::size_t j = n; j-- > 0;)
    if (int p = h.parents[j]; p >= 0) {
      data.subtreeMass[p] += data.subtreeMass[j];
      data.subtreeMoment[p] += data.subtreeMoment[j];
    }
  Vec3 com = Vec3::Zero();
  for (std::size_t j = 0; j < n; ++j)
    if (h.parents[j] < 0) com += data.subtreeMoment[j];
  Vec3 e = task.targetPosition - com;
  if (e.norm() > options.maxPositionStep) e *= options.maxPositionStep / e.norm();
  const double w = task.weight;
  data.error.segment<3>(row) = w * e;
  for (int d = 0; d < model.dofs.size(); ++d) {
    const Dof& dof = model.dofs.dofs[d];
    const double g = w * dof.gain;
    const auto dj = static_cast<std::size_t>(dof.joint);
    if (dof.kind == DofKind::Translation)
      data.jacobian.block<3, 1>(row, d) = g * data.subtreeMass[dj] * data.axis[d];
    else
      data.jacobian.block<3, 1>(row, d) =
          g * data.axis[d].cross(data.subtreeMoment[dj] - data.subtreeMass[dj] * data.origin[d]);
  }
}

}  // namespace detail
}  // namespace hanim::ik
