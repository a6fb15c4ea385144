// Prioritized IK with both feet fixed on level 1 and a body point on level 2 (the viewer's
// feet-fixed drag, motion editing's plants): targets that are reachable by construction (the
// FK of a random pose whose feet were put back where they stand) are reached within the
// viewer's 60 iterations per move, the feet held; a pelvis drag goes down in 1 cm moves.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "ik/solve.h"
#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

namespace {

struct Body {
  const char *file, *root, *leftAnkle, *rightAnkle, *hand;
};
const Body kLoa2{"loa2_humanoid.x3d", "humanoid_root", "l_talocrural", "r_talocrural",
                 "r_radiocarpal"};
const Body kCourse{"course_skeleton.wrl", "HumanoidRoot", "CHEVILLE G.", "CHEVILLE D.",
                   "POIGNET D."};

// Every DOF of the model moved at random: limited axes uniform in their range cut to ±spread,
// ball joints turned by up to spread·√3 rad; the root lowered by 0.1 m ± 5 cm.
Pose randomPose(const Humanoid& h, const IkModel& model, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> unit(-1, 1);
  Pose pose = restPose(h);
  for (const JointDofs& jd : model.dofs.joints) {
    if (jd.rotationCount == 0) continue;
    const Quat& l = jd.limitOrientation;
    if (jd.rotation == DofKind::Ball) {
      const Vec3 v = spread * Vec3(unit(rng), unit(rng), unit(rng));
      pose.rotation[jd.joint] =
          l * Quat(Eigen::AngleAxisd(v.norm(), v.normalized())) * l.conjugate();
      continue;
    }
    Vec3 a = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const int d = jd.rotationDof[k];
      if (d < 0) continue;
      const Dof& dof = model.dofs.dofs[d];
      const double lo = std::max(dof.lower, -spread), hi = std::min(dof.upper, spread);
      a[k] = lo + (hi - lo) * (unit(rng) + 1) / 2;
    }
    pose.rotation[jd.joint] = eulerRotation(l, a);
  }
  pose.translation[0] += Vec3(0.05 * unit(rng), 0.05 * unit(rng) - 0.1, 0.05 * unit(rng));
  return pose;
}

// Both ankles' frames (6D) where they are at rest, on level 1.
std::vector<Task> feetTasks(const Humanoid& h, const Body& b) {
  const Pose rest = restPose(h);
  std::vector<Task> feet;
  for (const char* n : {b.leftAnkle, b.rightAnkle}) {
    const Effector e = *findEffector(h, n);
    feet.push_back(frameTask(e, effectorPosition(h, rest, e), effectorOrientation(h, rest, e), 1));
  }
  return feet;
}

void reachWithFeetFixed(const Body& b, const char* effectorName) {
  auto h = test::modelHumanoid(b.file);
  if (!h) return;
  CAPTURE(b.file);
  CAPTURE(effectorName);
  const IkModel model =
      makeIkModel(*h, {.joints = {}, .rootRotation = true, .rootTranslation = true});
  const std::vector<Task> feet = feetTasks(*h, b);
  const Effector effector = *findEffector(*h, effectorName);
  const SolveOptions options{.method = Method::Prioritized, .maxIterations = 60};
  std::mt19937 rng(5);
  int made = 0, reached = 0;
  long iterations = 0;
  for (int i = 0; i < 20; ++i) {
    // The goal: a random pose with its feet put back (one level, Levenberg–Marquardt).
    Pose goal = randomPose(*h, model, rng, 0.4);
    const IkResult g = solve(model, feet, goal,
                             {.method = Method::Lm,
                              .positionTolerance = 1e-7,
                              .orientationTolerance = 1e-7,
                              .restarts = 5});
    if (g.status != IkStatus::Reached) continue;
    ++made;
    std::vector<Task> tasks = feet;
    tasks.push_back(positionTask(effector, effectorPosition(*h, goal, effector), 2));
    Pose pose = restPose(*h);
    const IkResult r = solve(model, tasks, pose, options);
    iterations += r.iterations;
    reached += r.status == IkStatus::Reached;
    // Checked with forward kinematics, not the solver's residuals.
    CHECK((effectorPosition(*h, pose, effector) - tasks.back().targetPosition).norm() <= 1e-4);
    for (int f = 0; f < 2; ++f) {
      const Effector& e = feet[f].effector;
      CHECK((effectorPosition(*h, pose, e) - feet[f].targetPosition).norm() <= 1e-4);
      CHECK(effectorOrientation(*h, pose, e).angularDistance(feet[f].targetOrientation) <= 1e-3);
    }
    CHECK(test::worstLimitViolation(*h, pose) <= 1e-9);
  }
  MESSAGE(std::string(b.file) << " " << std::string(effectorName) << ": " << reached << "/" << made
                              << " reached, mean iterations " << double(iterations) / made);
  REQUIRE(made >= 15);
  CHECK(reached == made);
  // Before the restoration of held levels and the error-scaled damping (ik/solve.cpp,
  // ik/damped_least_squares.cpp) 9, 16, 2 and 4 of these 20 were reached in 60 iterations
  // (LOA 2 pelvis, hand; course pelvis, hand), 31–58 iterations on average.
  CHECK(double(iterations) / made < 15);
}

}  // namespace

TEST_CASE("feet fixed on level 1: pelvis targets on level 2 are reached on LOA 2") {
  reachWithFeetFixed(kLoa2, kLoa2.root);
}
TEST_CASE("feet fixed on level 1: hand targets on level 2 are reached on LOA 2") {
  reachWithFeetFixed(kLoa2, kLoa2.hand);
}
TEST_CASE("feet fixed on level 1: pelvis targets on level 2 are reached on the course skeleton") {
  reachWithFeetFixed(kCourse, kCourse.root);
}
TEST_CASE("feet fixed on level 1: hand targets on level 2 are reached on the course skeleton") {
  reachWithFeetFixed(kCourse, kCourse.hand);
}

TEST_CASE("a two-level pelvis drag goes 10 cm down in 1 cm moves with the ankles held") {
  for (const Body& b : {kLoa2, kCourse}) {
    auto h = test::modelHumanoid(b.file);
    if (!h) continue;
    CAPTURE(b.file);
    // As viewer/drag_ik.cpp: ankle centres fixed on level 1, the pelvis on level 2, the
    // whole body and the root moving, 60 iterations per mouse move.
    const IkModel model =
        makeIkModel(*h, {.joints = {}, .rootRotation = true, .rootTranslation = true});
    const Pose rest = restPose(*h);
    const Effector pelvis = *findEffector(*h, b.root);
    std::vector<Task> tasks;
    for (const char* n : {b.leftAnkle, b.rightAnkle})
      tasks.push_back(fixedPointTask(*h, rest, *findEffector(*h, n), 1));
    tasks.push_back(positionTask(pelvis, Vec3::Zero(), 2));
    IkData data = makeIkData(model);
    setPose(model, rest, data);
    const Vec3 start = effectorPosition(*h, rest, pelvis);
    for (int step = 1; step <= 10; ++step) {
      CAPTURE(step);
      tasks.back().targetPosition = start - Vec3(0, 0.01 * step, 0);
      const IkResult r =
          solve(model, tasks, data, {.method = Method::Prioritized, .maxIterations = 60});
      CHECK(r.status == IkStatus::Reached);
    }
    CHECK((effectorPosition(*h, data.pose, pelvis) - (start - Vec3(0, 0.1, 0))).norm() <= 1e-4);
    for (int f = 0; f < 2; ++f)
      CHECK((effectorPosition(*h, data.pose, tasks[f].effector) - tasks[f].targetPosition).norm() <=
            1e-4);
    CHECK(test::worstLimitViolation(*h, data.pose) <= 1e-9);
  }
}
