// ik/solve.h on our models: targets made by forward kinematics of random in-limit poses of the
// left arm (clavicle, or shoulder where there is none, down to the wrist) are reached; limits
// hold after every solve; success rates, iterations and time per solve are reported.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "ik/solve.h"
#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

namespace {

// A random pose of `joints`: limited axes uniform in their range, locked at their value, free
// axes (and unconstrained ball joints) within ±1 rad.
Pose randomPose(const Humanoid& h, const std::vector<int>& joints, std::mt19937& rng) {
  Pose pose = restPose(h);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int j : joints) {
    const Joint& joint = h.joints[j];
    AxisLimit lim[3];
    bool any = false;
    for (int k = 0; k < 3; ++k) {
      lim[k] = axisLimit(joint, k);
      any |= lim[k].kind != AxisLimit::Free;
    }
    const Quat& l = joint.limitOrientation;
    if (!any) {
      const Vec3 v(unit(rng), unit(rng), unit(rng));
      pose.rotation[j] = l * Quat(Eigen::AngleAxisd(v.norm(), v.normalized())) * l.conjugate();
      continue;
    }
    Vec3 a;
    for (int k = 0; k < 3; ++k) {
      if (lim[k].kind == AxisLimit::Free)
        a[k] = unit(rng);
      else
        a[k] = std::uniform_real_distribution<double>(lim[k].lower, lim[k].upper)(rng);
    }
    pose.rotation[j] = eulerRotation(l, a);
  }
  return pose;
}

std::vector<int> leftArm(const Humanoid& h) {
  int top = resolveJoint(h, "l_sternoclavicular");
  if (top < 0) top = resolveJoint(h, "l_shoulder");
  return chainJoints(h, top, resolveJoint(h, "l_radiocarpal"));
}

struct Stats {
  int reached = 0, total = 0;
  long iterations = 0;
  double seconds = 0, worstViolation = 0;
};

Stats run(const Humanoid& h, Method method, int count, int restarts, double budget = 0) {
  const std::vector<int> arm = leftArm(h);
  REQUIRE(arm.size() >= 3);
  const IkModel model = makeIkModel(h, {.joints = arm});
  IkData data = makeIkData(model);
  const Effector wrist = *findEffector(h, "l_wrist");
  std::mt19937 rng(12345);  // the same targets for every method
  Stats s;
  for (int i = 0; i < count; ++i) {
    const Pose goal = randomPose(h, arm, rng);
    const Task task = positionTask(wrist, effectorPosition(h, goal, wrist));
    setPose(model, restPose(h), data);
    const auto t0 = std::chrono::steady_clock::now();
    const IkResult r = solve(
        model, std::span(&task, 1), data,
        {.method = method, .restarts = restarts, .timeBudget = budget, .budgetInCpuTime = true});
    s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++s.total;
    s.iterations += r.iterations;
    if (r.status != IkStatus::Reached && getenv("IK_DEBUG"))
      MESSAGE("fail " << i << " residual " << r.residuals[0].position << " it " << r.iterations);
    if (r.status == IkStatus::Reached) {
      ++s.reached;
      CHECK(effectorPosition(h, data.pose, wrist).isApprox(task.targetPosition, 1e-3));
    }
    s.worstViolation = std::max(s.worstViolation, test::worstLimitViolation(h, data.pose));
    for (int d = 0; d < model.dofs.size(); ++d) {
      const Dof& dof = model.dofs.dofs[d];
      if (dof.kind != DofKind::Euler) continue;
      CHECK(data.q[d] >= dof.lower);
      CHECK(data.q[d] <= dof.upper);
    }
  }
  return s;
}

void report(const char* file) {
  auto h = test::modelHumanoid(file);
  if (!h) return;
  for (Method m : {Method::Moment, Method::Ccd, Method::Transpose, Method::Dls, Method::Prioritized,
                   Method::Lm}) {
    for (int restarts : {0, 10}) {
      if (m == Method::Moment && restarts > 0) continue;  // too slow to restart in a test
      const int count = m == Method::Moment ? 25 : 100;
      const Stats s = run(*h, m, count, restarts);
      const double rate = 100.0 * s.reached / s.total;
      MESSAGE(std::string(file) << " " << methodName(m) << " restarts " << restarts << ": reached "
                                << s.reached << "/" << s.total << " (" << rate
                                << " %), mean iterations " << double(s.iterations) / s.total
                                << ", mean " << 1e3 * s.seconds / s.total << " ms/solve");
      CHECK(s.worstViolation <= 1e-9);
      if ((m == Method::Dls || m == Method::Prioritized || m == Method::Lm) && restarts > 0)
        CHECK(rate >= 95);
      if (m == Method::Lm) CHECK(rate >= (restarts > 0 ? 100 : 85));
    }
  }
}

}  // namespace

TEST_CASE("random reachable wrist targets on the LOA 1 humanoid are reached") {
  report("loa1_humanoid.x3d");
}
TEST_CASE("random reachable wrist targets on the LOA 2 humanoid are reached") {
  report("loa2_humanoid.x3d");
}
TEST_CASE("random reachable wrist targets on the course skeleton are reached within limits") {
  report("course_skeleton.wrl");
}

TEST_CASE("a time budget restarts until the course skeleton's targets are all reached") {
  auto h = test::modelHumanoid("course_skeleton.wrl");
  if (!h) return;
  const Stats once = run(*h, Method::Lm, 100, 0);
  const Stats budgeted = run(*h, Method::Lm, 100, 0, 0.05);
  MESSAGE("course_skeleton.wrl lm: " << once.reached << "/100 without restarts, "
                                     << budgeted.reached << "/100 with a 50 ms budget");
  CHECK(once.reached < 100);  // local minima from the rest pose: restarts are needed
  CHECK(budgeted.reached == 100);
  CHECK(budgeted.iterations > once.iterations);
}
