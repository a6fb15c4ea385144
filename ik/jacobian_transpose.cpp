// Jacobian transpose: dq = α Jᵀe, with the step length α = ⟨e, JJᵀe⟩ / |JJᵀe|² (Buss 2004) that
// minimises the linearised error along Jᵀe. Every task stacked by weight.
#include "ik/detail/kinematics.h"

namespace hanim::ik::detail {

void transposeStep(const IkModel& model, IkData& data) {
  data.step.noalias() = data.jacobian.transpose() * data.error;  // gains are in J's columns
  // |J Jᵀe|² without a temporary: accumulate row by row.
  double num = data.step.squaredNorm(), den = 0;
  for (Eigen::Index r = 0; r < data.jacobian.rows(); ++r) {
    const double v = data.jacobian.row(r).dot(data.step);
    den += v * v;
  }
  const double alpha = den > 0 ? num / den : 0;
  // J holds w·gain·column; the step applied to a DOF is gain × (solution variable).
  for (int d = 0; d < model.dofs.size(); ++d) data.step[d] *= alpha * model.dofs.dofs[d].gain;
}

}  // namespace hanim::ik::detail
