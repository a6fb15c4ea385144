// glTF animations as clips of the humanoids, written into the scene as interpolators.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

#include "anim/clip.h"
#include "anim/clip_write.h"
#include "gltf/detail/gltf_scene.h"
#include "gltf/read_gltf.h"
#include "hanim/humanoid.h"

namespace hanim::gltf::detail {
namespace {

using Vec4 = Eigen::Vector4d;

// A sampler's times and values (4 numbers per value for rotations, 3 otherwise; CUBICSPLINE
// values come as in-tangent, value, out-tangent triples).
struct Samples {
  std::vector<double> times;
  std::vector<Vec4> values;
  std::string interpolation;
};

bool readSamples(const GltfSource& src, int anim, const tinygltf::AnimationSampler& s, int width,
                 Samples& out) {
  std::vector<double> t, v;
  if (!readAccessor(src, s.input, 1, t) || !readAccessor(src, s.output, width, v)) return false;
  out.interpolation = s.interpolation.empty() ? "LINEAR" : s.interpolation;
  const std::size_t per = out.interpolation == "CUBICSPLINE" ? 3 : 1;
  if (t.empty() || v.size() != t.size() * per * width) {
    src.error("gltf-sampler-count", pointer("animations", anim, "samplers"),
              "a sampler's input and output counts do not match");
    return false;
  }
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) {
      src.error("gltf-sampler-times", pointer("accessors", s.input),
                "sampler input times must increase (time " + std::to_string(i) + ")");
      return false;
    }
  out.times = t;
  double worst = 0;
  for (std::size_t i = 0; i < v.size() / width; ++i) {
    Vec4 x = Vec4::Zero();
    for (int c = 0; c < width; ++c) x[c] = v[i * width + c];
    out.values.push_back(x);
    if (width == 4 && (per == 1 || i % 3 == 1)) worst = std::max(worst, std::abs(x.norm() - 1));
  }
  // glTF rotations are unit quaternions; viewers use others as they are (three.js: a matrix
  // that also scales), hanim normalises them.
  if (worst > 1e-4)
    src.warning("gltf-rotation-not-unit", pointer("accessors", s.output),
                "rotation quaternions are not unit length (off by up to " + std::to_string(worst) +
                    "); normalised");
  return true;
}

// CUBICSPLINE as dense LINEAR samples (glTF's Hermite form; rotations normalised after).
Samples resampleCubic(const Samples& s, bool rotation) {
  Samples out;
  out.interpolation = "LINEAR";
  const std::size_t n = s.times.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dt = s.times[k + 1] - s.times[k];
    const Vec4 &p0 = s.values[3 * k + 1], &b0 = s.values[3 * k + 2];
    const Vec4 &p1 = s.values[3 * (k + 1) + 1], &a1 = s.values[3 * (k + 1)];
    for (int i = 0; i < kCubicSamplesPerKey; ++i) {
      const double u = static_cast<double>(i) / kCubicSamplesPerKey, u2 = u * u, u3 = u2 * u;
      Vec4 v = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * dt * b0 + (-2 * u3 + 3 * u2) * p1 +
               (u3 - u2) * dt * a1;
      if (rotation && v.norm() > 0) v.normalize();
      out.times.push_back(s.times[k] + u * dt);
      out.values.push_back(v);
    }
  }
  out.times.push_back(s.times[n - 1]);
  out.values.push_back(s.values[3 * (n - 1) + 1]);
  return out;
}

Eigen::Quaterniond quat(const Vec4& v) {
  Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
  return q.norm() > 0 ? q.normalized() : Eigen::Quaterniond::Identity();
}

// The track of one channel in H-Anim terms (gltf/read_gltf.h gives the maps).
anim::Track channelTrack(const JointRest& r, const std::string& path, const Samples& s,
                         double duration) {
  anim::Track t;
  t.target = anim::ChannelTarget::Joint;
  t.interpolation =
      s.interpolation == "STEP" ? anim::Interpolation::Step : anim::Interpolation::Linear;
  for (double time : s.times) t.keys.push_back(duration > 0 ? time / duration : 0);
  const Eigen::Quaterniond tail = r.rotation.conjugate() * r.parentRotation.conjugate();
  for (const Vec4& v : s.values) {
    if (path == "rotation") {
      t.field = anim::ChannelField::Rotation;
      t.rotations.push_back((r.parentRotation * quat(v) * tail).normalized());
    } else if (path == "translation") {
      t.field = anim::ChannelField::Translation;
      t.vectors.push_back(r.parentLinear * (v.head<3>() - r.translation));
    } else {
      t.field = anim::ChannelField::Scale;
      t.vectors.push_back(v.head<3>().cwiseQuotient(r.scale));
    }
  }
  return t;
}

double animationDuration(const GltfSource& src, const tinygltf::Animation& a) {
  double d = 0;
  for (const auto& s : a.samplers) {
    if (s.input < 0 || s.input >= static_cast<int>(src.model->accessors.size())) continue;
    const auto& acc = src.model->accessors[s.input];
    if (!acc.maxValues.empty()) d = std::max(d, acc.maxValues[0]);
  }
  return d;
}

// hanim's writer keeps the TimeSensor's fields in extras.hanim (loop, startTime, stopTime,
// enabled), so a clip comes back with the timing it left with.
void readTimingExtras(const tinygltf::Value& extras, anim::ClipTiming& timing) {
  // Value::Get asserts that the value is an object: ask only objects.
  if (!extras.IsObject() || !extras.Has("hanim")) return;
  const tinygltf::Value& hx = extras.Get("hanim");
  if (!hx.IsObject()) return;
  if (hx.Get("loop").IsBool()) timing.loop = hx.Get("loop").Get<bool>();
  if (hx.Get("enabled").IsBool()) timing.enabled = hx.Get("enabled").Get<bool>();
  for (auto [key, field] :
       {std::pair{"startTime", &timing.startTime}, std::pair{"stopTime", &timing.stopTime}})
    if (hx.Get(key).IsNumber() && std::isfinite(hx.Get(key).GetNumberAsDouble()))
      *field = hx.Get(key).GetNumberAsDouble();
}

int humanoidJointOf(const Humanoid& h, const parser::NodePtr& node) {
  for (int k = 0; k < h.jointCount(); ++k)
    if (h.joints[k].origin.node == node) return k;
  return -1;
}

// Clips of one animation, one per humanoid (empty for humanoids it does not drive).
std::vector<anim::Clip> animationClips(BuildContext& ctx, int ai,
                                       const std::vector<HumanoidGroup>& groups,
                                       const std::vector<Humanoid>& humanoids) {
  const tinygltf::Animation& a = ctx.src.model->animations[ai];
  std::vector<anim::Clip> clips(groups.size());
  double duration = animationDuration(ctx.src, a);
  for (std::size_t ci = 0; ci < a.channels.size(); ++ci) {
    const tinygltf::AnimationChannel& ch = a.channels[ci];
    const std::string ptr = pointer("animations", ai, "channels") + "/" + std::to_string(ci);
    if (ch.target_path == "weights") continue;  // morph targets are not read
    if (ch.sampler < 0 || ch.sampler >= static_cast<int>(a.samplers.size())) {
      ctx.src.error("gltf-index", ptr + "/sampler", "sampler does not exist");
      continue;
    }
    std::size_t gi = 0;
    while (gi < groups.size() && !groups[gi].jointOfNode.count(ch.target_node)) ++gi;
    if (gi == groups.size()) {
      if (ch.target_node >= 0 && ch.target_node < static_cast<int>(ctx.graph.parent.size()))
        ctx.src.warning("gltf-animation-not-joint", ptr + "/target/node",
                        "animates node " + std::to_string(ch.target_node) +
                            ", which is no joint of a humanoid; not read");
      continue;
    }
    const bool rotation = ch.target_path == "rotation";
    Samples s;
    if (!readSamples(ctx.src, ai, a.samplers[ch.sampler], rotation ? 4 : 3, s)) continue;
    if (s.interpolation == "CUBICSPLINE") s = resampleCubic(s, rotation);
    if (duration <= 0) duration = s.times.back();
    const int jointIndex = humanoidJointOf(humanoids[gi], ctx.jointNodes[ch.target_node]);
    if (jointIndex < 0) continue;
    anim::Track t =
        channelTrack(jointRest(ctx.src, ctx.graph, ch.target_node), ch.target_path, s, duration);
    t.index = jointIndex;
    t.targetName = humanoids[gi].joints[jointIndex].name;
    clips[gi].tracks.push_back(std::move(t));
  }
  for (anim::Clip& c : clips) {
    c.name = a.name.empty() ? "animation" + std::to_string(ai) : a.name;
    c.source = "TimeSensor";
    c.timing.cycleInterval = duration > 0 ? duration : 1;
    // glTF animations are alternatives, an X3D scene plays every running TimeSensor at once: the
    // first loops from the start, the others wait (loop FALSE, finished before the file loads)
    // until a browser's script or sensor starts them; `--clip` samples any of them.
    c.timing.loop = ai == 0;
    readTimingExtras(a.extras, c.timing);
  }
  return clips;
}

}  // namespace

void addAnimations(BuildContext& ctx, const std::vector<HumanoidGroup>& groups) {
  if (ctx.src.model->animations.empty() || groups.empty()) return;
  Result<std::vector<Humanoid>> built = buildHumanoids(ctx.scene);
  if (built.value.size() != groups.size()) return;
  for (int ai = 0; ai < static_cast<int>(ctx.src.model->animations.size()); ++ai) {
    std::vector<anim::Clip> clips = animationClips(ctx, ai, groups, built.value);
    for (std::size_t gi = 0; gi < clips.size(); ++gi)
      if (!clips[gi].tracks.empty())
        anim::addClipAsInterpolators(ctx.scene, built.value[gi], clips[gi], *ctx.src.diags);
  }
}

}  // namespace hanim::gltf::detail
