// HAnimMotion (ISO/IEC 19774-1:2019 §6.9, X3D 4.0): per-frame channel values for a list of
// joints, read from and written to the generic scene, and turned into a Clip for playback.
//
// Parsing (the standard, and X_ITE's HAnimMotion.js where the standard is silent):
// - `joints`: names separated by blanks and/or commas; `IGNORED` skips a channel group. A name
//   is looked up as written, then as a standard name (so the HAnim-1 `HumanoidRoot` drives a
//   joint named `humanoid_root`, and the reverse), which is more forgiving than X_ITE.
// - `channels`: "N name … N name …": each count opens the next joint's group; the names decide
//   how many values are read (X_ITE too), a count that disagrees only warns. Names are
//   X/Y/Zposition, X/Y/Zrotation (degrees) and X/Y/Zscale (any letter case); other names
//   consume one value and are ignored (warning).
// - frameCount = ⌊len(values) / number of channel names⌋ (the file's frameCount is output-only).
// Playback (motionToClip): the values of a frame *replace* the joint's fields: translation
// from the position channels (missing components 0), rotation R = R_first·R_second·R_third in
// the order the rotation channels are listed (the BVH convention; ZXY gives Rz·Rx·Ry), scale
// from the scale channels (missing components 1). Between frames: linear / shortest-path slerp
// (X_ITE); FreeWRL steps from frame to frame, which Interpolation::Step reproduces.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "hanim/humanoid.h"
#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::anim {

enum class MotionChannel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation,
  Xscale,
  Yscale,
  Zscale,
  Unknown,  // consumes one value per frame, ignored
};
// The channel for a name (any letter case); Unknown when not recognised.
MotionChannel motionChannelFromName(std::string_view name);
std::string_view motionChannelName(MotionChannel c);  // "Xposition" …; "" for Unknown

struct HAnimMotion {
  std::string name, def, description;
  std::vector<std::string> joints;  // one per channel group, `IGNORED` kept
  // Group g owns channels [groupStart[g], groupStart[g + 1]); groupStart has groups + 1 entries.
  std::vector<std::uint32_t> groupStart{0};
  std::vector<MotionChannel> channels;
  std::vector<std::string> channelNames;  // as written (Unknown names kept for writers)
  std::vector<double> values;             // frame by frame, each frame in channel order
  std::vector<bool> channelsEnabled;      // per group; missing entries are enabled
  double frameDuration = 0.1;
  int frameIncrement = 1, frameIndex = 0, startFrame = 0, endFrame = 0;
  bool loop = false, enabled = true;
  int loa = -1;
  parser::SourceLoc loc;

  std::size_t groupCount() const { return groupStart.size() - 1; }
  std::size_t channelCount() const { return channels.size(); }
  std::size_t frameCount() const { return channels.empty() ? 0 : values.size() / channels.size(); }
  double value(std::size_t frame, std::size_t channel) const {
    return values[frame * channels.size() + channel];
  }
};

// Parses `channels` text into groups (see above). Warnings "motion-channel-count",
// "motion-unknown-channel" at `loc`.
void parseMotionChannels(std::string_view text, HAnimMotion& m, const std::string& file,
                         parser::SourceLoc loc, parser::Diagnostics& diags);
// Splits `joints` text on blanks and commas.
std::vector<std::string> splitMotionJoints(std::string_view text);

// Reads an HAnimMotion node's fields (defaults from the standard). Warnings: the above, plus
// "motion-joint-count" (groups ≠ joints), "motion-extra-values" (values not a whole number of
// frames).
HAnimMotion readMotion(const parser::Node& node, const std::string& file,
                       parser::Diagnostics& diags);

// A motion and what the humanoid says about it.
struct MotionRef {
  parser::NodePtr node;
  bool enabledByHumanoid = true;  // HAnimHumanoid.motionsEnabled[i]; missing entries = true
};
// The HAnimMotion nodes that belong to the humanoid: its `motions` field first, then motions
// elsewhere in the scene (root, groups) that no other humanoid lists, in document order.
std::vector<MotionRef> motionsOf(const parser::Scene& scene, const Humanoid& h);

// The node for a motion (type HAnimMotion, containerField `motions`); fields equal to the
// standard's defaults are left out.
parser::NodePtr motionToNode(const HAnimMotion& m);

struct MotionClipOptions {
  Interpolation interpolation = Interpolation::Linear;  // Step = FreeWRL
};

// The motion as a Clip over frames startFrame … endFrame (the whole motion when endFrame is 0
// or out of range), keys frame / (frames − 1), cycleInterval = (frames − 1) · frameDuration /
// |frameIncrement|; a negative frameIncrement plays backwards, 0 holds frameIndex. Groups whose
// channelsEnabled entry is false and joints not found (warning "motion-unknown-joint") drive
// nothing. `enabled` = motion.enabled && enabledByHumanoid.
Clip motionToClip(const HAnimMotion& m, const Humanoid& h, parser::Diagnostics& diags,
                  const std::string& file = {}, bool enabledByHumanoid = true,
                  const MotionClipOptions& options = {});

}  // namespace hanim::anim
