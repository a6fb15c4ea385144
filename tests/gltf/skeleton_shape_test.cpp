// Joint names from a skeleton's shape (gltf/skeleton_shape.h). The truth is the H-Anim 2019
// standard itself: skeletons built from its LOA 1 and LOA 2 joint tables (parents and default
// centres), turned to face other ways and listed in other orders, must get back the names the
// standard gives those joints; shapes that are not standing humanoids get none.
#include "gltf/skeleton_shape.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "hanim/standard_names.h"

using namespace hanim;
using namespace hanim::gltf;

namespace {

struct Skeleton {
  std::vector<std::string> truth;  // the standard name of each joint
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> rest;
};

// The standard's LOA-n skeleton, turned by `yaw` about +Y, listed in the order `order` gives.
Skeleton standardSkeleton(int loa, double yaw, unsigned shuffleSeed) {
  const std::vector<int> joints = jointsOfLoa(loa);
  std::vector<int> order(joints.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  if (shuffleSeed) std::shuffle(order.begin(), order.end(), std::mt19937(shuffleSeed));
  std::vector<int> slot(joints.size());  // table position -> listed position
  for (std::size_t i = 0; i < order.size(); ++i) slot[order[i]] = static_cast<int>(i);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Skeleton s;
  s.truth.resize(joints.size());
  s.parents.resize(joints.size());
  s.rest.resize(joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const StandardJoint& j = standardJoints()[joints[k]];
    const int i = slot[k];
    s.truth[i] = std::string(j.name);
    const int p = standardParent(joints[k], loa);
    const auto at = std::find(joints.begin(), joints.end(), p);
    s.parents[i] = p < 0 ? -1 : slot[at - joints.begin()];
    s.rest[i] = turn * Eigen::Vector3d(j.center[0], j.center[1], j.center[2]);
  }
  // The standard gives two LOA 2 hand joints no centre: they sit on their parent's.
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (!standardJoints()[joints[k]].hasCenter) s.rest[slot[k]] = s.rest[s.parents[slot[k]]];
  return s;
}

std::vector<BoneNameMatch> unnamed(std::size_t n) { return std::vector<BoneNameMatch>(n); }

// Every joint the shape names gets its true name; returns the names given.
std::vector<std::string> checkNames(const Skeleton& s) {
  std::vector<BoneNameMatch> m = unnamed(s.truth.size());
  const int named = nameSkeletonByShape(s.parents, s.rest, m);
  std::vector<std::string> given;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].source == BoneNameSource::None) continue;
    CHECK(m[i].source == BoneNameSource::Shape);
    CHECK_MESSAGE(m[i].standard == s.truth[i], "joint " << i);
    given.push_back(m[i].standard);
  }
  CHECK(named == static_cast<int>(given.size()));
  return given;
}

bool has(const std::vector<std::string>& v, const char* name) {
  return std::find(v.begin(), v.end(), name) != v.end();
}

}  // namespace

TEST_CASE(
    "the standard LOA 1 and LOA 2 skeletons get their own names back, whichever way they face") {
  for (int loa : {1, 2})
    for (double yaw : {0.0, std::numbers::pi / 2, std::numbers::pi, -2.0})
      for (unsigned seed : {0u, 7u}) {
        CAPTURE(loa);
        CAPTURE(yaw);
        CAPTURE(seed);
        const std::vector<std::string> given = checkNames(standardSkeleton(loa, yaw, seed));
        for (const char* n : {"humanoid_root", "sacroiliac", "l_hip", "r_hip", "l_knee", "r_knee",
                              "l_talocrural", "r_talocrural", "vl5", "skullbase", "l_shoulder",
                              "r_shoulder", "l_elbow", "r_elbow", "l_radiocarpal", "r_radiocarpal"})
          CHECK_MESSAGE(has(given, n), n);
        if (loa == 2) {
          CHECK(has(given, "l_sternoclavicular"));
          CHECK(has(given, "r_sternoclavicular"));
        }
      }
}

TEST_CASE("a skeleton of one-bone feet and arms ending in the wrist: toes and names by position") {
  // The Khronos CesiumMan layout, facing +X: pelvis with two legs (hip, knee, ankle, toe) and
  // a spine to a chest with two arms (shoulder, elbow, wrist) and a neck (neck, head).
  const std::vector<int> parents = {-1, 0, 1, 2, 3, 2, 5, 6, 2, 8, 9, 0, 11, 12, 13, 0, 15, 16, 17};
  const std::vector<Eigen::Vector3d> rest = {
      {0, 0.68, 0},        {0, 0.82, 0},     {0, 1.07, 0},        {0, 1.14, 0},
      {0, 1.19, 0},        {0, 1.07, -0.10}, {0, 0.96, -0.31},    {0.07, 0.88, -0.45},
      {0, 1.07, 0.09},     {0, 0.96, 0.30},  {0.07, 0.88, 0.44},  {0.02, 0.61, -0.07},
      {0.07, 0.35, -0.08}, {0, 0.09, -0.08}, {0.03, 0.02, -0.08}, {0.02, 0.61, 0.07},
      {0.07, 0.35, 0.07},  {0, 0.09, 0.07},  {0.03, 0.02, 0.07}};
  std::vector<BoneNameMatch> m = unnamed(parents.size());
  CHECK(nameSkeletonByShape(parents, rest, m) == 19);
  // Facing +X with +Y up, the figure's left is up × forward = −Z.
  const char* const expected[] = {"humanoid_root",
                                  "vl5",
                                  "vt1",
                                  "vc4",
                                  "skullbase",
                                  "l_shoulder",
                                  "l_elbow",
                                  "l_radiocarpal",
                                  "r_shoulder",
                                  "r_elbow",
                                  "r_radiocarpal",
                                  "l_hip",
                                  "l_knee",
                                  "l_talocrural",
                                  "l_metatarsophalangeal_2",
                                  "r_hip",
                                  "r_knee",
                                  "r_talocrural",
                                  "r_metatarsophalangeal_2"};
  for (std::size_t i = 0; i < parents.size(); ++i) CHECK(m[i].standard == expected[i]);
}

TEST_CASE("names already given are kept and not given twice") {
  Skeleton s = standardSkeleton(1, 0, 0);
  std::vector<BoneNameMatch> m = unnamed(s.truth.size());
  const int lHip =
      static_cast<int>(std::find(s.truth.begin(), s.truth.end(), "l_hip") - s.truth.begin());
  const int root = 0;
  m[root] = {"l_hip", BoneNameSource::User, "x"};  // a user's (odd) choice wins
  nameSkeletonByShape(s.parents, s.rest, m);
  CHECK(m[root].standard == "l_hip");
  CHECK(m[root].source == BoneNameSource::User);
  CHECK(m[lHip].source == BoneNameSource::None);  // the name is taken
}

TEST_CASE("shapes that are not a standing humanoid get no names") {
  // A quadruped: the body is horizontal, four legs hang from two joints.
  const std::vector<int> quadParents = {-1, 0, 1, 2, 1, 5, 0, 7, 8, 0, 10, 11, 0, 13};
  const std::vector<Eigen::Vector3d> quad = {
      {0, 0.6, 0},       {0, 0.6, 0.4},    {0.1, 0.3, 0.4},  {0.1, 0, 0.4},  {-0.1, 0.3, 0.4},
      {-0.1, 0, 0.4},    {0.1, 0.3, -0.4}, {0.1, 0.3, -0.4}, {0.1, 0, -0.4}, {-0.1, 0.3, -0.4},
      {-0.1, 0.3, -0.4}, {-0.1, 0, -0.4},  {0, 0.7, 0.6},    {0, 0.8, 0.7}};
  std::vector<BoneNameMatch> m = unnamed(quad.size());
  CHECK(nameSkeletonByShape(quadParents, quad, m) == 0);
  // Two bones (the Khronos SimpleSkin), and a chain with cycles or bad parents.
  std::vector<BoneNameMatch> two = unnamed(2);
  CHECK(nameSkeletonByShape({-1, 0}, {{0, 0, 0}, {0, 1, 0}}, two) == 0);
  std::vector<BoneNameMatch> cyc = unnamed(3);
  CHECK(nameSkeletonByShape({1, 2, 0}, {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}}, cyc) == 0);
  CHECK(nameSkeletonByShape({-1, 5, 0}, {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}}, cyc) == 0);
  // A standing humanoid whose arms are folded into its chest (zero-length bones).
  Skeleton s = standardSkeleton(1, 0, 0);
  const auto vl5 = std::find(s.truth.begin(), s.truth.end(), "vl5") - s.truth.begin();
  for (std::size_t i = 0; i < s.truth.size(); ++i)
    for (const char* arm : {"shoulder", "elbow", "radiocarpal"})
      if (s.truth[i].find(arm) != std::string::npos) s.rest[i] = s.rest[vl5];
  std::vector<BoneNameMatch> armless = unnamed(s.truth.size());
  CHECK(nameSkeletonByShape(s.parents, s.rest, armless) == 0);
}
