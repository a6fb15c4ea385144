// Cyclic coordinate descent: for each DOF, nearest the end point first, the rotation about its
// axis (or the shift along it) that best brings the effectors to their targets, in the weighted
// least-squares sense: δ = atan2(Σ w a·(u⊥ × v⊥), Σ w u⊥·v⊥), u = p − c, v = target − c
// projected on the plane normal to the axis. The end points follow each change.
#include <cmath>

#include "ik/detail/kinematics.h"

namespace hanim::ik::detail {

void ccdSweep(const IkModel& model, std::span<const Task> tasks, IkData& data) {
  for (int d = model.dofs.size() - 1; d >= 0; --d) {
    const Dof& dof = model.dofs.dofs[d];
    const Vec3& a = data.axis[d];
    double s = 0, c = 0;
    bool any = false;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      if (!model.moves(d, tasks[t].effector.joint)) continue;
      const double w = tasks[t].weight;
      const Vec3& p = data.effPosition[t];
      const Vec3& target = tasks[t].targetPosition;
      any = true;
      if (dof.kind == DofKind::Translation) {
        s += w * a.dot(target - p);
        c += w * a.squaredNorm();
        continue;
      }
      Vec3 u = p - data.origin[d], v = target - data.origin[d];
      u -= a.dot(u) * a;
      v -= a.dot(v) * a;
      s += w * a.dot(u.cross(v));
      c += w * u.dot(v);
    }
    if (!any) continue;
    double delta = 0;
    if (dof.kind == DofKind::Translation)
      delta = c > 0 ? s / c : 0;
    else if (s != 0 || c != 0)
      delta = std::atan2(s, c);
    const double actual = applyDofDelta(model, data, d, dof.gain * delta);
    if (actual != 0) followDof(model, tasks, data, d, actual);
  }
}

}  // namespace hanim::ik::detail
