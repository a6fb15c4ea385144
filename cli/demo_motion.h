// The animation `hanim demo` makes on the course skeleton, as the course tells it: the figure
// sits down with both feet as fixed points, reaches forward with the right hand (prioritized IK:
// feet and pelvis first, the hand second, the posture last), stands up again, then walks a few
// keyframed steps while the fixed point switches from one foot to the other and the root moves
// so that the support foot does not slide.
//
// Every phase is solved frame by frame from the previous frame (warm start), so the feet stay
// planted during the transitions too, not only at the key poses. The result is one looping
// Clip with a rotation track per moving joint and a translation track for the root.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "ik/solve.h"

namespace hanim::cli {

struct DemoOptions {
  double fps = 30;
  // Root centre height when seated; NaN: from the figure's knee height (ik::seatHeightFor).
  double seatHeight = std::numeric_limits<double>::quiet_NaN();
  int steps = 4;          // walking steps (two per gait cycle)
  double stepTime = 0.6;  // seconds per step
};

struct DemoPhase {
  std::string name;  // "sit", "reach", "return", "stand", "walk"
  double start = 0, end = 0;
};

struct DemoMotion {
  anim::Clip clip;                // the whole demo, looping
  std::vector<Pose> frames;       // one pose per frame, at t = i / fps
  std::vector<DemoPhase> phases;  // in time order
  ik::IkStatus seatStatus = ik::IkStatus::InvalidInput;
  ik::IkStatus reachStatus = ik::IkStatus::InvalidInput;
  Vec3 reachTarget = Vec3::Zero();  // world space
  double reachResidual = 0;         // metres, at the reach key pose
  double seatedFootDrift = 0;       // largest foot movement while the feet are fixed (m)
  double stanceSlide = 0;           // largest support-foot movement within a stance (m)
  double walkAdvance = 0;           // how far the root moved forward during the walk (m)
  int supportSwitches = 0;
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Builds the demo motion for `h` (its rest pose is the standing start). Needs a root, hips,
// knees, ankles, a right shoulder and wrist (any accepted names: the French course names too).
DemoMotion makeDemoMotion(const Humanoid& h, const DemoOptions& options = {});

}  // namespace hanim::cli
