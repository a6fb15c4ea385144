// ik/dofs.h: DOFs and limits read from joints, names, chains, the Euler parameterisation.
#include "ik/dofs.h"

#include <doctest/doctest.h>

#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

TEST_CASE("axis limits: ranges, zero-range locks, empty and all-equal lists free") {
  Joint j;
  CHECK(axisLimit(j, 0).kind == AxisLimit::Free);  // empty lists
  j.llimit = {-1, 0, 0.2};
  j.ulimit = {1, 0, 0.1};  // reversed Z pair
  CHECK(axisLimit(j, 0).kind == AxisLimit::Limited);
  CHECK(axisLimit(j, 0).lower == -1);
  CHECK(axisLimit(j, 1).kind == AxisLimit::Locked);
  CHECK(axisLimit(j, 2).lower == 0.1);
  CHECK(axisLimit(j, 2).upper == 0.2);
  j.llimit = j.ulimit = {0, 0, 0};  // X3D 4 default: no constraint
  CHECK(axisLimit(j, 1).kind == AxisLimit::Free);
  CHECK(axisLimit(j, 1, false).kind == AxisLimit::Locked);
  j.llimit = {0.5};
  j.ulimit = {1.0};  // short lists: Y and Z unconstrained
  CHECK(axisLimit(j, 1).kind == AxisLimit::Free);
  j.stiffness = {0.25, 2, -1};
  CHECK(axisGain(j, 0) == 0.75);
  CHECK(axisGain(j, 1) == 0);  // clamped to 1
  CHECK(axisGain(j, 2) == 1);
}

TEST_CASE("the course skeleton's DOFs are the course's F, T, P letters") {
  auto h = test::modelHumanoid("course_skeleton.wrl");
  if (!h) return;
  const DofSet set = buildDofSet(*h);
  auto axes = [&](const char* name) {
    const int j = resolveJoint(*h, name);
    REQUIRE(j >= 0);
    const JointDofs& jd = set.joints[set.slotOfJoint[j]];
    std::string s;
    for (int k = 0; k < 3; ++k)
      if (jd.rotationDof[k] >= 0) s += "FTP"[k];
    return s;
  };
  CHECK(axes("EPAULE G.") == "FTP");
  CHECK(axes("COUDE D.") == "FT");
  CHECK(axes("POIGNET G.") == "FP");
  CHECK(axes("CLAVICULE D.") == "FP");
  CHECK(axes("GENOU G.") == "F");
  CHECK(axes("CUISSE G.") == "T");
  CHECK(axes("VERTEBRE 3") == "FTP");
  const int knee = resolveJoint(*h, "l_knee");
  const Dof& f = set.dofs[set.joints[set.slotOfJoint[knee]].rotationDof[0]];
  CHECK(f.lower == 0);
  CHECK(f.upper == doctest::Approx(2.618));
  CHECK(f.kind == DofKind::Euler);
  // The root is not in by default; with the options it brings 3 translations + 3 rotations.
  CHECK(set.slotOfJoint[0] == -1);
  const DofSet withRoot =
      buildDofSet(*h, {.joints = {}, .rootRotation = true, .rootTranslation = true});
  CHECK(withRoot.size() == set.size() + 6);
  CHECK(withRoot.dofs[0].kind == DofKind::Translation);
  CHECK(withRoot.dofs[3].kind == DofKind::Ball);  // HumanoidRoot has no limits
}

TEST_CASE("joints answer to every accepted spelling; chains run parents first") {
  auto h = test::modelHumanoid("course_skeleton.x3d");
  if (!h) return;
  const int wrist = resolveJoint(*h, "POIGNET_G.");
  REQUIRE(wrist >= 0);
  for (const char* n : {"l_radiocarpal", "l_wrist", "poignet g", "POIGNET G."})
    CHECK(resolveJoint(*h, n) == wrist);
  CHECK(resolveJoint(*h, "nonesuch") == -1);
  const std::vector<int> arm = chainJoints(*h, resolveJoint(*h, "l_sternoclavicular"), wrist);
  REQUIRE(arm.size() == 4);
  CHECK(arm[1] == resolveJoint(*h, "l_shoulder"));
  CHECK(arm[2] == resolveJoint(*h, "l_elbow"));
  CHECK(chainJoints(*h, wrist, resolveJoint(*h, "l_shoulder")).empty());
  const std::vector<int> end = subtreeEnds(*h);
  CHECK(end[0] == h->jointCount());
  CHECK(end[wrist] == wrist + 1);
}

TEST_CASE("Euler angles: L · Rx · Ry · Rz · L⁻¹ and back") {
  // Rx(π/2) turns +Y into +Z (right-hand rule).
  const Quat rx = eulerRotation(Quat::Identity(), Vec3(M_PI / 2, 0, 0));
  CHECK((rx * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-12));
  // With a limit frame turned 90° about Z, the frame's X axis is the world Y axis.
  const Quat l(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const Quat r = eulerRotation(l, Vec3(0.3, 0, 0));
  CHECK(r.isApprox(Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()))));
  const Vec3 a(0.4, -0.7, 2.5);
  CHECK(eulerAngles(l, eulerRotation(l, a)).isApprox(a, 1e-12));
}
