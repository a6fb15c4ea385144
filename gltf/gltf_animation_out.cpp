// Clips as glTF animations (gltf/write_gltf.h): one sampler and channel per track, keys in
// seconds from the clip's start, strictly increasing as glTF requires.
#include <algorithm>
#include <cmath>
#include <map>

#include "anim/sample.h"
#include "gltf/detail/gltf_builder.h"

namespace hanim::gltf::detail {
namespace {

using anim::ChannelField;
using anim::ChannelTarget;
using anim::Interpolation;
using anim::Track;

// A track's keys (cycle fractions) and values (4 numbers for rotations, 3 otherwise).
struct Series {
  std::vector<double> keys;
  std::vector<Eigen::Vector4d> values;
};

Eigen::Vector4d valueAt(const Track& t, double f) {
  if (t.field == ChannelField::Rotation) {
    const Quat q = anim::sampleRotation(t, f);
    return {q.x(), q.y(), q.z(), q.w()};
  }
  const Vec3 v = anim::sampleVector(t, f);
  return {v.x(), v.y(), v.z(), 0};
}

Eigen::Vector4d valueOf(const Track& t, std::size_t i) {
  if (t.field == ChannelField::Rotation) {
    const Quat& q = t.rotations[i];
    return {q.x(), q.y(), q.z(), q.w()};
  }
  return {t.vectors[i].x(), t.vectors[i].y(), t.vectors[i].z(), 0};
}

// The keys inside [0, 1], with keys at 0 and 1 added (values as hanim samples them there) so
// that the animation lasts the whole cycle.
Series withinCycle(const Track& t) {
  Series s;
  if (t.keys.front() != 0) s.keys.push_back(0), s.values.push_back(valueAt(t, 0));
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    if (t.keys[i] < 0 || t.keys[i] > 1) continue;
    s.keys.push_back(t.keys[i]);
    s.values.push_back(valueOf(t, i));
  }
  if (s.keys.back() < 1) s.keys.push_back(1), s.values.push_back(valueAt(t, 1));
  return s;
}

// The value a fraction `w` of the way from a to b (slerp along the short arc for rotations).
Eigen::Vector4d between(const Eigen::Vector4d& a, const Eigen::Vector4d& b, double w,
                        bool rotation) {
  if (!rotation) return a + w * (b - a);
  const Quat q =
      anim::slerpShortest(Quat(a.w(), a.x(), a.y(), a.z()), Quat(b.w(), b.x(), b.y(), b.z()), w);
  return {q.x(), q.y(), q.z(), q.w()};
}

// Runs of equal keys: STEP keeps the run's last key (the value held from there). LINEAR keeps
// the last and, `nudge` before it (at most half the previous interval), a key with the value
// hanim plays there, on its way to the run's first value; a run at the start keeps its last.
// So the played curve is hanim's except inside the nudge interval.
Series strictlyIncreasing(const Series& in, bool step, bool rotation, double nudge, int& nudged) {
  Series out;
  for (std::size_t i = 0; i < in.keys.size();) {
    std::size_t last = i;
    while (last + 1 < in.keys.size() && in.keys[last + 1] <= in.keys[i]) ++last;
    if (last > i && !step && !out.keys.empty()) {
      const double gap = in.keys[i] - out.keys.back(), e = std::min(nudge, gap / 2);
      const Eigen::Vector4d v = between(out.values.back(), in.values[i], (gap - e) / gap, rotation);
      out.keys.push_back(in.keys[i] - e);
      out.values.push_back(v);
      ++nudged;
    }
    out.keys.push_back(in.keys[last]);
    out.values.push_back(in.values[last]);
    i = last + 1;
  }
  return out;
}

// The glTF values of one key: the joint or humanoid map applied (gltf_builder.h).
Eigen::Vector4d mapped(const GltfBuilder& b, const Track& t, const Eigen::Vector4d& v) {
  const Vec3 x = v.head<3>();
  if (t.target == ChannelTarget::Humanoid) {
    if (t.field == ChannelField::Translation) {
      const Vec3 m = x + b.humanoidMap.shift;
      return {m.x(), m.y(), m.z(), 0};
    }
    return v;
  }
  const JointMap& m = b.jointMaps[t.index];
  if (t.field == ChannelField::Rotation) {
    const Quat q = m.rotation(Quat(v.w(), v.x(), v.y(), v.z())).normalized();
    return {q.x(), q.y(), q.z(), q.w()};
  }
  const Vec3 r = t.field == ChannelField::Translation ? m.translation(x) : m.scale(x);
  return {r.x(), r.y(), r.z(), 0};
}

const char* pathOf(ChannelField f) {
  return f == ChannelField::Rotation      ? "rotation"
         : f == ChannelField::Translation ? "translation"
                                          : "scale";
}

// Sampler input and output accessors for a series; float times kept strictly increasing.
tinygltf::AnimationSampler sampler(GltfBuilder& b, const Track& t, const Series& s,
                                   double duration) {
  std::vector<float> times;
  std::vector<float> values;
  Eigen::Vector4d previous(0, 0, 0, 1);
  for (std::size_t i = 0; i < s.keys.size(); ++i) {
    float time = static_cast<float>(s.keys[i] * duration);
    if (!times.empty() && time <= times.back()) time = std::nextafter(times.back(), 1e30f);
    times.push_back(time);
    Eigen::Vector4d v = mapped(b, t, s.values[i]);
    if (t.field == ChannelField::Rotation) {
      if (i > 0 && v.dot(previous) < 0) v = -v;  // the short way, as hanim's slerp goes
      previous = v;
      const Eigen::Vector4f f = v.cast<float>().normalized();
      values.insert(values.end(), {f.x(), f.y(), f.z(), f.w()});
    } else {
      values.insert(values.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()),
                                   static_cast<float>(v.z())});
    }
  }
  tinygltf::AnimationSampler out;
  out.input = b.addFloatAccessor(times, TINYGLTF_TYPE_SCALAR, 0, true);
  out.output = b.addFloatAccessor(
      values, t.field == ChannelField::Rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0,
      false);
  out.interpolation = t.interpolation == Interpolation::Step ? "STEP" : "LINEAR";
  return out;
}

int targetNode(const GltfBuilder& b, const Track& t) {
  if (t.target == ChannelTarget::Humanoid) return b.humanoidNode;
  if (t.target == ChannelTarget::Joint && t.index >= 0 &&
      t.index < static_cast<int>(b.jointNodes.size()))
    return b.jointNodes[t.index];
  return -1;
}

void writeClip(GltfBuilder& b, const anim::Clip& clip) {
  const double duration = clip.timing.cycleInterval;
  if (!(duration > 0) || !std::isfinite(duration)) {
    b.warn("gltf-clip-skipped", clip.loc,
           "clip '" + clip.name + "' has no positive cycleInterval: not written");
    return;
  }
  tinygltf::Animation a;
  a.name = clip.name;
  std::map<std::pair<int, std::string>, std::size_t> channelOf;
  int skipped = 0;
  for (const Track& t : clip.tracks) {
    const int node = targetNode(b, t);
    if (node < 0 || t.keys.empty()) {
      skipped += node < 0;
      continue;
    }
    if (t.target == ChannelTarget::Humanoid && t.field != ChannelField::Translation &&
        !b.humanoid->transform.center.isZero(0))
      b.warn("gltf-not-trs", clip.loc,
             "the humanoid turns or scales about a centre, which glTF cannot animate: clip '" +
                 clip.name + "' plays it about the humanoid's origin");
    const Series s = strictlyIncreasing(withinCycle(t), t.interpolation == Interpolation::Step,
                                        t.field == ChannelField::Rotation, kStepNudge / duration,
                                        b.report.stepsNudged);
    a.samplers.push_back(sampler(b, t, s, duration));
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(a.samplers.size() - 1);
    c.target_node = node;
    c.target_path = pathOf(t.field);
    auto key = std::make_pair(node, c.target_path);
    if (auto it = channelOf.find(key); it != channelOf.end()) {
      a.channels[it->second] = c;  // the later interpolator wins, as the later ROUTE would
      continue;
    }
    channelOf[key] = a.channels.size();
    a.channels.push_back(c);
  }
  if (skipped > 0)
    b.warn("gltf-track-skipped", clip.loc,
           "clip '" + clip.name + "': " + std::to_string(skipped) +
               " tracks drive segments or sites, which have no glTF node: not written");
  if (a.channels.empty()) return;
  // Samplers replaced by a later track stay unreferenced; drop them by rebuilding the list.
  std::vector<tinygltf::AnimationSampler> used;
  for (tinygltf::AnimationChannel& c : a.channels) {
    used.push_back(a.samplers[c.sampler]);
    c.sampler = static_cast<int>(used.size() - 1);
  }
  a.samplers = std::move(used);
  // glTF has no clip timing; hanim's reader takes the TimeSensor's fields back from extras.
  tinygltf::Value::Object hanimExtras{{"loop", tinygltf::Value(clip.timing.loop)},
                                      {"startTime", tinygltf::Value(clip.timing.startTime)},
                                      {"stopTime", tinygltf::Value(clip.timing.stopTime)},
                                      {"enabled", tinygltf::Value(clip.timing.enabled)}};
  a.extras = tinygltf::Value(tinygltf::Value::Object{{"hanim", tinygltf::Value(hanimExtras)}});
  b.model.animations.push_back(std::move(a));
}

}  // namespace

void writeAnimations(GltfBuilder& b, const std::vector<anim::Clip>& clips) {
  for (const anim::Clip& clip : clips) writeClip(b, clip);
}

}  // namespace hanim::gltf::detail
