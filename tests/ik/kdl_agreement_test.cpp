// Our kinematics against Orocos KDL's on the benchmark's chains (bench/kdl_humanoid.h builds
// the KDL twin of an IK model): forward kinematics, the analytic Jacobian columns, and a
// solution of ours checked by KDL's forward kinematics. So bench/ik_vs_kdl compares two
// solvers of one problem. Compiled only when KDL is installed (HANIM_HAVE_KDL).
#ifdef HANIM_HAVE_KDL

#include <doctest/doctest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <random>

#include "bench/kdl_humanoid.h"
#include "ik/detail/kinematics.h"
#include "ik/solve.h"
#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

namespace {

struct Setup {
  std::optional<Humanoid> h;
  IkModel model;
  std::vector<Effector> effectors;
};

// The benchmark's 7-DOF arm: CLAVICULE G. (F P), EPAULE G. (F T P), COUDE G. (F T); the
// POIGNET G. frame as effector.
bool courseArm(Setup& s) {
  s.h = test::modelHumanoid("course_skeleton.x3d");
  if (!s.h) return false;
  const Humanoid& h = *s.h;
  s.model = makeIkModel(h, {.joints = {resolveJoint(h, "l_sternoclavicular"),
                                       resolveJoint(h, "l_shoulder"), resolveJoint(h, "l_elbow")}});
  s.effectors = {jointCentre(h, resolveJoint(h, "l_radiocarpal"))};
  return true;
}

// The benchmark's LOA 2 whole body: root translation and rotation (ball), every joint from the
// root to the wrists and ankles (ball joints: no limits in the file).
bool loa2Body(Setup& s) {
  s.h = test::modelHumanoid("loa2_humanoid.x3d");
  if (!s.h) return false;
  const Humanoid& h = *s.h;
  const int root = resolveJoint(h, "humanoid_root");
  std::vector<int> joints;
  for (const char* end : {"l_radiocarpal", "r_radiocarpal", "l_talocrural", "r_talocrural"}) {
    for (int c : chainJoints(h, root, resolveJoint(h, end)))
      if (c != root && std::find(joints.begin(), joints.end(), c) == joints.end())
        joints.push_back(c);
    s.effectors.push_back(jointCentre(h, resolveJoint(h, end)));
  }
  s.model = makeIkModel(h, {.joints = joints, .rootRotation = true, .rootTranslation = true});
  return true;
}

KDL::JntArray randomQ(const IkModel& m, std::mt19937& rng) {
  KDL::JntArray q(m.dofs.size());
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int d = 0; d < m.dofs.size(); ++d) {
    const Dof& dof = m.dofs.dofs[d];
    if (dof.kind == DofKind::Translation)
      q(d) = 0.1 * unit(rng);
    else if (!std::isfinite(dof.lower))
      q(d) = unit(rng);
    else
      q(d) = std::uniform_real_distribution<double>(dof.lower, dof.upper)(rng);
  }
  return q;
}

Vec3 vec(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

TEST_CASE("KDL and our forward kinematics agree on the benchmark chains") {
  for (auto make : {courseArm, loa2Body}) {
    Setup s;
    if (!make(s)) continue;
    const bench::KdlHumanoid k = bench::buildKdlHumanoid(s.model, s.effectors);
    CHECK(static_cast<int>(k.tree.getNrOfJoints()) == s.model.dofs.size());
    KDL::TreeFkSolverPos_recursive fk(k.tree);
    std::mt19937 rng(7);
    double worstP = 0, worstA = 0, moved = 0;
    for (int i = 0; i < 50; ++i) {
      const KDL::JntArray q = randomQ(s.model, rng);
      const Pose pose = bench::poseFromQ(s.model, k, q);
      for (std::size_t e = 0; e < s.effectors.size(); ++e) {
        KDL::Frame f;
        REQUIRE(fk.JntToCart(q, f, k.endpoints[e]) >= 0);
        double dp, da;
        bench::frameError(f, bench::effectorFrame(*s.h, pose, s.effectors[e]), dp, da);
        worstP = std::max(worstP, dp);
        worstA = std::max(worstA, da);
        // The poses do move the effectors (the comparison is not of two rest poses).
        moved =
            std::max(moved, (vec(f.p) - effectorPosition(*s.h, k.zeroPose, s.effectors[e])).norm());
      }
    }
    CHECK(worstP < 1e-12);
    CHECK(worstA < 1e-12);
    CHECK(moved > 0.1);
  }
}

TEST_CASE("our analytic Jacobian columns are KDL's on the course arm") {
  Setup s;
  if (!courseArm(s)) return;
  const bench::KdlHumanoid k = bench::buildKdlHumanoid(s.model, s.effectors);
  const KDL::Chain chain = bench::kdlChain(k, 0);
  REQUIRE(chain.getNrOfJoints() == 7);
  KDL::ChainJntToJacSolver jacSolver(chain);
  const Task task = frameTask(s.effectors[0], Vec3::Zero(), Quat::Identity());
  IkData data = makeIkData(s.model);
  data.effPosition.resize(1);
  data.effOrientation.resize(1);
  data.taskRow = {0};
  data.jacobian.resize(6, 7);
  data.error.resize(6);
  std::mt19937 rng(11);
  for (int i = 0; i < 20; ++i) {
    const KDL::JntArray q = randomQ(s.model, rng);
    REQUIRE(setPose(s.model, bench::poseFromQ(s.model, k, q), data));
    for (int d = 0; d < 7; ++d) REQUIRE(data.q[d] == doctest::Approx(q(d)).epsilon(1e-12));
    detail::updateKinematics(s.model, std::span(&task, 1), data);
    detail::buildSystem(s.model, std::span(&task, 1), data, {});
    KDL::Jacobian j(7);
    REQUIRE(jacSolver.JntToJac(q, j) >= 0);
    // KDL: rows vx vy vz ωx ωy ωz at the tip; ours: position rows then rotation rows.
    CHECK((data.jacobian - j.data).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("KDL's forward kinematics confirms our Levenberg-Marquardt solutions") {
  Setup s;
  if (!courseArm(s)) return;
  const bench::KdlHumanoid k = bench::buildKdlHumanoid(s.model, s.effectors);
  const KDL::Chain chain = bench::kdlChain(k, 0);
  KDL::ChainFkSolverPos_recursive fk(chain);
  IkData data = makeIkData(s.model);
  std::mt19937 rng(3);
  int reached = 0;
  for (int i = 0; i < 50; ++i) {
    KDL::Frame goal;
    REQUIRE(fk.JntToCart(randomQ(s.model, rng), goal) >= 0);
    double x, y, z, w;
    goal.M.GetQuaternion(x, y, z, w);
    const Task task = frameTask(s.effectors[0], vec(goal.p), Quat(w, x, y, z));
    setPose(s.model, k.zeroPose, data);
    const IkResult r = solve(s.model, std::span(&task, 1), data,
                             {.method = Method::Lm,
                              .positionTolerance = 1e-6,
                              .orientationTolerance = 1e-6,
                              .restarts = 50});
    if (r.status != IkStatus::Reached) continue;
    ++reached;
    KDL::JntArray q(7);
    for (int d = 0; d < 7; ++d) {
      q(d) = data.q[d];
      CHECK(q(d) >= k.lower(d));
      CHECK(q(d) <= k.upper(d));
    }
    KDL::Frame f;
    REQUIRE(fk.JntToCart(q, f) >= 0);
    double dp, da;
    bench::frameError(f, goal, dp, da);
    CHECK(dp < 1e-6);
    CHECK(da < 1e-6);
  }
  CHECK(reached >= 49);
}

#endif  // HANIM_HAVE_KDL
