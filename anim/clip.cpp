#include "anim/clip.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanim::anim {

std::string_view channelTargetName(ChannelTarget t) {
  switch (t) {
    case ChannelTarget::Joint:
      return "joint";
    case ChannelTarget::Humanoid:
      return "humanoid";
    case ChannelTarget::Segment:
      return "segment";
    case ChannelTarget::Site:
      return "site";
  }
  return "?";
}

std::string_view channelFieldName(ChannelField f) {
  switch (f) {
    case ChannelField::Rotation:
      return "rotation";
    case ChannelField::Translation:
      return "translation";
    case ChannelField::Scale:
      return "scale";
  }
  return "?";
}

std::vector<int> Clip::jointsDriven() const {
  std::vector<int> out;
  for (const Track& t : tracks)
    if (t.target == ChannelTarget::Joint && t.index >= 0) out.push_back(t.index);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

TimeSensorState timeSensorAt(const ClipTiming& timing, double now) {
  TimeSensorState s;
  if (!timing.enabled || !(now >= timing.startTime)) return s;
  s.started = true;
  const double cycle = timing.cycleInterval;
  if (!(cycle > 0)) {
    s.fraction = 1;
    s.active = timing.loop && !(timing.stopTime > timing.startTime && now >= timing.stopTime);
    return s;
  }
  double end = std::numeric_limits<double>::infinity();
  bool endsAtCycle = false;
  if (!timing.loop) {
    end = timing.startTime + cycle;
    endsAtCycle = true;
  }
  if (timing.stopTime > timing.startTime && timing.stopTime < end) {
    end = timing.stopTime;
    endsAtCycle = false;
  }
  s.active = now < end;
  if (!s.active && endsAtCycle) {
    // Computed directly: (start + cycle − start) / cycle need not round to exactly 1.
    s.fraction = 1;
    return s;
  }
  const double t = std::min(now, end);
  const double x = (t - timing.startTime) / cycle;
  double f = x - std::floor(x);
  if (f == 0 && t > timing.startTime) f = 1;
  s.fraction = f;
  return s;
}

TimeSensorState timeSensorAfter(const ClipTiming& timing, double elapsed) {
  // Counted from 0 rather than from startTime + elapsed, so the fraction is not rounded.
  ClipTiming started = timing;
  started.startTime = 0;
  started.stopTime = 0;  // ≤ startTime: ignored
  return timeSensorAt(started, elapsed);
}

int findClip(const std::vector<Clip>& clips, std::string_view name) {
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace hanim::anim
