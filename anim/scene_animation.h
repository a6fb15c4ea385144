// Animations already in a file, as Clips: TimeSensor → interpolators → ROUTEs into the
// humanoid's joints (also the Humanoid, Segment and Site nodes), and HAnimMotion nodes.
//
// The event graph is followed the way a browser would run it:
// - ROUTEs of the scene and of every PROTO body (each PROTO instance has its own copy of the
//   body, with its own DEF names), `set_X` / `X_changed` / `X` naming the same inputOutput
//   field;
// - IS connections between a PROTO body and its instance (also an EXTERNPROTO resolved by
//   readScene: `ProtoDecl::resolved`), so interpolators inside a PROTO reach the joints the
//   outer scene ROUTEs the instance's eventOuts to, and field values given to the instance
//   (cycleInterval IS cycleInterval) or the PROTO's defaults are used;
// - a TimeSensor drives every OrientationInterpolator / PositionInterpolator its
//   fraction_changed reaches; the interpolator's value_changed drives every humanoid field it
//   reaches (rotation, translation, scale; a PositionInterpolator into `scale` is a scale track).
// One Clip per TimeSensor that drives something (named after its DEF, else "TimeSensor<n>";
// a repeated name gets "#2", "#3"), one per HAnimMotion of the humanoid (motionsOf), in the
// order the file holds them. Interpolator keys become track keys unchanged; keyValue rotations
// become unit quaternions (the axis need not be unit length).
// Diagnostics (warnings, at the interpolator): "interpolator-keys-not-increasing" (the
// key/value pairs are then sorted, stably), "interpolator-key-value-count" (the shorter count
// is used), "interpolator-no-keys", "interpolator-field-mismatch" (an orientation into a
// translation, ...).
#pragma once

#include <vector>

#include "anim/clip.h"
#include "anim/hanim_motion.h"
#include "hanim/humanoid.h"
#include "parser/scene.h"

namespace hanim::anim {

struct ExtractOptions {
  MotionClipOptions motion;
  bool includeMotions = true;  // HAnimMotion nodes as clips
};

Result<std::vector<Clip>> extractClips(const parser::Scene& scene, const Humanoid& h,
                                       const ExtractOptions& options = {});

// Channel counts over clips, for summaries and tests.
struct ChannelCounts {
  int rotations = 0, translations = 0, scales = 0;  // tracks into joints
  int other = 0;                                    // into the Humanoid, Segments, Sites
  int total() const { return rotations + translations + scales + other; }
};
ChannelCounts countChannels(const std::vector<Clip>& clips);
ChannelCounts countChannels(const Clip& clip);

}  // namespace hanim::anim
