#include "anim/sample.h"

#include <algorithm>
#include <cmath>

namespace hanim::anim {
namespace {

// Index i of the first key greater than f, for k[0] < f < k[n−1] (so 1 ≤ i ≤ n−1).
std::size_t upperKey(const std::vector<double>& k, double f, std::uint32_t* cursor) {
  const std::size_t n = k.size();
  if (cursor) {
    std::size_t c = *cursor;
    if (c >= 1 && c < n) {
      // Sequential sampling moves forward by a key or two at most.
      for (int steps = 0; steps < 4 && c < n; ++steps) {
        if (k[c - 1] <= f && f < k[c]) {
          *cursor = static_cast<std::uint32_t>(c);
          return c;
        }
        if (f < k[c - 1]) break;
        ++c;
      }
    }
  }
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(k.begin(), k.end(), f) - k.begin());
  if (cursor) *cursor = static_cast<std::uint32_t>(i);
  return i;
}

// Where f falls: i0, i1 and the weight; i0 == i1 outside the keys.
struct Bracket {
  std::size_t i0, i1;
  double w;
};

Bracket bracket(const Track& t, double f, std::uint32_t* cursor) {
  const std::vector<double>& k = t.keys;
  const std::size_t n = k.size();
  if (n == 1 || !(f > k[0])) return {0, 0, 0};
  if (f >= k[n - 1]) return {n - 1, n - 1, 0};
  const std::size_t i1 = upperKey(k, f, cursor);
  const std::size_t i0 = i1 - 1;
  if (t.interpolation == Interpolation::Step) return {i0, i0, 0};
  return {i0, i1, (f - k[i0]) / (k[i1] - k[i0])};
}

}  // namespace

Quat slerpShortest(const Quat& a, const Quat& b, double w) {
  double d = a.coeffs().dot(b.coeffs());
  Eigen::Vector4d bc = b.coeffs();
  if (d < 0) {
    d = -d;
    bc = -bc;
  }
  double wa, wb;
  if (d > 1 - 1e-9) {
    // Nearly equal: the linear blend is exact to rounding here.
    wa = 1 - w;
    wb = w;
  } else {
    const double theta = std::acos(d);
    const double s = std::sin(theta);
    wa = std::sin((1 - w) * theta) / s;
    wb = std::sin(w * theta) / s;
  }
  Quat q;
  q.coeffs() = wa * a.coeffs() + wb * bc;
  q.normalize();
  return q;
}

Quat sampleRotation(const Track& track, double fraction, std::uint32_t* cursor) {
  if (track.keys.empty() || track.rotations.size() < track.keys.size()) return Quat::Identity();
  const Bracket b = bracket(track, fraction, cursor);
  if (b.i0 == b.i1) return track.rotations[b.i0];
  return slerpShortest(track.rotations[b.i0], track.rotations[b.i1], b.w);
}

Vec3 sampleVector(const Track& track, double fraction, std::uint32_t* cursor) {
  if (track.keys.empty() || track.vectors.size() < track.keys.size()) return Vec3::Zero();
  const Bracket b = bracket(track, fraction, cursor);
  if (b.i0 == b.i1) return track.vectors[b.i0];
  return track.vectors[b.i0] + b.w * (track.vectors[b.i1] - track.vectors[b.i0]);
}

void sampleClipAtFraction(const Humanoid& h, const Clip& clip, double fraction, Pose& pose,
                          SampleCache* cache) {
  std::uint32_t* cursors = nullptr;
  if (cache) {
    if (cache->clip != &clip || cache->cursors.size() != clip.tracks.size()) {
      cache->cursors.assign(clip.tracks.size(), 0);
      cache->clip = &clip;
    }
    cursors = cache->cursors.data();
  }
  const int n = pose.jointCount();
  for (std::size_t i = 0; i < clip.tracks.size(); ++i) {
    const Track& t = clip.tracks[i];
    std::uint32_t* c = cursors ? cursors + i : nullptr;
    if (t.keys.empty()) continue;
    if (t.target == ChannelTarget::Joint) {
      if (t.index < 0 || t.index >= n) continue;
      switch (t.field) {
        case ChannelField::Rotation:
          pose.rotation[t.index] = sampleRotation(t, fraction, c);
          break;
        case ChannelField::Translation:
          if (t.index < static_cast<int>(pose.translation.size()))
            pose.translation[t.index] = sampleVector(t, fraction, c);
          break;
        case ChannelField::Scale:
          if (t.index < static_cast<int>(pose.scale.size()))
            pose.scale[t.index] = sampleVector(t, fraction, c);
          break;
      }
    } else if (t.target == ChannelTarget::Site) {
      if (t.index < 0 || t.index >= static_cast<int>(h.sites.size())) continue;
      if (pose.sites.size() != h.sites.size()) {  // a pose without site fields: as authored
        pose.sites.clear();
        for (const Site& site : h.sites) pose.sites.push_back(site.local);
      }
      TransformFields& f = pose.sites[static_cast<std::size_t>(t.index)];
      switch (t.field) {
        case ChannelField::Rotation:
          f.rotation = sampleRotation(t, fraction, c);
          break;
        case ChannelField::Translation:
          f.translation = sampleVector(t, fraction, c);
          break;
        case ChannelField::Scale:
          f.scale = sampleVector(t, fraction, c);
          break;
      }
    } else if (t.target == ChannelTarget::Humanoid) {
      switch (t.field) {
        case ChannelField::Rotation:
          pose.humanoid.rotation = sampleRotation(t, fraction, c);
          break;
        case ChannelField::Translation:
          pose.humanoid.translation = sampleVector(t, fraction, c);
          break;
        case ChannelField::Scale:
          pose.humanoid.scale = sampleVector(t, fraction, c);
          break;
      }
    }
  }
}

TimeSensorState sampleClip(const Humanoid& h, const Clip& clip, double t, Pose& pose,
                           SampleCache* cache) {
  const TimeSensorState s = timeSensorAfter(clip.timing, t);
  if (s.started) sampleClipAtFraction(h, clip, s.fraction, pose, cache);
  return s;
}

}  // namespace hanim::anim
