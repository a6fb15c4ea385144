// The course's moment method: for each DOF, starting with the one nearest the end point, the
// "moment" of the force F = target − end point about the joint's axis,
//   moment = (a × (p − c)) · F        (R = a × (p − c) is perpendicular to the axis, towards p)
// times the reducer k, is added to the angle; the end point follows each change before the next
// DOF is considered. Sweeps repeat until close enough (solve.cpp).
#include <algorithm>
#include <cmath>

#include "ik/detail/kinematics.h"

namespace hanim::ik::detail {

double momentLength(const IkModel& model, std::span<const Task> tasks, const IkData& data) {
  double l = 0;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    for (int d = 0; d < model.dofs.size(); ++d)
      if (model.dofs.dofs[d].kind != DofKind::Translation &&
          model.moves(d, tasks[t].effector.joint))
        l = std::max(l, (data.effPosition[t] - data.origin[d]).norm());
  return l > 1e-9 ? l : 1.0;
}

void momentSweep(const IkModel& model, std::span<const Task> tasks, IkData& data, double gain) {
  for (int d = model.dofs.size() - 1; d >= 0; --d) {
    const Dof& dof = model.dofs.dofs[d];
    double moment = 0;
    bool any = false;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      if (!model.moves(d, tasks[t].effector.joint)) continue;
      const Vec3& p = data.effPosition[t];
      const Vec3 f = tasks[t].targetPosition - p;
      const Vec3 r = dof.kind == DofKind::Translation
                         ? data.axis[d]
                         : Vec3(data.axis[d].cross(p - data.origin[d]));
      moment += tasks[t].weight * r.dot(f);
      any = true;
    }
    if (!any) continue;
    const double actual = applyDofDelta(model, data, d, gain * dof.gain * moment);
    if (actual != 0) followDof(model, tasks, data, d, actual);
  }
}

}  // namespace hanim::ik::detail
