// ik/solve.h: every solver on closed-form cases (the planar two-link arm), random reachable
// targets made by forward kinematics of random in-limit poses, priorities and limits.
#include "ik/solve.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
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

const Method kMethods[] = {Method::Moment, Method::Ccd, Method::Transpose, Method::Dls,
                           Method::Prioritized};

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
      const double expect1 =
          std::atan2(target.y(), target.x()) -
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
