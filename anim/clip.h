// Animation clips: timed keys per channel of a humanoid, and the X3D TimeSensor clock that turns
// seconds into the fraction the keys are written in.
//
// A Clip is what an X3D file says, kept close to its source so that a writer can turn it back
// into interpolators or an HAnimMotion: keys are cycle fractions in [0, 1] (an interpolator's
// `key`, or frame / (frameCount − 1) for an HAnimMotion), values are per key, and the clock is the
// TimeSensor's fields. A clip made from a TimeSensor holds every interpolator the sensor drives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hanim/transform.h"
#include "parser/diagnostic.h"

namespace hanim::anim {

// What a track drives. Joint, Segment and Site index the Humanoid's arrays; Humanoid is the
// HAnimHumanoid node's own transform (index unused).
enum class ChannelTarget : std::uint8_t { Joint, Humanoid, Segment, Site };
enum class ChannelField : std::uint8_t { Rotation, Translation, Scale };
// Linear = linear for vectors, shortest-path slerp for rotations (the X3D interpolators).
// Step = hold each key's value until the next key (FreeWRL's HAnimMotion playback).
enum class Interpolation : std::uint8_t { Linear, Step };

std::string_view channelTargetName(ChannelTarget t);  // "joint", "humanoid", "segment", "site"
std::string_view channelFieldName(ChannelField f);    // "rotation", "translation", "scale"

struct Track {
  ChannelTarget target = ChannelTarget::Joint;
  int index = -1;          // into Humanoid::joints / segments / sites; -1 for the Humanoid
  std::string targetName;  // the target's name (or DEF), for messages and writers
  ChannelField field = ChannelField::Rotation;
  Interpolation interpolation = Interpolation::Linear;
  // Non-decreasing cycle fractions. Equal neighbours make a step: at exactly that fraction the
  // later value holds (the value is right-continuous, as X_ITE's upper-bound search gives).
  std::vector<double> keys;
  std::vector<Quat> rotations;  // field == Rotation: one unit quaternion per key
  std::vector<Vec3> vectors;    // Translation / Scale: one per key
  std::string source;           // the interpolator's DEF, or "motion:joint" for HAnimMotion

  std::size_t keyCount() const { return keys.size(); }
};

// The fields of an X3D TimeSensor (19775-1 §8.4.1), absolute times in seconds.
struct ClipTiming {
  double cycleInterval = 1;
  bool loop = false;
  double startTime = 0;
  double stopTime = 0;
  bool enabled = true;
};

struct Clip {
  std::string name;    // the TimeSensor's DEF, the HAnimMotion's name / DEF, or generated
  std::string source;  // "TimeSensor" or "HAnimMotion"
  ClipTiming timing;
  std::vector<Track> tracks;
  parser::SourceLoc loc;  // of the TimeSensor / HAnimMotion node

  double duration() const { return timing.cycleInterval; }
  // Sorted, distinct joint indices that some track drives.
  std::vector<int> jointsDriven() const;
};

// What a TimeSensor outputs at an instant.
struct TimeSensorState {
  bool started = false;  // it has sent a fraction (false: before startTime, or disabled)
  bool active = false;   // still running at that instant
  double fraction = 0;   // the last fraction_changed sent (0 when not started)
};

// X3D TimeSensor rules (19775-1 §8.2.4, §8.4.1), at absolute time `now`:
// - disabled, or now < startTime: not started (no fraction: the pose stays as it was);
// - the cycle runs from startTime; f = fractionalPart((now − startTime) / cycleInterval), and
//   when f = 0 and now > startTime the fraction is 1 (so the end of every cycle is 1, and a
//   looping sensor is at 1, not 0, at exact multiples of cycleInterval; X_ITE 15 sends 0 there);
// - loop FALSE: it stops at startTime + cycleInterval with fraction 1, which then stays;
// - stopTime > startTime: it stops at stopTime, keeping the fraction it had then (stopTime
//   ≤ startTime is ignored, as the standard says);
// - cycleInterval ≤ 0 (invalid): fraction 1 as soon as it starts.
TimeSensorState timeSensorAt(const ClipTiming& timing, double now);

// The clip's clock `elapsed` seconds after it starts, as a browser plays it. This is the one rule
// for "T seconds into a clip" (hanim sample --time, render --time / --frames, view's time slider).
// A browser starts a clip when a TouchSensor's touchTime or a script sets its startTime to now,
// or at load when its startTime is past and its stopTime ≤ startTime. Either way the file's
// stopTime is in the past by then (SFTime counts seconds from 1970: `startTime -1 stopTime 0`
// and `startTime 0 stopTime 5` are instants of 1970). So:
// - the cycle runs from the start: fraction = fractionalPart(elapsed / cycleInterval), 1 at the
//   end of every cycle, as timeSensorAt;
// - the file's stopTime is at or before the new startTime and is ignored: loop TRUE runs on
//   for ever, loop FALSE ends after one cycle at fraction 1 and holds it;
// - elapsed < 0 (before the start) or enabled FALSE: not started.
// The same as timeSensorAt with startTime 0 and no stopTime.
TimeSensorState timeSensorAfter(const ClipTiming& timing, double elapsed);

// Index of the clip with this name, or -1.
int findClip(const std::vector<Clip>& clips, std::string_view name);

}  // namespace hanim::anim
