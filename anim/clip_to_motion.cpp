// clipToMotion and addMotionToHumanoid (declared in anim/clip_write.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_set>

#include "anim/clip_write.h"
#include "anim/sample.h"
#include "hanim/name_mapping.h"

namespace hanim::anim {
namespace clip_motion_detail {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// Angles (a, b, c) in radians with R = Rz(a)·Rx(b)·Ry(c), b in [−π/2, π/2].
// Rz·Rx·Ry has third row (−cos b sin c, sin b, cos b cos c) and second column
// (−sin a cos b, cos a cos b, sin b).
Vec3 zxyAngles(const Quat& q) {
  const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
  const double b = std::asin(std::clamp(m(2, 1), -1.0, 1.0));
  double a, c;
  if (std::abs(m(2, 1)) < 1 - 1e-12) {
    a = std::atan2(-m(0, 1), m(1, 1));
    c = std::atan2(-m(2, 0), m(2, 2));
  } else {  // gimbal lock: R = Rz(a)·Rx(±π/2)·Ry(c) only fixes a ± c; put it all in a
    c = 0;
    a = std::atan2(m(1, 0), m(0, 0));
  }
  return {a, b, c};
}

// `v` plus the multiple of 360 that brings it nearest to `previous`.
double unwrapDegrees(double v, double previous) {
  return v + 360.0 * std::round((previous - v) / 360.0);
}

bool spellableJointName(const std::string& name) {
  return !name.empty() && name.find_first_of(" \t\r\n,") == std::string::npos;
}

// Per joint, the last track into each field (sampleClipAtFraction lets later tracks win).
struct JointTracks {
  int joint = -1;
  const Track* translation = nullptr;
  const Track* rotation = nullptr;
  const Track* scale = nullptr;
};

}  // namespace clip_motion_detail

HAnimMotion clipToMotion(const Clip& clip, const Humanoid& h, const MotionSampling& sampling,
                         parser::Diagnostics& diags) {
  using namespace clip_motion_detail;
  HAnimMotion m;
  m.name = clip.name;
  m.def = defIdentifier(clip.name.empty() ? std::string("HAnimMotion") : clip.name);
  m.loop = clip.timing.loop;
  m.enabled = clip.timing.enabled;
  m.loc = clip.loc;
  const std::string file;
  if (clip.timing.startTime != 0 || clip.timing.stopTime != 0)
    diags.warning(
        "motion-write-timing", file, clip.loc,
        "clip '" + clip.name + "': HAnimMotion has no startTime / stopTime; they are not written");

  std::vector<JointTracks> joints;
  for (const Track& t : clip.tracks) {
    if (t.target != ChannelTarget::Joint) {
      diags.warning("motion-write-non-joint", file, clip.loc,
                    "clip '" + clip.name + "': HAnimMotion drives joints only; the " +
                        std::string(channelTargetName(t.target)) + " '" + t.targetName + "' " +
                        std::string(channelFieldName(t.field)) + " track is not written");
      continue;
    }
    if (t.index < 0 || t.index >= h.jointCount() || t.keys.empty()) continue;
    auto it = std::find_if(joints.begin(), joints.end(),
                           [&](const JointTracks& j) { return j.joint == t.index; });
    if (it == joints.end()) {
      joints.push_back({t.index});
      it = joints.end() - 1;
    }
    (t.field == ChannelField::Rotation      ? it->rotation
     : t.field == ChannelField::Translation ? it->translation
                                            : it->scale) = &t;
  }
  std::sort(joints.begin(), joints.end(),
            [](const JointTracks& a, const JointTracks& b) { return a.joint < b.joint; });

  // The channel layout.
  std::vector<const JointTracks*> used;
  m.groupStart.assign(1, 0);
  for (const JointTracks& jt : joints) {
    const Joint& joint = h.joints[jt.joint];
    std::string name = joint.name;
    if (!spellableJointName(name)) name = joint.standardName;
    if (!spellableJointName(name)) {
      diags.warning("motion-write-joint-name", file, joint.origin.loc,
                    "joint '" + joint.name +
                        "': its name cannot be written in HAnimMotion.joints (empty, or holds "
                        "blanks or commas); its tracks are not written");
      continue;
    }
    m.joints.push_back(name);
    auto add = [&](std::initializer_list<MotionChannel> cs) {
      for (MotionChannel c : cs) {
        m.channels.push_back(c);
        m.channelNames.emplace_back(motionChannelName(c));
      }
    };
    if (jt.translation)
      add({MotionChannel::Xposition, MotionChannel::Yposition, MotionChannel::Zposition});
    if (jt.rotation)
      add({MotionChannel::Zrotation, MotionChannel::Xrotation, MotionChannel::Yrotation});
    if (jt.scale) add({MotionChannel::Xscale, MotionChannel::Yscale, MotionChannel::Zscale});
    m.groupStart.push_back(static_cast<std::uint32_t>(m.channels.size()));
    used.push_back(&jt);
  }

  const double duration = clip.timing.cycleInterval;
  const double step = sampling.frameDuration > 0 ? sampling.frameDuration : 1.0 / 30.0;
  std::size_t frames = 2;
  const double maxFrames = static_cast<double>(std::max<std::size_t>(2, sampling.maxFrames));
  if (duration > 0 && std::isfinite(duration)) {
    const double wanted = std::round(duration / step) + 1;
    if (wanted > maxFrames)
      diags.warning("motion-write-frames", file, clip.loc,
                    "clip '" + clip.name + "': " + std::to_string(duration) + " s at " +
                        std::to_string(step) + " s per frame is more than " +
                        std::to_string(static_cast<std::size_t>(maxFrames)) +
                        " frames; that many are written");
    frames = static_cast<std::size_t>(std::clamp(wanted, 2.0, maxFrames));
  }
  m.frameDuration = duration > 0 ? duration / static_cast<double>(frames - 1) : step;
  m.endFrame = static_cast<int>(frames - 1);

  std::vector<Vec3> previous(used.size(), Vec3::Zero());
  m.values.reserve(frames * m.channels.size());
  for (std::size_t f = 0; f < frames; ++f) {
    // Frame f plays at fraction f / (frames − 1); a clip without duration is at 1 throughout.
    const double fraction =
        duration > 0 ? static_cast<double>(f) / static_cast<double>(frames - 1) : 1.0;
    for (std::size_t g = 0; g < used.size(); ++g) {
      const JointTracks& jt = *used[g];
      if (jt.translation) {
        const Vec3 p = sampleVector(*jt.translation, fraction);
        m.values.insert(m.values.end(), {p.x(), p.y(), p.z()});
      }
      if (jt.rotation) {
        Vec3 a = zxyAngles(sampleRotation(*jt.rotation, fraction)) * kDegrees;
        if (f > 0)
          for (int k = 0; k < 3; ++k) a[k] = unwrapDegrees(a[k], previous[g][k]);
        previous[g] = a;
        m.values.insert(m.values.end(), {a[0], a[1], a[2]});  // Z X Y
      }
      if (jt.scale) {
        const Vec3 s = sampleVector(*jt.scale, fraction);
        m.values.insert(m.values.end(), {s.x(), s.y(), s.z()});
      }
    }
  }
  return m;
}

std::string addMotionToHumanoid(parser::Scene& scene, const Humanoid& h, const HAnimMotion& m,
                                parser::Diagnostics& diags) {
  const parser::NodePtr& hn = h.origin.node;
  const std::string& file = scene.sourcePath;
  if (!hn) {
    diags.error("motion-write-no-humanoid", file, m.loc,
                "no humanoid node to hold the HAnimMotion '" + m.name + "'");
    return {};
  }
  if (scene.encoding == parser::Encoding::Vrml97 || hn->proto || hn->type != "HAnimHumanoid") {
    diags.error("motion-write-vrml97", file, hn->loc,
                "HAnimMotion '" + m.name + "' needs an X3D 4 HAnimHumanoid; the humanoid is a " +
                    hn->type + (hn->proto ? " PROTO instance" : " node") +
                    (scene.encoding == parser::Encoding::Vrml97 ? " in a VRML97 scene" : "") +
                    " (write the clip as interpolators instead)");
    return {};
  }
  parser::NodePtr node = motionToNode(m);
  node->def = uniqueDefName(scene, m.def.empty() ? std::string("HAnimMotion") : m.def);

  parser::Field* motions = hn->field("motions");
  if (!motions) {
    parser::Field f;
    f.name = "motions";
    f.value.type = parser::FieldType::MFNode;
    hn->fields.push_back(std::move(f));
    motions = &hn->fields.back();
  }
  motions->value.nodes.push_back(node);
  // (Adding motionsEnabled below may reallocate hn->fields: keep the count, not the pointer.)
  const std::size_t motionCount = motions->value.nodes.size();
  parser::Field* enabled = hn->field("motionsEnabled");
  if (!enabled) {
    parser::Field f;
    f.name = "motionsEnabled";
    f.value.type = parser::FieldType::MFBool;
    hn->fields.push_back(std::move(f));
    enabled = &hn->fields.back();
  }
  enabled->value.numbers.resize(motionCount - 1, 1.0);
  enabled->value.numbers.push_back(1.0);

  // X_ITE matches motion joints among the humanoid's `joints` field only.
  std::unordered_set<std::string> listed;
  if (const parser::Field* jf = hn->field("joints"))
    for (const parser::NodePtr& j : jf->value.nodes)
      if (j)
        if (const parser::Field* nf = j->field("name"); nf && !nf->value.strings.empty())
          listed.insert(nf->value.strings[0]);
  for (const std::string& j : m.joints)
    if (j != "IGNORED" && !listed.count(j))
      diags.warning("motion-write-joints-field", file, hn->loc,
                    "HAnimMotion '" + m.name + "' drives '" + j +
                        "', which the humanoid's joints field does not list; browsers that "
                        "match motion joints in that field (X_ITE) will not move it");

  double version = 0;
  try {
    version = std::stod(scene.version);
  } catch (...) {
  }
  if (version < 4.0) scene.version = "4.0";
  if (scene.profile != "Full") {
    auto c = std::find_if(scene.components.begin(), scene.components.end(),
                          [](const parser::Component& x) { return x.name == "HAnim"; });
    if (c == scene.components.end())
      scene.components.push_back({"HAnim", 2, {}});
    else if (c->level < 2)
      c->level = 2;
  }
  return node->def;
}

}  // namespace hanim::anim
