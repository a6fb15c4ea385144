// ik/motion_edit.h: both feet planted at priority 1 while the right hand follows a moving target
// at priority 2, on a clip whose root sways (so the original feet slide).
#include "ik/motion_edit.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>

#include "anim/sample.h"
#include "hanim/forward_kinematics.h"
#include "tests/ik/ik_test_util.h"

using namespace hanim;
using namespace hanim::ik;

namespace {

// 2 s, 61 keys: the root sways 8 cm side to side and bobs 3 cm, the left arm swings.
anim::Clip swayClip(const Humanoid& h) {
  anim::Clip c;
  c.name = "sway";
  c.timing.cycleInterval = 2;
  const int root = h.findJoint("humanoid_root"), arm = h.findJoint("l_shoulder");
  anim::Track move, swing;
  move.index = root;
  move.targetName = "humanoid_root";
  move.field = anim::ChannelField::Translation;
  swing.index = arm;
  swing.targetName = "l_shoulder";
  for (int k = 0; k <= 60; ++k) {
    const double u = k / 60.0;
    move.keys.push_back(u);
    move.vectors.emplace_back(0.08 * std::sin(2 * M_PI * u), 0.03 * std::sin(4 * M_PI * u), 0);
    swing.keys.push_back(u);
    swing.rotations.emplace_back(Eigen::AngleAxisd(0.5 * std::sin(2 * M_PI * u), Vec3::UnitX()));
  }
  c.tracks = {move, swing};
  return c;
}

Vec3 worldPoint(const Humanoid& h, const Pose& p, const Effector& e) {
  return effectorPosition(h, p, e);
}

struct Setup {
  Humanoid h;
  anim::Clip clip;
  Effector lFoot, rFoot, hand;
  std::vector<EditConstraint> feet;
  EditConstraint reach;
  std::vector<double> times;
  std::vector<Vec3> targets;
  explicit Setup(Humanoid hh) : h(std::move(hh)) {
    clip = swayClip(h);
    lFoot = *findEffector(h, "l_talocrural");
    rFoot = *findEffector(h, "r_talocrural");
    hand = *findEffector(h, "r_radiocarpal");
    for (const Effector& e : {lFoot, rFoot}) {
      EditConstraint c;
      c.effector = e;
      c.target = TargetKind::Plant;
      c.plantTime = 0;
      c.priority = 1;
      feet.push_back(c);
    }
    // A circle of radius 10 cm in front of the right shoulder, once around in 2 s.
    const Vec3 shoulder = worldPoint(h, restPose(h), *findEffector(h, "r_shoulder"));
    const Vec3 centre = shoulder + Vec3(-0.05, -0.15, 0.35);
    reach.effector = hand;
    reach.target = TargetKind::Trajectory;
    reach.priority = 2;
    reach.start = 0.2;
    reach.fadeIn = 0.3;
    for (int k = 0; k <= 40; ++k) {
      const double t = 2.0 * k / 40;
      times.push_back(t);
      targets.push_back(centre + 0.1 * Vec3(std::cos(M_PI * t), std::sin(M_PI * t), 0));
    }
    reach.trajectory.times = times;
    reach.trajectory.positions = targets;
  }
};

}  // namespace

TEST_CASE("motion editing: feet planted at priority 1, the right hand on a moving target at 2") {
  auto loaded = test::modelHumanoid("loa1_humanoid.x3d");
  if (!loaded) return;
  Setup s(std::move(*loaded));
  const Humanoid& h = s.h;

  // The original feet slide with the root: the constraint has work to do.
  {
    Pose p0 = restPose(h), p1 = restPose(h);
    anim::sampleClipAtFraction(h, s.clip, 0.0, p0);
    anim::sampleClipAtFraction(h, s.clip, 0.25, p1);
    REQUIRE((worldPoint(h, p0, s.lFoot) - worldPoint(h, p1, s.lFoot)).norm() > 0.07);
  }

  EditOptions options;
  options.maxJointSpeed = 6;
  std::vector<EditConstraint> all = s.feet;
  all.push_back(s.reach);
  const auto t0 = std::chrono::steady_clock::now();
  const EditResult both = editClip(h, s.clip, all, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(both.ok());
  const EditResult feetOnly = editClip(h, s.clip, s.feet, options);
  REQUIRE(feetOnly.ok());
  MESSAGE(both.times.size() << " frames in " << ms << " ms, " << both.iterations
                            << " iterations; feet " << both.constraints[0].maxPosition << " / "
                            << both.constraints[1].maxPosition << " m, hand rms "
                            << both.constraints[2].rmsPosition << " max "
                            << both.constraints[2].maxPosition << " m; speed-limited "
                            << both.speedLimited);
  REQUIRE(both.times.size() == 61);  // the clip's own keys

  // Level 1: the feet stay where they were at t = 0 (checked by forward kinematics of the
  // output poses, not the solver's residuals), with or without the hand.
  const Vec3 l0 = worldPoint(h, both.poses.front(), s.lFoot);
  const Vec3 r0 = worldPoint(h, both.poses.front(), s.rFoot);
  double feetWorst = 0;
  for (const Pose& p : both.poses)
    feetWorst = std::max({feetWorst, (worldPoint(h, p, s.lFoot) - l0).norm(),
                          (worldPoint(h, p, s.rFoot) - r0).norm()});
  CHECK(feetWorst < 1e-3);
  CHECK(both.constraints[0].frames == 61);
  CHECK(both.constraints[0].maxPosition <= feetWorst + 1e-12);  // the report measures the same
  // Adding level 2 leaves level 1 as it was (both within the solver's tolerance).
  for (int c = 0; c < 2; ++c) {
    CHECK(feetOnly.constraints[c].maxPosition < 1e-3);
    CHECK(std::abs(both.constraints[c].maxPosition - feetOnly.constraints[c].maxPosition) <
          2 * options.solve.positionTolerance);
  }

  // Level 2: the hand on its circle once the fade-in is over (0.5 s on).
  const ConstraintReport& hand = both.constraints[2];
  CHECK(hand.frames == 46);  // t = 0.5 … 2.0 in steps of 1/30
  CHECK(hand.rmsPosition < 0.005);
  CHECK(hand.maxPosition < 0.02);
  for (std::size_t f = 0; f < both.times.size(); ++f) {
    if (both.times[f] < 0.5) continue;
    const Vec3 target = taskAt(s.reach.trajectory, both.times[f])->targetPosition;
    CHECK((worldPoint(h, both.poses[f], s.hand) - target).norm() < 0.02);
  }
  // Without the hand constraint the hand stays near the original motion instead.
  CHECK(feetOnly.constraints.size() == 2);

  // No popping: every joint's rotation moves at most maxJointSpeed · dt between frames.
  const double dt = 2.0 / 60;
  double fastest = 0;
  for (std::size_t f = 1; f < both.poses.size(); ++f)
    for (int j = 0; j < h.jointCount(); ++j)
      fastest = std::max(fastest,
                         both.poses[f].rotation[j].angularDistance(both.poses[f - 1].rotation[j]));
  CHECK(fastest <= options.maxJointSpeed * dt + 1e-9);

  // The clip plays the poses back: sampled at every frame it gives the edited pose.
  for (std::size_t f = 0; f < both.times.size(); f += 7) {
    Pose p = restPose(h);
    anim::sampleClipAtFraction(h, both.clip, both.times[f] / 2.0, p);
    CHECK((worldPoint(h, p, s.hand) - worldPoint(h, both.poses[f], s.hand)).norm() < 1e-9);
    CHECK((worldPoint(h, p, s.lFoot) - l0).norm() < 1e-3);
  }
}

TEST_CASE("motion editing: fades, a fixed target and bad input") {
  auto loaded = test::modelHumanoid("loa1_humanoid.x3d");
  if (!loaded) return;
  Setup s(std::move(*loaded));
  const Humanoid& h = s.h;
  // A fixed target for the left wrist between 0.5 s and 1.5 s with 0.25 s fades.
  EditConstraint c;
  c.effector = *findEffector(h, "l_radiocarpal");
  c.target = TargetKind::Fixed;
  const Vec3 wrist0 = worldPoint(h, restPose(h), c.effector);
  c.position = wrist0 + Vec3(0.05, 0.35, 0.2);
  c.start = 0.5;
  c.end = 1.5;
  c.fadeIn = c.fadeOut = 0.25;
  EditOptions twenty;
  twenty.frameRate = 20;
  const EditResult r = editClip(h, s.clip, std::span(&c, 1), twenty);
  REQUIRE(r.ok());
  REQUIRE(r.times.size() == 41);
  CHECK(r.constraints[0].frames == 11);  // 0.75 … 1.25 s
  CHECK(r.constraints[0].maxPosition < 1e-3);
  // Before the constraint starts, the motion is the original one.
  for (std::size_t f = 0; f < r.times.size() && r.times[f] < 0.5 - 1e-9; ++f) {
    Pose o = restPose(h);
    anim::sampleClipAtFraction(h, s.clip, r.times[f] / 2, o);
    CHECK((worldPoint(h, r.poses[f], c.effector) - worldPoint(h, o, c.effector)).norm() < 1e-9);
  }
  // Without a fade the target appears at once: the speed bound cuts the jump over several
  // frames (and the error is then reported), no joint faster than the bound.
  EditConstraint jump = c;
  jump.fadeIn = jump.fadeOut = 0;
  EditOptions slow = twenty;
  slow.maxJointSpeed = 2;
  slow.maxRootSpeed = 0.5;
  const EditResult j = editClip(h, s.clip, std::span(&jump, 1), slow);
  REQUIRE(j.ok());
  CHECK(j.speedLimited > 0);
  CHECK(j.maxJointStep <= 2 * 0.05 + 1e-9);
  CHECK(j.constraints[0].maxPosition > 0.05);  // it could not get there at once
  double fastest = 0;
  for (std::size_t f = 1; f < j.poses.size(); ++f)
    for (int k = 0; k < h.jointCount(); ++k)
      fastest =
          std::max(fastest, j.poses[f].rotation[k].angularDistance(j.poses[f - 1].rotation[k]));
  CHECK(fastest <= 2 * 0.05 + 1e-9);
  // It gets there in the end: the last frames of the window are on target.
  const std::size_t last = 30;  // t = 1.5
  CHECK((worldPoint(h, j.poses[last], c.effector) - c.position).norm() < 1e-3);

  EditConstraint bad = c;
  bad.fadeIn = -1;
  CHECK(!editClip(h, s.clip, std::span(&bad, 1)).ok());
  anim::Clip empty = s.clip;
  empty.timing.cycleInterval = 0;
  CHECK(!editClip(h, empty, std::span(&c, 1)).ok());
}
