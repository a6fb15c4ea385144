// ik/solve.h: every solver on closed-form cases (the planar two-link arm), random reachable
// targets made by forward kinematics of random in-limit poses, priorities and limits.
#include "ik/solve.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <random>

#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

namespace {

constexpr double kL1 = 0.3, kL2 = 0.25;

// A planar arm in the XY plane: shoulder at the origin, elbow at (L1, 0, 0), wrist at
// (L1 + L2, 0, 0); shoulder and elbow turn about Z only (X and Y locked by zero ranges).
const char* kArm = R"(<X3D profile="Immersive" version="4.0"><Scene>
<HAnimHumanoid name="arm" version="2.0">
 <HAnimJoint containerField="skeleton" name="humanoid_root">
  <HAnimJoint name="l_shoulder" llimit="0 0 -3" ulimit="0 0 3">
   <HAnimJoint name="l_elbow" center="0.3 0 0" llimit="0 0 -3" ulimit="0 0 3">
    <HAnimJoint name="l_radiocarpal" center="0.55 0 0"/>
   </HAnimJoint>
  </HAnimJoint>
 </HAnimJoint>
</HAnimHumanoid></Scene></X3D>)";

const Method kMethods[] = {Method::Moment, Method::Ccd,         Method::Transpose,
                           Method::Dls,    Method::Prioritized, Method::Lm};

double angleOf(const Quat& q) {  // rotation about +Z, in (−π, π]
  return 2 * std::atan2(q.z(), q.w());
}
double wrap(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

TEST_CASE("every solver reaches a two-link target with the analytic angles, elbow as it starts") {
  auto h = test::humanoidFromText(kArm, "arm.x3d");
  REQUIRE(h);
  const int shoulder = h->findJoint("l_shoulder"), elbow = h->findJoint("l_elbow");
  IkModel model = makeIkModel(*h, {.joints = {shoulder, elbow}});
  REQUIRE(model.dofs.size() == 2);
  const Effector wrist = *findEffector(*h, "l_wrist");  // 1.1 name of l_radiocarpal
  const Vec3 target(0.2, 0.35, 0);
  // Law of cosines: θ2 = ±acos((d² − L1² − L2²) / (2 L1 L2)), θ1 = atan2(y, x) − atan2(L2 sin θ2,
  // L1 + L2 cos θ2).
  const double d2 = target.squaredNorm();
  const double c2 = (d2 - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
  for (Method m : kMethods) {
    for (double startElbow : {1.0, -1.0}) {
      CAPTURE(methodName(m));
      CAPTURE(startElbow);
      Pose pose = restPose(*h);
      pose.rotation[elbow] = Quat(Eigen::AngleAxisd(startElbow, Vec3::UnitZ()));
      const Task task = positionTask(wrist, target);
      IkResult r = solve(model, std::span(&task, 1), pose, {.method = m});
      CHECK(r.status == IkStatus::Reached);
      CHECK(r.residuals[0].position <= 1e-4);
      const double t2 = angleOf(pose.rotation[elbow]), t1 = angleOf(pose.rotation[shoulder]);
      const double expect2 = std::copysign(std::acos(c2), startElbow);
      const double expect1 = std::atan2(target.y(), target.x()) -
                             std::atan2(kL2 * std::sin(expect2), kL1 + kL2 * std::cos(expect2));
      // CCD may swing the elbow through to the other branch; the others follow the start.
      if (m == Method::Ccd && std::signbit(t2) != std::signbit(expect2)) {
        MESSAGE("ccd switched elbow branch");
        continue;
      }
      CHECK(std::abs(wrap(t2 - expect2)) < 1e-3);
      CHECK(std::abs(wrap(t1 - expect1)) < 1e-3);
    }
  }
}

TEST_CASE("an unreachable target ends stretched, pointing at it, with status Unreachable") {
  auto h = test::humanoidFromText(kArm, "arm.x3d");
  REQUIRE(h);
  const int shoulder = h->findJoint("l_shoulder"), elbow = h->findJoint("l_elbow");
  IkModel model = makeIkModel(*h, {.joints = {shoulder, elbow}});
  const Vec3 target(0.3, 0.8, 0);  // |target| = 0.854 > L1 + L2 = 0.55
  for (Method m : kMethods) {
    CAPTURE(methodName(m));
    Pose pose = restPose(*h);
    pose.rotation[elbow] = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
    const Task task = positionTask(*findEffector(*h, "l_radiocarpal"), target);
    IkResult r = solve(model, std::span(&task, 1), pose, {.method = m});
    CHECK(r.status == IkStatus::Unreachable);
    CHECK(std::abs(wrap(angleOf(pose.rotation[elbow]))) < 2e-3);
    CHECK(std::abs(wrap(angleOf(pose.rotation[shoulder]) - std::atan2(0.8, 0.3))) < 2e-3);
    CHECK(r.residuals[0].position == doctest::Approx(target.norm() - kL1 - kL2).epsilon(1e-5));
  }
}

TEST_CASE("a lower-priority task never disturbs a higher one") {
  auto h = test::modelHumanoid("loa2_humanoid.x3d");
  if (!h) return;
  const std::vector<int> arm =
      chainJoints(*h, resolveJoint(*h, "l_sternoclavicular"), resolveJoint(*h, "l_radiocarpal"));
  REQUIRE(arm.size() == 5);  // sternoclavicular, acromioclavicular, shoulder, elbow, wrist
  const IkModel model = makeIkModel(*h, {.joints = arm});
  const Effector wrist = *findEffector(*h, "l_wrist"), elbow = *findEffector(*h, "l_elbow");
  const Pose rest = restPose(*h);
  const Vec3 w0 = effectorPosition(*h, rest, wrist), e0 = effectorPosition(*h, rest, elbow);
  // Level 1: the wrist forward and up; level 2: the elbow far out to the side (it cannot get
  // there while the wrist holds, so the two conflict).
  const Task level1 = positionTask(wrist, w0 + Vec3(0.05, 0.25, 0.25), 1);
  const Task level2 = positionTask(elbow, e0 + Vec3(0.4, 0.3, -0.2), 2);
  const SolveOptions tight{.method = Method::Prioritized, .positionTolerance = 1e-13};

  Pose alone = rest;
  IkResult r1 = solve(model, std::span(&level1, 1), alone, tight);
  const Task both[] = {level1, level2};
  Pose with = rest;
  IkResult r2 = solve(model, both, with, tight);
  REQUIRE(r1.status != IkStatus::InvalidInput);
  REQUIRE(r2.status != IkStatus::InvalidInput);
  CHECK(r1.residuals[0].position < 1e-9);
  CHECK(std::abs(r2.residuals[0].position - r1.residuals[0].position) < 1e-9);
  CHECK(r2.status == IkStatus::Degraded);  // level 1 reached, level 2 not
  // Level 2 did use the null space: the elbow is nearer its target than with level 1 alone.
  const double elbowAlone = (effectorPosition(*h, alone, elbow) - level2.targetPosition).norm();
  CHECK(r2.residuals[1].position < elbowAlone - 0.01);
  // Without priorities (one weighted level) the same two tasks do disturb the wrist.
  Pose mixed = rest;
  IkResult r3 = solve(model, both, mixed, {.method = Method::Dls, .positionTolerance = 1e-13});
  CHECK(r3.residuals[0].position > 1e-3);
}

TEST_CASE("invalid input is reported, not solved") {
  auto h = test::humanoidFromText(kArm, "arm.x3d");
  REQUIRE(h);
  const IkModel model = makeIkModel(*h);
  Pose pose = restPose(*h);
  Task bad = positionTask(*findEffector(*h, "l_radiocarpal"), Vec3(NAN, 0, 0));
  CHECK(solve(model, std::span(&bad, 1), pose).status == IkStatus::InvalidInput);
  Task orient = orientationTask(*findEffector(*h, "l_radiocarpal"), Quat::Identity());
  CHECK(solve(model, std::span(&orient, 1), pose, {.method = Method::Ccd}).status ==
        IkStatus::InvalidInput);
  Task far = positionTask(*findEffector(*h, "l_radiocarpal"), Vec3(0.1, 0, 0));
  far.effector.joint = 99;
  CHECK(solve(model, std::span(&far, 1), pose).status == IkStatus::InvalidInput);
  CHECK(parseMethod("moment") == Method::Moment);
  CHECK(parseMethod("jt") == Method::Transpose);
  CHECK(!parseMethod("newton"));
}

TEST_CASE("stiffness 1 freezes an axis and an orientation task turns the hand") {
  auto h = test::humanoidFromText(kArm, "arm.x3d");
  REQUIRE(h);
  const int shoulder = h->findJoint("l_shoulder"), elbow = h->findJoint("l_elbow");
  h->joints[shoulder].stiffness = {0, 0, 1};
  const IkModel model = makeIkModel(*h, {.joints = {shoulder, elbow}});
  Pose pose = restPose(*h);
  const Task task = positionTask(*findEffector(*h, "l_radiocarpal"), Vec3(0.3, 0.25, 0));
  solve(model, std::span(&task, 1), pose, {.method = Method::Dls});
  CHECK(pose.rotation[shoulder].angularDistance(Quat::Identity()) < 1e-12);
  // Only the elbow moves: the best it can do is point the forearm at the target.
  const Vec3 tip = effectorPosition(*h, pose, task.effector);
  const Vec3 toTarget = (task.targetPosition - Vec3(kL1, 0, 0)).normalized();
  CHECK((tip - Vec3(kL1, 0, 0)).normalized().dot(toTarget) == doctest::Approx(1).epsilon(1e-6));

  // The elbow frame's orientation: turn it 0.7 rad about Z (shoulder free again).
  h->joints[shoulder].stiffness = {};
  const IkModel free = makeIkModel(*h, {.joints = {shoulder, elbow}});
  Pose p2 = restPose(*h);
  const Quat goal(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  const Task turn = orientationTask(jointCentre(*h, elbow), goal);
  IkResult r = solve(free, std::span(&turn, 1), p2);
  CHECK(r.status == IkStatus::Reached);
  CHECK(effectorOrientation(*h, p2, turn.effector).angularDistance(goal) < 1e-3);
}

TEST_CASE("a spent time budget stops a solve that cannot succeed") {
  auto h = test::humanoidFromText(kArm, "arm.x3d");
  REQUIRE(h);
  const IkModel model =
      makeIkModel(*h, {.joints = {h->findJoint("l_shoulder"), h->findJoint("l_elbow")}});
  const Task far = positionTask(*findEffector(*h, "l_radiocarpal"), Vec3(0.3, 0.8, 0));
  const SolveOptions once{.method = Method::Lm};
  SolveOptions budgeted = once;
  budgeted.timeBudget = 0.02;
  budgeted.budgetInCpuTime = true;
  Pose a = restPose(*h), b = restPose(*h);
  const IkResult r1 = solve(model, std::span(&far, 1), a, once);
  timespec t0{}, t1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  const IkResult r2 = solve(model, std::span(&far, 1), b, budgeted);
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  const double spent =
      static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
  CHECK(r2.status == IkStatus::Unreachable);
  CHECK(r2.iterations > 3 * r1.iterations);  // it restarted, again and again
  CHECK(spent >= 0.02);
  CHECK(spent < 0.2);
  // The best attempt is kept: as close as the single attempt got.
  CHECK(r2.residuals[0].position <= r1.residuals[0].position + 1e-9);
}
