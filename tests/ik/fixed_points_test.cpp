// ik/fixed_points.h: seating the course skeleton with its feet as fixed points.
#include "ik/fixed_points.h"

#include <doctest/doctest.h>

#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

TEST_CASE("seating the course skeleton keeps the feet, reaches the seat, puts hands on knees") {
  auto h = test::modelHumanoid("course_skeleton.wrl");
  if (!h) return;
  Pose pose = restPose(*h);
  const Pose start = pose;
  const SeatOptions options{.seatHeight = 0.5};
  const SeatResult r = seatHumanoid(*h, pose, options);
  CHECK(r.ok());
  MESSAGE("seat: stage 1 " << statusName(r.lower.status) << " in " << r.lower.iterations
                           << " iterations, stage 2 " << statusName(r.hands.status) << " in "
                           << r.hands.iterations);
  // The feet (CHEVILLE = ankle, TALON = heel) did not move.
  for (const char* foot : {"CHEVILLE G.", "CHEVILLE D.", "TALON G.", "TALON D."}) {
    CAPTURE(foot);
    const Effector e = *findEffector(*h, foot);
    CHECK((effectorPosition(*h, pose, e) - effectorPosition(*h, start, e)).norm() < 1e-3);
  }
  // The root is on the seat, and it did go down (from 0.824).
  const Effector root = *findEffector(*h, "HumanoidRoot");
  CHECK(effectorPosition(*h, pose, root).y() == doctest::Approx(0.5).epsilon(2e-3));
  // Hands (POIGNET) within 2 cm of their targets just above the knees (GENOU).
  for (const auto& [hand, knee] :
       {std::pair{"POIGNET G.", "GENOU G."}, {"POIGNET D.", "GENOU D."}}) {
    CAPTURE(hand);
    const Vec3 k = effectorPosition(*h, pose, *findEffector(*h, knee));
    const Vec3 w = effectorPosition(*h, pose, *findEffector(*h, hand));
    CHECK((w - (k + Vec3(0, options.handAboveKnee, 0))).norm() < 0.02);
  }
  // The knees bent (a real sitting pose, not a crouch of the spine alone), within limits.
  CHECK(test::worstLimitViolation(*h, pose) <= 1e-9);
  CHECK(pose.rotation[resolveJoint(*h, "GENOU G.")].angularDistance(Quat::Identity()) > 0.5);
}

TEST_CASE("fixed-point tasks hold the named points and report unknown names") {
  auto h = test::modelHumanoid("course_skeleton.wrl");
  if (!h) return;
  std::vector<std::string> missing;
  const Pose pose = restPose(*h);
  const auto tasks = fixedPointTasks(*h, pose, {"l_ankle", "nonesuch", "CHEVILLE_D."}, 1, &missing);
  REQUIRE(tasks.size() == 2);
  CHECK(missing == std::vector<std::string>{"nonesuch"});
  CHECK(tasks[0].targetPosition.isApprox(h->centers[resolveJoint(*h, "CHEVILLE G.")]));
}
