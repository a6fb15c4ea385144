// Fixed points (the course's "points fixes"): support points that stay where they are while
// the rest of the body moves, as first-priority position tasks. A first use: seating a
// humanoid — the root lowered onto a seat, both feet planted, the hands brought to the knees.
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "ik/body_frame.h"
#include "ik/solve.h"
#include "ik/task.h"

namespace hanim::ik {

// One task per name (joint centre or site) keeping it where it is in `pose`. Names that match
// nothing are skipped (and returned in `missing` when given).
std::vector<Task> fixedPointTasks(const Humanoid& h, const Pose& pose,
                                  const std::vector<std::string>& names, int priority = 1,
                                  std::vector<std::string>* missing = nullptr);

struct SeatOptions {
  // Where the root joint centre goes. NaN (the default): onto a chair as high as the knees
  // (seatForLegs). Else this world height (Y), `back` metres behind the standing root.
  double seatHeight = std::numeric_limits<double>::quiet_NaN();
  double back = 0.3;
  double handAboveKnee = 0.05;  // the hands' target: this far above the knee centre
  SolveOptions solve{.method = Method::Prioritized, .maxIterations = 1000, .restarts = 0};
};

struct SeatResult {
  IkResult lower;  // stage 1: root onto the seat, feet fixed
  IkResult hands;  // stage 2: hands to the knees, feet / root / knees fixed
  bool ok() const {
    return lower.status == IkStatus::Reached &&
           (hands.status == IkStatus::Reached || hands.status == IkStatus::Degraded);
  }
};

// Where the hips of the figure standing in `pose` go when it sits on a chair as high as its
// knees: shins vertical above the ankles, thighs horizontal to the hips (a tenth of a thigh
// higher there); and the root, where it was relative to the hips. Needs hips, knees and ankles
// (ok false otherwise); any size, facing any way (bodyFrame).
struct SeatedLegs {
  bool ok = false;
  int hipJoints[2] = {-1, -1};  // left, right
  Vec3 hips[2] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 root = Vec3::Zero();
};
SeatedLegs seatForLegs(const Humanoid& h, const Pose& pose);

// Seats the humanoid in `pose` (whole body plus root translation and rotation move). Feet are
// the ankle (talocrural) and heel/midfoot (tarsometatarsal_2 / TALON, else the subtalar or
// toe) centres of each foot. Stage 1 (priority 1): feet fixed, root centre to the seat. Stage 2:
// the same plus the knees held (priority 1), wrists to the knees (priority 2), and the start
// posture as priority 3. InvalidInput when the humanoid lacks a root, knee, ankle or wrist.
SeatResult seatHumanoid(const Humanoid& h, Pose& pose, const SeatOptions& options = {});

}  // namespace hanim::ik
