// ik/workspace.h against the analytic workspace of the planar two-link arm: the disk of radius
// L1 + L2 with only the shoulder dextrous when L1 = L2, the annulus |L1 − L2| ≤ r ≤ L1 + L2 with
// no dextrous point when L1 ≠ L2; and the dextrous refinement by IK on a spatial arm with a
// spherical wrist, whose dextrous region is a spherical shell known in closed form.
#include "ik/workspace.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "hanim/humanoid.h"
#include "tests/support/scene_builder.h"

using namespace hanim;
using namespace hanim::ik;
namespace tb = hanim::test;

namespace {

// The humanoid "arm": a humanoid_root at the origin holding the shoulder joint.
Humanoid armHumanoid(parser::NodePtr shoulder, std::size_t jointCount) {
  parser::NodePtr root = tb::node("HAnimJoint");
  tb::set(root, "name", tb::strs(tb::FieldType::SFString, {"humanoid_root"}));
  tb::set(root, "children", tb::kids(tb::FieldType::MFNode, {shoulder}));
  parser::NodePtr humanoid = tb::node("HAnimHumanoid");
  tb::set(humanoid, "name", tb::strs(tb::FieldType::SFString, {"arm"}));
  tb::set(humanoid, "skeleton", tb::kids(tb::FieldType::MFNode, {root}));
  parser::Scene scene;
  tb::add(scene, humanoid);
  Result<Humanoid> h = buildHumanoid(scene);
  REQUIRE(h.ok());
  REQUIRE(h.value.jointCount() == jointCount);
  return std::move(h.value);
}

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
  return armHumanoid(shoulder, 4);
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

// A spatial arm: shoulder at the origin, elbow at (L1, 0, 0), wrist at (L1 + L2, 0, 0), all
// three ball joints (no limits: every rotation), and a hand joint at (L1 + L2 + d, 0, 0) that
// does not move: the tip, d beyond the wrist centre along the hand.
Humanoid sphericalWristArm(double l1, double l2, double d) {
  auto joint = [](const std::string& name, Vec3 c) {
    parser::NodePtr j = tb::node("HAnimJoint");
    tb::set(j, "name", tb::strs(tb::FieldType::SFString, {name}));
    tb::set(j, "center", tb::nums(tb::FieldType::SFVec3f, {c.x(), c.y(), c.z()}));
    return j;
  };
  parser::NodePtr hand = joint("l_midcarpal_1", Vec3(l1 + l2 + d, 0, 0));
  parser::NodePtr wrist = joint("l_radiocarpal", Vec3(l1 + l2, 0, 0));
  tb::set(wrist, "children", tb::kids(tb::FieldType::MFNode, {hand}));
  parser::NodePtr elbow = joint("l_elbow", Vec3(l1, 0, 0));
  tb::set(elbow, "children", tb::kids(tb::FieldType::MFNode, {wrist}));
  parser::NodePtr shoulder = joint("l_shoulder", Vec3::Zero());
  tb::set(shoulder, "children", tb::kids(tb::FieldType::MFNode, {elbow}));
  return armHumanoid(shoulder, 5);
}

// The closed form. The wrist centre w reaches exactly the shell ri ≤ |w| ≤ ro (ri = |L1 − L2|,
// ro = L1 + L2: two ball joints) and, the wrist being a full ball joint, with any hand
// orientation R whatever w is. The tip is p = w + R·(d, 0, 0). So p is reachable with R iff
// |p − d·R·x̂| ∈ [ri, ro]; with every R (the direction R·x̂ anywhere on the sphere) iff
// |p| + d ≤ ro and ||p| − d| ≥ ri: for d < ri the shell ri + d ≤ |p| ≤ ro − d — the reachable
// shell of the wrist shrunk by d on both sides (d = 0: dextrous = reachable). The refinement
// accepts a tip within h of the voxel centre c, i.e. some p in the ball B(c, h); the distances
// |q + δ|, |δ| ≤ h, cover [|q| − h, |q| + h], so per target orientation R the test passes iff
// ri − h ≤ |c − d·R·x̂| ≤ ro + h. `margin` is the smallest slack of that over the targets
// (> 0: dextrous), and the shell for all orientations grows to [ri + d − h, ro − d + h].
double margin(const Vec3& c, const std::vector<Quat>& targets, double ri, double ro, double d,
              double h) {
  double m = std::numeric_limits<double>::infinity();
  for (const Quat& r : targets) {
    const double q = (c - d * (r * Vec3::UnitX())).norm();
    m = std::min({m, ro + h - q, q - (ri - h)});
  }
  return m;
}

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

TEST_CASE(
    "a spherical wrist d beyond a ball-jointed arm: dextrous by IK is the shell shrunk by d") {
  const double l1 = 0.3, l2 = 0.2, d = 0.05, voxel = 0.075;
  const double ri = l1 - l2, ro = l1 + l2;
  const Humanoid h = sphericalWristArm(l1, l2, d);
  const int shoulder = h.findJoint("l_shoulder"), wrist = h.findJoint("l_radiocarpal");
  const WorkspaceOptions options{
      .samples = 100000, .voxel = voxel, .orientationCells = 24, .refineDextrous = true};
  const WorkspaceResult w =
      sampleWorkspace(h, shoulder, wrist, jointCentre(h, h.findJoint("l_midcarpal_1")), options);
  REQUIRE(w.ok());
  CHECK(w.dimension == 3);
  CHECK(w.dofs == 9);
  REQUIRE(w.refined);
  CHECK(w.candidates == static_cast<int>(w.voxels.size()));
  const double tol = w.positionTolerance;
  CHECK(tol == doctest::Approx(voxel / 2));
  const std::vector<Quat> targets = spreadRotations(24);
  // Every voxel against the closed form for these 24 orientations, except those within 2 mm of
  // the boundary (where the IK's own tolerance, 1e-3 rad × d, and the slow convergence of a
  // stretched or folded arm decide).
  const double band = 2e-3;
  int predicted = 0, near = 0;
  for (const WorkspaceVoxel& v : w.voxels) {
    const double m = margin(v.centre - w.base, targets, ri, ro, d, tol);
    if (std::abs(m) < band) {
      ++near;
      continue;
    }
    CAPTURE(v.centre.transpose());
    CAPTURE(m);
    CHECK(v.dextrous == (m > 0));
    predicted += m > 0;
  }
  // Every lattice point predicted dextrous was sampled (so tested).
  int lattice = 0;
  const int n = static_cast<int>(std::ceil(ro / voxel)) + 1;
  for (int x = -n; x <= n; ++x)
    for (int y = -n; y <= n; ++y)
      for (int z = -n; z <= n; ++z)
        lattice += margin(voxel * Vec3(x, y, z), targets, ri, ro, d, tol) > band;
  CHECK(predicted == lattice);
  // The volume: the shell [ri + d − h, ro − d + h] for every orientation; 24 orientations miss
  // the worst direction by up to their covering angle, so a little more passes.
  const double shell = 4.0 / 3 * M_PI * (std::pow(ro - d + tol, 3) - std::pow(ri + d - tol, 3));
  const double exact = 4.0 / 3 * M_PI * (std::pow(ro - d, 3) - std::pow(ri + d, 3));
  MESSAGE("dextrous: " << w.dextrousVoxels << " of " << w.voxels.size() << " voxels, "
                       << w.dextrousMeasure << " m³ vs the shell " << shell << " m³ (h = " << tol
                       << "; h = 0: " << exact << " m³), " << near << " within 2 mm of the edge, "
                       << w.ikSolves << " IK solves in " << w.dextrousSeconds << " s");
  CHECK(w.dextrousMeasure > shell * 0.95);
  CHECK(w.dextrousMeasure < shell * 1.15);
  // Its radii: [ri + d − h, ro − d + h], widened by at most d for the orientations not tried.
  double rMin = 1e9, rMax = 0;
  for (const WorkspaceVoxel& v : w.voxels)
    if (v.dextrous) {
      rMin = std::min(rMin, (v.centre - w.base).norm());
      rMax = std::max(rMax, (v.centre - w.base).norm());
    }
  MESSAGE("dextrous radii " << rMin << " .. " << rMax);
  CHECK(rMin >= ri - tol);
  CHECK(rMax <= ro + tol);
}

TEST_CASE("a spherical wrist without offset: every reachable voxel is dextrous") {
  const double l1 = 0.3, l2 = 0.2, voxel = 0.1;
  const Humanoid h = sphericalWristArm(l1, l2, 0.1);
  const int shoulder = h.findJoint("l_shoulder"), wrist = h.findJoint("l_radiocarpal");
  // The tip is the wrist centre itself (d = 0): the orientation never moves it.
  const WorkspaceResult w = sampleWorkspace(
      h, shoulder, wrist, jointCentre(h, wrist),
      {.samples = 20000, .voxel = voxel, .orientationCells = 24, .refineDextrous = true});
  REQUIRE(w.ok());
  const double tol = w.positionTolerance;
  int inside = 0;
  for (const WorkspaceVoxel& v : w.voxels) {
    const double r = (v.centre - w.base).norm();
    if (r < l1 - l2 - tol + 2e-3 || r > l1 + l2 + tol - 2e-3) continue;  // the boundary
    ++inside;
    CAPTURE(v.centre.transpose());
    CHECK(v.dextrous);
  }
  MESSAGE("no offset: " << w.dextrousVoxels << " dextrous of " << w.voxels.size()
                        << " reached voxels, " << inside << " inside the shell");
  CHECK(inside > 400);
}

TEST_CASE("the refinement on the planar arms: the shoulder alone (equal links), none (unequal)") {
  for (double l2 : {0.3, 0.2}) {
    CAPTURE(l2);
    Arm arm(0.3, l2);
    long long lastSampling = 0, lastDextrous = 0;
    const WorkspaceResult w =
        sampleWorkspace(arm.h, arm.shoulder, arm.elbow, jointCentre(arm.h, arm.wrist),
                        {.samples = 40000, .voxel = 0.02, .refineDextrous = true}, nullptr,
                        [&](WorkspacePhase phase, long long done, long long total) {
                          if (phase == WorkspacePhase::Sampling) {
                            CHECK(total == 40000);
                            lastSampling = done;
                          } else {
                            CHECK(lastSampling == 40000);  // sampling first
                            lastDextrous = done;
                          }
                        });
    REQUIRE(w.ok());
    REQUIRE(w.refined);
    CHECK(w.dimension == 2);
    if (l2 == 0.3) {
      REQUIRE(w.dextrousVoxels == 1);
      for (const WorkspaceVoxel& v : w.voxels)
        if (v.dextrous) CHECK(v.centre.norm() < 1e-12);
    } else {
      CHECK(w.dextrousVoxels == 0);
    }
    CHECK(w.candidates == static_cast<int>(w.voxels.size()));
    CHECK(lastDextrous == w.candidates);
    MESSAGE("planar refinement: " << w.candidates << " squares, " << w.ikSolves << " solves, "
                                  << w.dextrousSeconds << " s");
  }
}

TEST_CASE("refineCandidates tests only the voxels nearest the base") {
  Arm arm(0.3, 0.3);
  const WorkspaceResult w =
      arm.sample({.samples = 20000, .voxel = 0.02, .refineDextrous = true, .refineCandidates = 9});
  REQUIRE(w.ok());
  CHECK(w.candidates == 9);
  double tested = 0, untested = 1e9;
  int count = 0;
  for (const WorkspaceVoxel& v : w.voxels) {
    if (v.ikReached >= 0) {
      ++count;
      tested = std::max(tested, v.centre.norm());
    } else {
      untested = std::min(untested, v.centre.norm());
      CHECK_FALSE(v.dextrous);
    }
  }
  CHECK(count == 9);
  CHECK(tested <= untested + 1e-12);
  CHECK(w.dextrousVoxels == 1);  // the shoulder's square is among them
}
