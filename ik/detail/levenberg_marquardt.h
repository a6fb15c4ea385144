// The Levenberg–Marquardt method (Method::Lm), called by solve() for one attempt.
#pragma once

#include <chrono>
#include <span>

#include "ik/model.h"
#include "ik/solve.h"
#include "ik/task.h"

namespace hanim::ik::detail {

using Clock = std::chrono::steady_clock;

// One attempt from the pose in `data`; stops when every non-posture task is within tolerance,
// when it stalls (a local minimum: restarts are solve()'s business), at maxIterations or at
// `deadline`. Validation has been done by the caller.
IkResult solveLevenbergMarquardt(const IkModel& model, std::span<const Task> tasks, IkData& data,
                                 const SolveOptions& options, Clock::time_point deadline);

}  // namespace hanim::ik::detail
