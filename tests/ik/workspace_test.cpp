// ik/workspace.h against the analytic workspace of the planar two-link arm: the disk of radius
// L1 + L2 with only the shoulder dextrous when L1 = L2, the annulus |L1 − L2| ≤ r ≤ L1 + L2 with
// no dextrous point when L1 ≠ L2.
#include "ik/workspace.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "hanim/humanoid.h"
#include "tests/support/scene_builder.h"

using namespace hanim;
using namespace hanim::ik;
namespace tb = hanim::test;

namespace {

// A humanoid whose left arm lies along +X in the XY plane: shoulder at the origin, elbow at
// (L1, 0, 0), wrist at (L1 + L2, 0, 0); shoulder and elbow turn about Z through the full circle
// (X and Y locked by zero ranges), the wrist has no DOF in the chain.
Humanoid planarArm(double l1, double l2) {
  auto joint = [](const std::string& name, Vec3 c, bool limited) {
    parser::NodePtr j = tb::node("HAnimJoint");
    tb::set(j, "name", tb::strs(tb::FieldType::SFString, {name}));
    tb::set(j, "center", tb::nums(tb::FieldType::SFVec3f, {c.x(), c.y(), c.z()}));
    if (limited) {
      tb::set(j, "llimit", tb::nums(tb::FieldType::MFFloat, {0, 0, -M_PI}));
      tb::set(j, "ulimit", tb::nums(tb::FieldType::MFFloat, {0, 0, M_PI}));
    }
    return j;
  };
  parser::NodePtr wrist = joint("l_radiocarpal", Vec3(l1 + l2, 0, 0), false);
  parser::NodePtr elbow = joint("l_elbow", Vec3(l1, 0, 0), true);
  tb::set(elbow, "children", tb::kids(tb::FieldType::MFNode, {wrist}));
  parser::NodePtr shoulder = joint("l_shoulder", Vec3::Zero(), true);
  tb::set(shoulder, "children", tb::kids(tb::FieldType::MFNode, {elbow}));
  parser::NodePtr root = joint("humanoid_root", Vec3::Zero(), false);
  tb::set(root, "children", tb::kids(tb::FieldType::MFNode, {shoulder}));
  parser::NodePtr humanoid = tb::node("HAnimHumanoid");
  tb::set(humanoid, "name", tb::strs(tb::FieldType::SFString, {"arm"}));
  tb::set(humanoid, "skeleton", tb::kids(tb::FieldType::MFNode, {root}));
  parser::Scene scene;
  tb::add(scene, humanoid);
  Result<Humanoid> h = buildHumanoid(scene);
  REQUIRE(h.ok());
  REQUIRE(h.value.jointCount() == 4);
  return std::move(h.value);
}

struct Arm {
  Humanoid h;
  int shoulder, elbow, wrist;
  explicit Arm(double l1, double l2) : h(planarArm(l1, l2)) {
    shoulder = h.findJoint("l_shoulder");
    elbow = h.findJoint("l_elbow");
    wrist = h.findJoint("l_radiocarpal");
  }
  WorkspaceResult sample(const WorkspaceOptions& o) const {
    return sampleWorkspace(h, shoulder, elbow, jointCentre(h, wrist), o);
  }
};

}  // namespace

TEST_CASE("equal links: the disk of radius 2L, only the shoulder dextrous") {
  const double l = 0.3, voxel = 0.005;
  Arm arm(l, l);
  const WorkspaceResult w = arm.sample({.samples = 0, .gridPerDof = 1001, .voxel = voxel});
  REQUIRE(w.ok());
  CHECK(w.dofs == 2);
  CHECK(w.dimension == 2);
  CHECK(std::abs(std::abs(w.planeNormal.z()) - 1) < 1e-12);
  CHECK(w.sampleCount == 1001 * 1001);
  const double r = 2 * l, disk = M_PI * r * r;
  // Occupied squares overestimate by at most the boundary squares (perimeter × voxel).
  MESSAGE("disk: " << w.measure << " m² sampled vs πr² = " << disk);
  CHECK(w.measure > disk * 0.99);
  CHECK(w.measure < disk + 2 * M_PI * r * voxel);
  CHECK(w.maxDistance == doctest::Approx(r).epsilon(1e-9));
  CHECK(w.minDistance < 1e-9);  // θ2 = π folds the wrist onto the shoulder
  CHECK(w.boxMin.x() == doctest::Approx(-r).epsilon(1e-6));
  CHECK(w.boxMax.y() == doctest::Approx(r).epsilon(1e-6));
  CHECK(std::abs(w.boxMax.z()) < 1e-12);
  // Every sample lies in the disk, in the plane z = 0.
  for (const Vec3& p : w.points) {
    REQUIRE(p.norm() <= r + 1e-9);
    REQUIRE(std::abs(p.z()) < 1e-12);
  }
  REQUIRE(w.dextrousVoxels == 1);
  for (const WorkspaceVoxel& v : w.voxels)
    if (v.dextrous) CHECK(v.centre.norm() < 1e-12);  // the shoulder's square
  CHECK(w.dextrousMeasure == doctest::Approx(voxel * voxel));

  // Random sampling gives the same region (with a coarser grid of squares it is well covered).
  const WorkspaceResult rnd = arm.sample({.samples = 400000, .voxel = 0.01});
  CHECK(rnd.measure > disk * 0.98);
  CHECK(rnd.measure < disk + 2 * M_PI * r * 0.01);
  CHECK(rnd.maxDistance > r - 1e-4);
  CHECK(rnd.maxDistance <= r + 1e-9);
  CHECK(rnd.dextrousVoxels == 1);
}

TEST_CASE("unequal links: the annulus |L1 − L2| ≤ r ≤ L1 + L2, no dextrous point") {
  const double l1 = 0.3, l2 = 0.2, voxel = 0.005;
  Arm arm(l1, l2);
  const WorkspaceResult w = arm.sample({.samples = 0, .gridPerDof = 1001, .voxel = voxel});
  REQUIRE(w.ok());
  const double ro = l1 + l2, ri = l1 - l2;
  const double annulus = M_PI * (ro * ro - ri * ri);
  MESSAGE("annulus: " << w.measure << " m² sampled vs " << annulus);
  CHECK(w.measure > annulus * 0.99);
  CHECK(w.measure < annulus + 2 * M_PI * (ro + ri) * voxel);
  CHECK(w.maxDistance == doctest::Approx(ro).epsilon(1e-9));
  CHECK(w.minDistance == doctest::Approx(ri).epsilon(1e-9));
  for (const Vec3& p : w.points) {
    REQUIRE(p.norm() <= ro + 1e-9);
    REQUIRE(p.norm() >= ri - 1e-9);
  }
  // The hole: no square whose every point is nearer the shoulder than L1 − L2.
  for (const WorkspaceVoxel& v : w.voxels) REQUIRE(v.centre.norm() + voxel * M_SQRT1_2 >= ri);
  CHECK(w.dextrousVoxels == 0);
  CHECK(w.dextrousMeasure == 0);
}

TEST_CASE("a one-DOF chain sweeps the circle of its link") {
  // The shoulder alone moving the elbow: a ring of squares of about 2πr × voxel.
  Arm arm(0.3, 0.3);
  const WorkspaceResult w =
      sampleWorkspace(arm.h, arm.shoulder, arm.shoulder, jointCentre(arm.h, arm.elbow),
                      {.samples = 0, .gridPerDof = 20000, .voxel = 0.005});
  REQUIRE(w.ok());
  CHECK(w.dofs == 1);
  CHECK(w.dimension == 2);
  CHECK(w.maxDistance == doctest::Approx(0.3));
  CHECK(w.minDistance == doctest::Approx(0.3));
  CHECK(w.measure == doctest::Approx(2 * M_PI * 0.3 * 0.005).epsilon(0.5));
  CHECK(w.dextrousVoxels == 0);
}

TEST_CASE("bad chains are refused") {
  Arm arm(0.3, 0.3);
  CHECK(!sampleWorkspace(arm.h, arm.elbow, arm.shoulder).ok());  // not below
  CHECK(!sampleWorkspace(arm.h, -1, arm.elbow).ok());
  // A tip that does not move with the chain's last joint.
  CHECK(!sampleWorkspace(arm.h, arm.elbow, arm.elbow, jointCentre(arm.h, arm.shoulder)).ok());
}

TEST_CASE("spreadRotations covers SO(3) evenly") {
  const std::vector<Quat> cells = spreadRotations(72);
  REQUIRE(cells.size() == 72);
  // Uniform random rotations fall into every cell, none with more than 3× its share.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<int> count(72, 0);
  const int n = 72000;
  for (int i = 0; i < n; ++i) {
    const Quat q = Quat(g(rng), g(rng), g(rng), g(rng)).normalized();  // uniform on S³
    int best = 0;
    for (int c = 1; c < 72; ++c)
      if (std::abs(cells[c].dot(q)) > std::abs(cells[best].dot(q))) best = c;
    ++count[best];
  }
  for (int c : count) {
    CHECK(c > 0);
    CHECK(c < 3 * n / 72);
  }
}
