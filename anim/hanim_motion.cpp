#include "anim/hanim_motion.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <unordered_set>

#include "hanim/name_mapping.h"
#include "parser/ascii.h"
#include "parser/node_table.h"

namespace hanim::anim {
namespace {

using parser::FieldType;
using parser::FieldValue;

constexpr std::string_view kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                              "Xrotation", "Yrotation", "Zrotation",
                                              "Xscale",    "Yscale",    "Zscale"};

using parser::equalsIgnoreAsciiCase;

// Tokens separated by blanks and commas.
std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  auto sep = [](char c) { return c == ',' || std::isspace(static_cast<unsigned char>(c)); };
  while (i < s.size()) {
    while (i < s.size() && sep(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !sep(s[j])) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool isCount(std::string_view t) {
  return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string stringOf(const parser::Node& n, std::string_view name) {
  const parser::Field* f = n.field(name);
  if (!f) return {};
  std::string s;
  for (const std::string& part : f->value.strings) s += (s.empty() ? "" : " ") + part;
  return s;
}

double numberOf(const parser::Node& n, std::string_view name, double fallback) {
  const parser::Field* f = n.field(name);
  return f && !f->value.numbers.empty() ? f->value.numbers[0] : fallback;
}

Quat axisRotation(int axis, double degrees) {
  return Quat(Eigen::AngleAxisd(degrees * (std::numbers::pi / 180.0), Vec3::Unit(axis)));
}

parser::Field makeField(std::string name, FieldType type) {
  parser::Field f;
  f.name = std::move(name);
  f.value.type = type;
  return f;
}

}  // namespace

MotionChannel motionChannelFromName(std::string_view name) {
  for (int i = 0; i < 9; ++i)
    if (equalsIgnoreAsciiCase(name, kChannelNames[i])) return static_cast<MotionChannel>(i);
  return MotionChannel::Unknown;
}

std::string_view motionChannelName(MotionChannel c) {
  const int i = static_cast<int>(c);
  return i < 9 ? kChannelNames[i] : std::string_view();
}

std::vector<std::string> splitMotionJoints(std::string_view text) {
  std::vector<std::string> out;
  for (std::string_view t : tokens(text)) out.emplace_back(t);
  return out;
}

void parseMotionChannels(std::string_view text, HAnimMotion& m, const std::string& file,
                         parser::SourceLoc loc, parser::Diagnostics& diags) {
  m.groupStart.assign(1, 0);
  m.channels.clear();
  m.channelNames.clear();
  std::vector<long> declared;  // the count written before each group
  for (std::string_view t : tokens(text)) {
    if (isCount(t)) {
      if (declared.size() > 0 || !m.channels.empty())
        m.groupStart.push_back(static_cast<std::uint32_t>(m.channels.size()));
      declared.push_back(std::stol(std::string(t.substr(0, 9))));
      continue;
    }
    if (declared.empty()) declared.push_back(-1);  // names before any count: one group
    const MotionChannel c = motionChannelFromName(t);
    if (c == MotionChannel::Unknown)
      diags.warning("motion-unknown-channel", file, loc,
                    "HAnimMotion channel '" + std::string(t) +
                        "' is not a position, rotation or scale channel; its values are ignored");
    m.channels.push_back(c);
    m.channelNames.emplace_back(t);
  }
  if (!declared.empty()) m.groupStart.push_back(static_cast<std::uint32_t>(m.channels.size()));
  for (std::size_t g = 0; g < declared.size() && g + 1 < m.groupStart.size(); ++g) {
    const long have = m.groupStart[g + 1] - m.groupStart[g];
    if (declared[g] >= 0 && declared[g] != have)
      diags.warning("motion-channel-count", file, loc,
                    "HAnimMotion channel group " + std::to_string(g + 1) + " declares " +
                        std::to_string(declared[g]) + " channels but names " +
                        std::to_string(have) + "; the names are used");
  }
}

HAnimMotion readMotion(const parser::Node& node, const std::string& file,
                       parser::Diagnostics& diags) {
  HAnimMotion m;
  m.def = node.def;
  m.loc = node.loc;
  m.name = stringOf(node, "name");
  m.description = stringOf(node, "description");
  m.joints = splitMotionJoints(stringOf(node, "joints"));
  parseMotionChannels(stringOf(node, "channels"), m, file, node.loc, diags);
  if (const parser::Field* f = node.field("values")) m.values = f->value.numbers;
  if (const parser::Field* f = node.field("channelsEnabled"))
    for (double v : f->value.numbers) m.channelsEnabled.push_back(v != 0);
  m.frameDuration = numberOf(node, "frameDuration", 0.1);
  m.frameIncrement = static_cast<int>(numberOf(node, "frameIncrement", 1));
  m.frameIndex = static_cast<int>(numberOf(node, "frameIndex", 0));
  m.startFrame = static_cast<int>(numberOf(node, "startFrame", 0));
  m.endFrame = static_cast<int>(numberOf(node, "endFrame", 0));
  m.loop = numberOf(node, "loop", 0) != 0;
  m.enabled = numberOf(node, "enabled", 1) != 0;
  m.loa = static_cast<int>(numberOf(node, "loa", -1));
  if (!m.channels.empty() && m.groupCount() != m.joints.size())
    diags.warning("motion-joint-count", file, node.loc,
                  "HAnimMotion has " + std::to_string(m.groupCount()) + " channel groups but " +
                      std::to_string(m.joints.size()) + " joints");
  if (!m.channels.empty() && m.values.size() % m.channels.size() != 0)
    diags.warning("motion-extra-values", file, node.loc,
                  "HAnimMotion values (" + std::to_string(m.values.size()) +
                      ") are not a whole number of frames of " + std::to_string(m.channels.size()) +
                      " channels; the rest is ignored");
  return m;
}

std::vector<MotionRef> motionsOf(const parser::Scene& scene, const Humanoid& h) {
  std::vector<MotionRef> out;
  std::unordered_set<const parser::Node*> taken;
  if (const parser::Node* hn = h.origin.node.get()) {
    std::vector<double> enabled;
    if (const parser::Field* f = hn->field("motionsEnabled")) enabled = f->value.numbers;
    if (const parser::Field* f = hn->field("motions"))
      for (std::size_t i = 0; i < f->value.nodes.size(); ++i) {
        const parser::NodePtr& n = f->value.nodes[i];
        if (!n || !taken.insert(n.get()).second) continue;
        out.push_back({n, i >= enabled.size() || enabled[i] != 0});
      }
  }
  // Motions other humanoids list are theirs.
  parser::forEachNode(scene.body, [&](const parser::NodePtr& n) {
    if (hanimKind(*n) != HAnimKind::Humanoid || n == h.origin.node) return;
    if (const parser::Field* f = n->field("motions"))
      for (const parser::NodePtr& m : f->value.nodes)
        if (m) taken.insert(m.get());
  });
  parser::forEachNode(scene.body, [&](const parser::NodePtr& n) {
    if (n->type == "HAnimMotion" && taken.insert(n.get()).second) out.push_back({n, true});
  });
  return out;
}

parser::NodePtr motionToNode(const HAnimMotion& m) {
  auto n = std::make_shared<parser::Node>();
  n->type = "HAnimMotion";
  n->def = m.def;
  n->info = parser::findNodeType("HAnimMotion");
  n->containerField = "motions";
  auto addString = [&](const char* name, const std::string& v) {
    if (v.empty()) return;
    parser::Field f = makeField(name, FieldType::SFString);
    f.value.strings.push_back(v);
    n->fields.push_back(std::move(f));
  };
  auto addNumber = [&](const char* name, FieldType type, double v, double dflt) {
    if (v == dflt) return;
    parser::Field f = makeField(name, type);
    f.value.numbers.push_back(v);
    n->fields.push_back(std::move(f));
  };
  addString("name", m.name);
  addString("description", m.description);
  std::string joints;
  for (const std::string& j : m.joints) joints += (joints.empty() ? "" : " ") + j;
  addString("joints", joints);
  std::string channels;
  for (std::size_t g = 0; g < m.groupCount(); ++g) {
    channels += (g ? " " : "") + std::to_string(m.groupStart[g + 1] - m.groupStart[g]);
    for (std::uint32_t c = m.groupStart[g]; c < m.groupStart[g + 1]; ++c) {
      std::string_view name = motionChannelName(m.channels[c]);
      channels +=
          " " + (c < m.channelNames.size() && name.empty() ? m.channelNames[c] : std::string(name));
    }
  }
  addString("channels", channels);
  if (!m.channelsEnabled.empty()) {
    parser::Field f = makeField("channelsEnabled", FieldType::MFBool);
    for (bool b : m.channelsEnabled) f.value.numbers.push_back(b ? 1 : 0);
    n->fields.push_back(std::move(f));
  }
  addNumber("frameDuration", FieldType::SFTime, m.frameDuration, 0.1);
  addNumber("frameIncrement", FieldType::SFInt32, m.frameIncrement, 1);
  addNumber("frameIndex", FieldType::SFInt32, m.frameIndex, 0);
  addNumber("startFrame", FieldType::SFInt32, m.startFrame, 0);
  addNumber("endFrame", FieldType::SFInt32, m.endFrame, 0);
  addNumber("loop", FieldType::SFBool, m.loop ? 1 : 0, 0);
  addNumber("enabled", FieldType::SFBool, m.enabled ? 1 : 0, 1);
  addNumber("loa", FieldType::SFInt32, m.loa, -1);
  if (!m.values.empty()) {
    parser::Field f = makeField("values", FieldType::MFFloat);
    f.value.numbers = m.values;
    n->fields.push_back(std::move(f));
  }
  return n;
}

Clip motionToClip(const HAnimMotion& m, const Humanoid& h, parser::Diagnostics& diags,
                  const std::string& file, bool enabledByHumanoid,
                  const MotionClipOptions& options) {
  Clip clip;
  clip.name = !m.name.empty() ? m.name : m.def;
  clip.source = "HAnimMotion";
  clip.loc = m.loc;
  clip.timing.loop = m.loop;
  clip.timing.enabled = m.enabled && enabledByHumanoid;
  const long frames = static_cast<long>(m.frameCount());
  if (frames == 0) {
    clip.timing.cycleInterval = 0;
    return clip;
  }
  // The frames played, in playing order.
  std::vector<long> order;
  const long first = std::clamp<long>(m.startFrame, 0, frames - 1);
  long last = m.endFrame > first && m.endFrame < frames ? m.endFrame : frames - 1;
  if (m.frameIncrement == 0) {
    order.push_back(std::clamp<long>(m.frameIndex, 0, frames - 1));
  } else {
    for (long f = first; f <= last; ++f) order.push_back(f);
    if (m.frameIncrement < 0) std::reverse(order.begin(), order.end());
  }
  const std::size_t count = order.size();
  const double step = std::abs(m.frameIncrement) > 0 ? std::abs(m.frameIncrement) : 1;
  clip.timing.cycleInterval =
      count > 1 ? static_cast<double>(count - 1) * m.frameDuration / step : m.frameDuration;
  std::vector<double> keys(count);
  for (std::size_t k = 0; k < count; ++k)
    keys[k] = count > 1 ? static_cast<double>(k) / static_cast<double>(count - 1) : 0.0;

  const std::string motionName = clip.name.empty() ? std::string("HAnimMotion") : clip.name;
  for (std::size_t g = 0; g < m.groupCount() && g < m.joints.size(); ++g) {
    const std::string& jname = m.joints[g];
    if (jname == "IGNORED") continue;
    if (g < m.channelsEnabled.size() && !m.channelsEnabled[g]) continue;
    int joint = h.findJoint(jname);
    if (joint < 0) {
      std::string_view standard = standardJointName(jname);
      if (!standard.empty()) joint = h.findJoint(standard);
    }
    if (joint < 0) {
      diags.warning("motion-unknown-joint", file, m.loc,
                    "HAnimMotion joint '" + jname + "' is not a joint of the humanoid");
      continue;
    }
    bool hasPos = false, hasRot = false, hasScale = false;
    for (std::uint32_t c = m.groupStart[g]; c < m.groupStart[g + 1]; ++c) {
      const int k = static_cast<int>(m.channels[c]);
      hasPos |= k < 3;
      hasRot |= k >= 3 && k < 6;
      hasScale |= k >= 6 && k < 9;
    }
    auto makeTrack = [&](ChannelField field) {
      Track t;
      t.target = ChannelTarget::Joint;
      t.index = joint;
      t.targetName = h.joints[joint].name;
      t.field = field;
      t.interpolation = options.interpolation;
      t.keys = keys;
      t.source = motionName + ":" + jname;
      return t;
    };
    Track pos = makeTrack(ChannelField::Translation), rot = makeTrack(ChannelField::Rotation),
          scl = makeTrack(ChannelField::Scale);
    for (long f : order) {
      Vec3 p = Vec3::Zero(), s = Vec3::Ones();
      Quat q = Quat::Identity();
      for (std::uint32_t c = m.groupStart[g]; c < m.groupStart[g + 1]; ++c) {
        const double v = m.value(static_cast<std::size_t>(f), c);
        const int k = static_cast<int>(m.channels[c]);
        if (k < 3)
          p[k] = v;
        else if (k < 6)
          q = q * axisRotation(k - 3, v);  // R_first · R_second · R_third
        else if (k < 9)
          s[k - 6] = v;
      }
      pos.vectors.push_back(p);
      rot.rotations.push_back(q.normalized());
      scl.vectors.push_back(s);
    }
    if (hasPos) clip.tracks.push_back(std::move(pos));
    if (hasRot) clip.tracks.push_back(std::move(rot));
    if (hasScale) clip.tracks.push_back(std::move(scl));
  }
  return clip;
}

}  // namespace hanim::anim
