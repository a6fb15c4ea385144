// Sampling clips into a Pose: the X3D interpolator rules on a clip's tracks.
//
// For keys k and values v (19775-1 §19.2.4, and what X_ITE computes):
// - fraction ≤ k[0] → v[0]; fraction ≥ k[n−1] → v[n−1] (clamped outside the keys);
// - otherwise i = the first key greater than the fraction, w = (f − k[i−1]) / (k[i] − k[i−1]),
//   and the value is lerp(v[i−1], v[i], w), or slerp along the shortest arc for rotations;
//   Step tracks hold v[i−1]. Equal keys therefore jump, with the later value at that key.
// Nothing is allocated per call. A SampleCache keeps one key cursor per track, so sampling at
// increasing (or slowly changing) times finds the keys in O(1) amortised, as ozz does.
#pragma once

#include <cstdint>
#include <vector>

#include "anim/clip.h"
#include "hanim/humanoid.h"
#include "hanim/pose.h"

namespace hanim::anim {

// Per-track key cursors for one clip. Sized on first use (or when the clip changes).
struct SampleCache {
  std::vector<std::uint32_t> cursors;
  const Clip* clip = nullptr;
};

// A track's value at a cycle fraction. `cursor` (optional) is a hint updated in place.
// An empty track gives the identity / zero vector.
Quat sampleRotation(const Track& track, double fraction, std::uint32_t* cursor = nullptr);
Vec3 sampleVector(const Track& track, double fraction, std::uint32_t* cursor = nullptr);

// Shortest-path spherical interpolation of unit quaternions (w in [0, 1]).
Quat slerpShortest(const Quat& a, const Quat& b, double w);

// Writes the channels the clip drives at a cycle fraction: joint rotation / translation /
// scale, the Humanoid's own transform, and a Site's own translation / rotation / scale
// (Pose::sites, filled from the authored fields when the pose has none; FK then moves the
// site). Segment tracks are skipped: an H-Anim segment has no transform of its own (evaluate
// them with sampleRotation / sampleVector). Tracks whose index is out of range are skipped.
void sampleClipAtFraction(const Humanoid& h, const Clip& clip, double fraction, Pose& pose,
                          SampleCache* cache = nullptr);

// The clip at `t` seconds after its start, as a browser plays it (timeSensorAfter, clip.h).
// When the sensor has not started (disabled, or t < 0) the pose is left alone. Returns the state.
TimeSensorState sampleClip(const Humanoid& h, const Clip& clip, double t, Pose& pose,
                           SampleCache* cache = nullptr);

}  // namespace hanim::anim
