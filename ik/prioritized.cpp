// Prioritized inverse kinematics after Baerlocher & Boulic (2004): each priority level is
// solved in the null space of the levels above it, on the error they leave; DOFs whose step
// would cross a limit are clamped there, removed from the active set, and the cascade is
// solved again (at most once per DOF).
#include <algorithm>
#include <cmath>

#include "ik/detail/kinematics.h"

namespace hanim::ik::detail {

void solveLevel(IkLevel& lv, Eigen::MatrixXd& projector, Eigen::VectorXd& step,
                const SolveOptions& options, bool project);

void cascadeStep(const IkModel& model, std::span<const Task> /*tasks*/, IkData& data,
                 const SolveOptions& options, bool prioritized, int levelLimit) {
  const int n = model.dofs.size();
  std::fill(data.active.begin(), data.active.end(), 1);
  data.fixedStep.setZero();
  int levelCount = static_cast<int>(data.levels.size());
  if (levelLimit >= 0) levelCount = std::min(levelCount, levelLimit);
  for (int pass = 0; pass <= n; ++pass) {
    data.step = data.fixedStep;
    data.projector.setZero();
    for (int d = 0; d < n; ++d) data.projector(d, d) = data.active[d];
    for (int l = 0; l < levelCount; ++l) {
      IkLevel& lv = data.levels[l];
      const auto jl = data.jacobian.middleRows(lv.firstRow, lv.rows);
      lv.r = data.error.segment(lv.firstRow, lv.rows);
      lv.r.noalias() -= jl * data.step;
      if (l == 0) {  // P0 is diagonal: zero the clamped columns instead of multiplying
        lv.jh = jl;
        for (int d = 0; d < n; ++d)
          if (!data.active[d]) lv.jh.col(d).setZero();
      } else {
        lv.jh.noalias() = jl * data.projector;
      }
      solveLevel(lv, data.projector, data.step, options, l + 1 < levelCount);
    }
    if (!prioritized) break;
    // The clamping loop: the first pass's violations are fixed at their limits.
    bool clamped = false;
    for (int d = 0; d < n; ++d) {
      const Dof& dof = model.dofs.dofs[d];
      if (!data.active[d] || dof.kind == DofKind::Ball || dof.gain <= 0) continue;
      const double v = data.q[d] + dof.gain * data.step[d];
      if (v > dof.upper || v < dof.lower) {
        const double limit = v > dof.upper ? dof.upper : dof.lower;
        data.fixedStep[d] = (limit - data.q[d]) / dof.gain;
        data.active[d] = 0;
        clamped = true;
      }
    }
    if (!clamped) break;
  }
  for (int d = 0; d < n; ++d) data.step[d] *= model.dofs.dofs[d].gain;
}

}  // namespace hanim::ik::detail
