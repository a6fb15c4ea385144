// Bone-name tables for glTF / VRM skeletons (gltf/bone_names.h). Every target is an H-Anim 2019
// joint name (ISO/IEC 19774-1:2019, reference/hanim-tables/hanim_joints.csv), and a body part
// maps to the same joint in every family, as anim/bvh_names.cpp decided for BVH:
//   hips / pelvis -> humanoid_root; the lowest spine bone -> vl5, the middle one -> vt10, the one
//   that carries the clavicles -> vt1 (Mixamo Spine / Spine1 / Spine2); neck -> vc4, a second
//   neck bone -> vc2; head -> skullbase; jaw -> temporomandibular; eye -> *_eyeball_joint;
//   clavicle (Blender "shoulder") -> *_sternoclavicular; upper arm -> *_shoulder; forearm ->
//   *_elbow; hand -> *_radiocarpal; thigh -> *_hip; shin / calf -> *_knee; foot -> *_talocrural;
//   toes / ball -> *_metatarsophalangeal_2; thumb metacarpal -> *_carpometacarpal_1, thumb
//   proximal phalanx -> *_metacarpophalangeal_1, thumb distal phalanx ->
//   *_carpal_interphalangeal_1; finger n = 2..5 (index .. little): metacarpal ->
//   *_carpometacarpal_n, proximal -> *_metacarpophalangeal_n, intermediate ->
//   *_carpal_proximal_interphalangeal_n, distal -> *_carpal_distal_interphalangeal_n.
#include "gltf/bone_names.h"

#include <algorithm>
#include <array>
#include <optional>
#include <unordered_set>

#include "hanim/name_mapping.h"
#include "parser/ascii.h"

namespace hanim::gltf {

namespace {

using parser::asciiLower;
using parser::equalsIgnoreAsciiCase;
using parser::startsWithIgnoreAsciiCase;

// ---- VRM humanoid bones ----------------------------------------------------------------------

struct VrmEntry {
  const char* v1;     // VRM 1.0 name (left side or centre; the right side is derived)
  const char* v0;     // VRM 0.x name
  const char* hanim;  // H-Anim 2019 joint
};

// VRM 1.0 (VRMC_vrm humanoid.humanBones) and VRM 0.x (VRM.humanoid.humanBones[].bone): the same
// bones except the thumb, whose 0.x Proximal / Intermediate / Distal are 1.0's Metacarpal /
// Proximal / Distal.
constexpr VrmEntry kVrmTable[] = {
    {"hips", "hips", "humanoid_root"},
    {"spine", "spine", "vl5"},
    {"chest", "chest", "vt10"},
    {"upperChest", "upperChest", "vt1"},
    {"neck", "neck", "vc4"},
    {"head", "head", "skullbase"},
    {"jaw", "jaw", "temporomandibular"},
    {"leftEye", "leftEye", "l_eyeball_joint"},
    {"leftUpperLeg", "leftUpperLeg", "l_hip"},
    {"leftLowerLeg", "leftLowerLeg", "l_knee"},
    {"leftFoot", "leftFoot", "l_talocrural"},
    {"leftToes", "leftToes", "l_metatarsophalangeal_2"},
    {"leftShoulder", "leftShoulder", "l_sternoclavicular"},
    {"leftUpperArm", "leftUpperArm", "l_shoulder"},
    {"leftLowerArm", "leftLowerArm", "l_elbow"},
    {"leftHand", "leftHand", "l_radiocarpal"},
    {"leftThumbMetacarpal", "leftThumbProximal", "l_carpometacarpal_1"},
    {"leftThumbProximal", "leftThumbIntermediate", "l_metacarpophalangeal_1"},
    {"leftThumbDistal", "leftThumbDistal", "l_carpal_interphalangeal_1"},
    {"leftIndexProximal", "leftIndexProximal", "l_metacarpophalangeal_2"},
    {"leftIndexIntermediate", "leftIndexIntermediate", "l_carpal_proximal_interphalangeal_2"},
    {"leftIndexDistal", "leftIndexDistal", "l_carpal_distal_interphalangeal_2"},
    {"leftMiddleProximal", "leftMiddleProximal", "l_metacarpophalangeal_3"},
    {"leftMiddleIntermediate", "leftMiddleIntermediate", "l_carpal_proximal_interphalangeal_3"},
    {"leftMiddleDistal", "leftMiddleDistal", "l_carpal_distal_interphalangeal_3"},
    {"leftRingProximal", "leftRingProximal", "l_metacarpophalangeal_4"},
    {"leftRingIntermediate", "leftRingIntermediate", "l_carpal_proximal_interphalangeal_4"},
    {"leftRingDistal", "leftRingDistal", "l_carpal_distal_interphalangeal_4"},
    {"leftLittleProximal", "leftLittleProximal", "l_metacarpophalangeal_5"},
    {"leftLittleIntermediate", "leftLittleIntermediate", "l_carpal_proximal_interphalangeal_5"},
    {"leftLittleDistal", "leftLittleDistal", "l_carpal_distal_interphalangeal_5"},
};

struct VrmExpanded {
  std::string v1, v0, hanim;
};

std::string mirrorVrm(const char* left) {
  std::string s = left;
  if (s.starts_with("left")) s.replace(0, 4, "right");
  return s;
}

const std::vector<VrmExpanded>& vrmTable() {
  static const std::vector<VrmExpanded> table = [] {
    std::vector<VrmExpanded> t;
    for (const VrmEntry& e : kVrmTable) {
      t.push_back({e.v1, e.v0, e.hanim});
      if (std::string_view(e.v1).starts_with("left")) {
        std::string h = e.hanim;
        h[0] = 'r';
        t.push_back({mirrorVrm(e.v1), mirrorVrm(e.v0), std::move(h)});
      }
    }
    return t;
  }();
  return table;
}

// ---- Descriptive names: Blender, Rigify, the Blender VRM add-on, Unreal ---------------------

enum class Layer : std::uint8_t { None, Def, Org };

struct Parsed {
  std::vector<std::string> words;  // lower case, without side, number, prefix and suffix
  int side = 0;                    // 0 none, 1 left, 2 right
  bool sideBySeparator = false;    // ".L", "_r", "L_" (not the "Left" of "LeftArm")
  int number = -1;                 // the trailing number token, -1 when none
  int digits = 0;                  // its digit count ("001" = 3: Blender's copy numbering)
  Layer layer = Layer::None;
  bool rejected = false;  // a non-deforming Rigify layer (MCH-, ...) or a copy ("hand.L.001")
  bool camel = false;     // written in camelCase without separators ("leftThumbProximal")
  bool unrealForm = false;
  std::string key() const {
    std::string k;
    for (const std::string& w : words) {
      if (!k.empty()) k += '_';
      k += w;
    }
    return k;
  }
};

bool isDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int sideWord(std::string_view w) {
  if (w == "l" || w == "left") return 1;
  if (w == "r" || w == "right") return 2;
  return 0;
}

Parsed parseDescriptive(std::string_view name) {
  Parsed p;
  name = anim::stripBvhNamePrefix(name);  // "Armature:hand.L", "Character1:LeftArm"
  bool suffix = false;
  constexpr std::string_view kArmature = "_Armature";  // Blender VRM exporter 1.x (Godette)
  if (name.size() > kArmature.size() &&
      equalsIgnoreAsciiCase(name.substr(name.size() - kArmature.size()), kArmature)) {
    name.remove_suffix(kArmature.size());
    suffix = true;
  }
  if (name.size() > 4 && (name[3] == '-' || name[3] == '_' || name[3] == '.')) {
    const std::string_view layer = name.substr(0, 3);
    if (equalsIgnoreAsciiCase(layer, "DEF")) {
      p.layer = Layer::Def;
    } else if (equalsIgnoreAsciiCase(layer, "ORG")) {
      p.layer = Layer::Org;
    } else if (equalsIgnoreAsciiCase(layer, "MCH") || equalsIgnoreAsciiCase(layer, "VIS") ||
               equalsIgnoreAsciiCase(layer, "WGT") || equalsIgnoreAsciiCase(layer, "TGT")) {
      p.rejected = true;  // Rigify mechanism / helper bones: they do not deform
      return p;
    }
    if (p.layer != Layer::None) name.remove_prefix(4);
  }

  // Tokens: split at . _ - space and at camelCase boundaries (a lower-case letter then an upper).
  std::vector<std::string> tokens;
  std::vector<bool> afterSeparator;  // the token started after a separator or at the start
  bool separators = false, camelSplit = false, pendingSep = true;
  std::string cur;
  auto flush = [&](bool sepNext) {
    if (!cur.empty()) {
      tokens.push_back(cur);
      cur.clear();
    }
    pendingSep = sepNext;
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '.' || c == '_' || c == '-' || c == ' ') {
      separators = true;
      flush(true);
      continue;
    }
    if (c >= 'A' && c <= 'Z' && i > 0 && name[i - 1] >= 'a' && name[i - 1] <= 'z') {
      camelSplit = true;
      flush(false);
    }
    if (cur.empty()) afterSeparator.push_back(pendingSep);
    cur += asciiLower(c);
  }
  flush(true);
  if (tokens.empty()) {
    p.rejected = true;
    return p;
  }
  p.camel = camelSplit && !separators;
  p.unrealForm =
      !suffix && p.layer == Layer::None && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      });

  // Side: the first or the last token; a number may follow the last one ("upper_arm.L.001", a
  // copy or a Rigify twist segment: rejected) or precede it ("thumb.01.L", "Finger.001.l").
  std::size_t first = 0, last = tokens.size();  // the words are tokens[first, last)
  bool trailingNumberAfterSide = false;
  if (tokens.size() >= 2 && sideWord(tokens[0]) != 0) {
    p.side = sideWord(tokens[0]);
    p.sideBySeparator = tokens[0].size() == 1 || (tokens.size() > 1 && afterSeparator[1]);
    first = 1;
  } else if (tokens.size() >= 2 && sideWord(tokens.back()) != 0) {
    p.side = sideWord(tokens.back());
    p.sideBySeparator = afterSeparator.back();
    last = tokens.size() - 1;
  } else if (tokens.size() >= 3 && isDigits(tokens.back()) &&
             sideWord(tokens[tokens.size() - 2]) != 0) {
    p.side = sideWord(tokens[tokens.size() - 2]);
    p.sideBySeparator = true;
    trailingNumberAfterSide = true;
  }
  if (trailingNumberAfterSide) {
    p.rejected = true;
    return p;
  }
  if (last - first >= 2 && isDigits(tokens[last - 1])) {
    if (tokens[last - 1].size() > 3) {
      p.rejected = true;
      return p;
    }
    p.number = std::stoi(tokens[last - 1]);
    p.digits = static_cast<int>(tokens[last - 1].size());
    --last;
  }
  for (std::size_t i = first; i < last; ++i) {
    if (isDigits(tokens[i])) {  // a number inside the name: not a form we know
      p.rejected = true;
      return p;
    }
    p.words.push_back(tokens[i]);
  }
  if (p.words.empty()) p.rejected = true;
  return p;
}

// What the whole skeleton tells about ambiguous names; -1 = unknown (use the name's default).
struct NameContext {
  int spineIsPelvis = -1;  // Rigify: "spine" is the pelvis and spine.001 the lowest spine bone
  int unreal5Spine = -1;   // UE5 mannequin: spine_01 .. spine_05 (UE4: spine_01 .. spine_03)
  int thumbVrm1 = -1;      // thumb "proximal" is VRM 1.0's (the proximal phalanx), not 0.x's
  anim::BvhNaming bvh = anim::BvhNaming::Generic;
  bool bvhFirst = false;  // the skeleton is BVH-style: the BVH table goes before Blender / Unreal
};

constexpr std::array<std::string_view, 7> kRigifySpine = {"humanoid_root", "vl5", "vt10",     "vt1",
                                                          "vc4",           "vc2", "skullbase"};
constexpr std::array<std::string_view, 3> kUe4Spine = {"vl5", "vt10", "vt1"};
constexpr std::array<std::string_view, 5> kUe5Spine = {"vl5", "vl1", "vt10", "vt6", "vt1"};

struct Word {
  std::string_view key;
  std::string_view joint;  // sided words: without the l_ / r_ prefix
};
// Centre bones: the name must have no side and no number.
constexpr Word kCentre[] = {
    {"hips", "humanoid_root"}, {"hip", "humanoid_root"}, {"pelvis", "humanoid_root"},
    {"chest", "vt10"},         {"upper_chest", "vt1"},   {"upperchest", "vt1"},
    {"tummy", "vl5"},          {"head", "skullbase"},    {"jaw", "temporomandibular"},
};
// Sided bones: the name must have a side and no number.
constexpr Word kSided[] = {
    {"eye", "eyeball_joint"},
    {"shoulder", "sternoclavicular"},  // Blender / Rigify / VRM add-on: the clavicle bone
    {"clavicle", "sternoclavicular"},
    {"collar", "sternoclavicular"},
    {"upper_arm", "shoulder"},
    {"upperarm", "shoulder"},
    {"arm", "shoulder"},
    {"forearm", "elbow"},
    {"fore_arm", "elbow"},
    {"lower_arm", "elbow"},
    {"lowerarm", "elbow"},
    {"elbow", "elbow"},
    {"hand", "radiocarpal"},
    {"wrist", "radiocarpal"},
    {"thigh", "hip"},
    {"upper_leg", "hip"},
    {"upperleg", "hip"},
    {"up_leg", "hip"},
    {"upleg", "hip"},
    {"hip", "hip"},
    {"shin", "knee"},
    {"calf", "knee"},
    {"lower_leg", "knee"},
    {"lowerleg", "knee"},
    {"leg", "knee"},
    {"knee", "knee"},
    {"foot", "talocrural"},
    {"ankle", "talocrural"},
    {"toe", "metatarsophalangeal_2"},
    {"toes", "metatarsophalangeal_2"},
    {"toe_base", "metatarsophalangeal_2"},
    {"toebase", "metatarsophalangeal_2"},
    {"ball", "metatarsophalangeal_2"},
};
// Words only the Unreal mannequin uses, for labelling.
constexpr std::array<std::string_view, 5> kUnrealWords = {"clavicle", "upperarm", "lowerarm",
                                                          "calf", "ball"};

int fingerNumber(std::string_view w) {
  if (w == "thumb") return 1;
  if (w == "index") return 2;
  if (w == "middle") return 3;
  if (w == "ring") return 4;
  if (w == "pinky" || w == "little") return 5;
  return 0;
}

// Position in a numbered chain: 0 for the first bone. Blender numbers copies with three digits
// (spine, spine.001, ...: the bare name is the first); "thumb.01", "spine_01" count from 1.
int chainPosition(const Parsed& p) {
  if (p.number < 0) return 0;
  return p.digits == 3 ? p.number : p.number - 1;
}

std::string sided(int side, std::string_view joint) {
  return std::string(side == 2 ? "r_" : "l_") + std::string(joint);
}

std::string fingerJoint(const Parsed& p, const NameContext& ctx) {
  std::vector<std::string> w = p.words;
  if (w.size() >= 2 && w[0] == "f") w.erase(w.begin());  // Rigify f_index.01.L
  std::erase(w, std::string("finger"));                  // "index_finger"
  if (w.empty() || w.size() > 2) return {};
  const int finger = fingerNumber(w[0]);
  if (finger == 0) return {};
  int pos = chainPosition(p);
  if (w.size() == 2) {
    if (p.number >= 0) return {};
    const std::string& where = w[1];
    if (where == "metacarpal") {
      if (finger != 1) return sided(p.side, "carpometacarpal_" + std::to_string(finger));
      pos = 0;
    } else if (where == "proximal") {
      // The Blender VRM add-on keeps the 0.x spelling (thumb_proximal = the metacarpal, as in
      // debug_robot.vrm); a VRM 1.0 bone name used as a node name ("leftThumbProximal", as in
      // VRMA files) means the proximal phalanx.
      const bool vrm1 = ctx.thumbVrm1 == 1 || (ctx.thumbVrm1 == -1 && p.camel);
      pos = finger == 1 && vrm1 ? 1 : 0;
    } else if (where == "intermediate") {
      pos = 1;
    } else if (where == "distal") {
      pos = 2;
    } else {
      return {};
    }
  }
  if (pos < 0 || pos > 2) return {};
  if (finger == 1) {
    static constexpr std::array<std::string_view, 3> kThumb = {
        "carpometacarpal_1", "metacarpophalangeal_1", "carpal_interphalangeal_1"};
    return sided(p.side, kThumb[pos]);
  }
  static constexpr std::array<std::string_view, 3> kFinger = {
      "metacarpophalangeal_", "carpal_proximal_interphalangeal_", "carpal_distal_interphalangeal_"};
  return sided(p.side, std::string(kFinger[pos]) + std::to_string(finger));
}

std::string spineJoint(const Parsed& p, const NameContext& ctx) {
  if (p.number < 0 || (p.digits == 3 && p.number == 0)) {
    const bool pelvis =
        ctx.spineIsPelvis == 1 || (ctx.spineIsPelvis == -1 && p.layer != Layer::None);
    return pelvis ? "humanoid_root" : "vl5";
  }
  if (p.digits == 3) {  // Blender numbering: Rigify's spine.001 .. spine.006
    if (ctx.spineIsPelvis != 0)
      return p.number < static_cast<int>(kRigifySpine.size()) ? std::string(kRigifySpine[p.number])
                                                              : std::string();
    // A hips bone above "spine": spine.001 / spine.002 are the upper spine bones.
    return p.number == 1 ? "vt10" : p.number == 2 ? "vt1" : "";
  }
  const bool ue5 = ctx.unreal5Spine == 1 || (ctx.unreal5Spine == -1 && p.number >= 4);
  const int i = p.number - 1;
  if (ue5) return i >= 0 && i < 5 ? std::string(kUe5Spine[i]) : std::string();
  return i >= 0 && i < 3 ? std::string(kUe4Spine[i]) : std::string();
}

// The joint of a descriptive name, or empty.
std::string descriptiveJoint(const Parsed& p, const NameContext& ctx) {
  if (p.rejected) return {};
  const std::string key = p.key();
  if (p.side == 0) {
    if (key == "spine") return spineJoint(p, ctx);
    if (key == "neck") {
      const int pos = chainPosition(p);
      return pos == 0 ? "vc4" : pos == 1 ? "vc2" : "";
    }
    if (p.number >= 0) return {};
    for (const Word& w : kCentre)
      if (w.key == key) return std::string(w.joint);
    return {};
  }
  if (std::string f = fingerJoint(p, ctx); !f.empty()) return f;
  if (p.words.size() == 1 && p.words[0] == "palm" && p.number >= 1 && p.digits <= 2 &&
      p.number <= 4)  // Rigify palm.01 .. palm.04: the index .. little metacarpals
    return sided(p.side, "carpometacarpal_" + std::to_string(p.number + 1));
  if (p.number >= 0) return {};
  for (const Word& w : kSided)
    if (w.key == key) return sided(p.side, w.joint);
  return {};
}

bool looksUnreal(const Parsed& p) {
  if (!p.unrealForm) return false;
  if (p.digits == 2 || (p.side != 0 && p.sideBySeparator)) return true;
  for (const std::string& w : p.words)
    if (std::find(kUnrealWords.begin(), kUnrealWords.end(), w) != kUnrealWords.end()) return true;
  return false;
}

// "mixamorig:", "mixamorig1:", "mixamorig_" (Blender), "mixamorig" (three.js strips ':').
std::optional<std::string_view> mixamoRest(std::string_view name) {
  constexpr std::string_view kPrefix = "mixamorig";
  if (!startsWithIgnoreAsciiCase(name, kPrefix)) return std::nullopt;
  std::size_t i = kPrefix.size();
  while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
  if (i < name.size() && (name[i] == ':' || name[i] == '_')) ++i;
  if (i >= name.size()) return std::nullopt;
  return name.substr(i);
}

struct Candidate {
  BoneNameMatch match;
  bool weak = false;     // Rigify ORG- bones: DEF- bones of the same part go first
  bool decided = false;  // a family knows the name (even when it maps to nothing)
};

Candidate fromHAnim(std::string_view name) {
  Candidate c;
  const NameMatch m = matchJointName(name);
  if (m.kind == NameMatchKind::CourseNonStandard) {
    c.decided = true;  // CUISSE: a known course joint with no standard name
  } else if (m.found()) {
    c.match = {std::string(m.standard), BoneNameSource::HAnim, std::string(name)};
    c.decided = true;
  }
  return c;
}

Candidate fromBvh(std::string_view name, anim::BvhNaming naming, BoneNameSource source) {
  Candidate c;
  if (!anim::bvhJointIsKnown(name, naming)) return c;
  c.decided = true;
  const std::string_view h = anim::hanimJointForBvh(name, naming);
  if (!h.empty()) c.match = {std::string(h), source, std::string(name)};
  return c;
}

Candidate fromDescriptive(std::string_view name, std::string_view text, const NameContext& ctx,
                          BoneNameSource source) {
  Candidate c;
  const Parsed p = parseDescriptive(text);
  std::string j = descriptiveJoint(p, ctx);
  if (j.empty()) return c;
  c.decided = true;
  if (source == BoneNameSource::None)
    source = looksUnreal(p) ? BoneNameSource::Unreal : BoneNameSource::Blender;
  c.match = {std::move(j), source, std::string(name)};
  c.weak = p.layer == Layer::Org;
  return c;
}

// The name-based lookup, in this order (the first family that knows the name decides):
//  1. H-Anim (2019 names, 1.1 / X3DUOM aliases, prefixed names, course names): these are exact
//     vocabularies, so they cannot be taken for another family's name; "root", "Hips", "head"
//     are not H-Anim names and fall through.
//  2. Mixamo, only with the mixamorig prefix (the rest looked up in the Mixamo BVH table; a rest
//     that table does not know goes through step 3, still labelled Mixamo).
//  3. (BVH-style skeletons only: the BVH table of the guessed family.)
//  4. Blender / Rigify / VRM add-on / Unreal descriptive names: one parser (side, number,
//     layer prefix, exporter suffix) and one vocabulary, labelled Unreal when the name is in
//     the mannequin's form (lower case, '_', "_l" / "_r" or "_01"), Blender otherwise.
//  5. The BVH table of the guessed family (Generic without context).
Candidate matchCandidate(std::string_view name, const NameContext& ctx) {
  if (Candidate c = fromHAnim(name); c.decided) return c;
  if (std::optional<std::string_view> rest = mixamoRest(name)) {
    if (Candidate c = fromBvh(*rest, anim::BvhNaming::Mixamo, BoneNameSource::Mixamo); c.decided) {
      c.match.from = std::string(name);
      return c;
    }
    return fromDescriptive(name, *rest, ctx, BoneNameSource::Mixamo);
  }
  if (ctx.bvhFirst)
    if (Candidate c = fromBvh(name, ctx.bvh, BoneNameSource::Bvh); c.decided) return c;
  if (Candidate c = fromDescriptive(name, name, ctx, BoneNameSource::None); c.decided) return c;
  return fromBvh(name, ctx.bvh, BoneNameSource::Bvh);
}

NameContext skeletonContext(const std::vector<std::string>& names) {
  NameContext ctx;
  bool hips = false, rigify = false, sideSeparators = false;
  for (const std::string& n : names) {
    if (mixamoRest(n)) continue;
    const Parsed p = parseDescriptive(n);
    if (p.sideBySeparator) sideSeparators = true;
    if (p.rejected) continue;
    const std::string key = p.key();
    if (p.side == 0 && p.number < 0 && (key == "hips" || key == "hip" || key == "pelvis"))
      hips = true;
    if (p.layer != Layer::None || (key == "spine" && p.digits == 3)) rigify = true;
    if (key == "spine" && p.digits >= 1 && p.digits <= 2 && p.number >= 4) ctx.unreal5Spine = 1;
    if (p.side != 0) {
      std::vector<std::string> w = p.words;
      if (!w.empty() && w[0] == "f") w.erase(w.begin());
      if (w.size() == 2 && w[0] == "thumb" && w[1] == "metacarpal") ctx.thumbVrm1 = 1;
      if (w.size() == 2 && w[0] == "thumb" && w[1] == "intermediate" && ctx.thumbVrm1 != 1)
        ctx.thumbVrm1 = 0;
    }
  }
  if (ctx.unreal5Spine == -1) ctx.unreal5Spine = 0;
  ctx.spineIsPelvis = hips ? 0 : rigify ? 1 : -1;
  ctx.bvh = anim::guessBvhNaming(names);
  // BVH-style: two names that only the guessed family uses (one is not enough: VRM bone names
  // used as node names include "chest", a Biovision marker), and no ".L" / "_r" sides.
  int markers = 0;
  if (ctx.bvh != anim::BvhNaming::Generic)
    for (const std::string& n : names)
      if (!mixamoRest(n) && anim::guessBvhNaming({n}) == ctx.bvh) ++markers;
  ctx.bvhFirst = markers >= 2 && !sideSeparators;
  return ctx;
}

}  // namespace

std::string_view boneNameSourceName(BoneNameSource s) {
  switch (s) {
    case BoneNameSource::None:
      return "none";
    case BoneNameSource::User:
      return "user";
    case BoneNameSource::Vrm:
      return "vrm";
    case BoneNameSource::HAnim:
      return "hanim";
    case BoneNameSource::Mixamo:
      return "mixamo";
    case BoneNameSource::Blender:
      return "blender";
    case BoneNameSource::Unreal:
      return "unreal";
    case BoneNameSource::Shape:
      return "shape";
    case BoneNameSource::Bvh:
      return "bvh";
  }
  return "none";
}

std::string_view hanimJointForVrmBone(std::string_view vrmBone, int vrmMajor) {
  const bool v1 = vrmMajor >= 1;
  // The file's own version first; then the other spelling, which only adds the names that
  // version lacks (0.x ThumbIntermediate, 1.0 ThumbMetacarpal), so nothing is misread.
  for (int pass = 0; pass < 2; ++pass) {
    const bool useV1 = pass == 0 ? v1 : !v1;
    for (const VrmExpanded& e : vrmTable())
      if (equalsIgnoreAsciiCase(useV1 ? e.v1 : e.v0, vrmBone)) return e.hanim;
  }
  return {};
}

std::string_view vrmBoneForHanimJoint(std::string_view hanimJoint) {
  for (const VrmExpanded& e : vrmTable())
    if (e.hanim == hanimJoint) return e.v1;
  return {};
}

std::string_view vrm0BoneForHanimJoint(std::string_view hanimJoint) {
  for (const VrmExpanded& e : vrmTable())
    if (e.hanim == hanimJoint) return e.v0;
  return {};
}

const std::vector<std::string_view>& requiredVrmBones() {
  static const std::vector<std::string_view> bones = {
      "hips",         "spine",         "head",          "leftUpperLeg",  "leftLowerLeg",
      "leftFoot",     "rightUpperLeg", "rightLowerLeg", "rightFoot",     "leftUpperArm",
      "leftLowerArm", "leftHand",      "rightUpperArm", "rightLowerArm", "rightHand"};
  return bones;
}

BoneNameMatch matchBoneName(std::string_view nodeName) {
  return matchCandidate(nodeName, NameContext{}).match;
}

std::vector<BoneNameMatch> mapSkeletonNames(const std::vector<std::string>& names,
                                            const std::vector<int>& /*parents*/,
                                            const std::vector<std::string>& vrmBones, int vrmMajor,
                                            const anim::BvhNameMap* user) {
  const std::size_t n = names.size();
  std::vector<BoneNameMatch> out(n);
  std::vector<bool> settled(n, false);  // the user table or the VRM bone decided
  std::unordered_set<std::string> used;

  // 1. The user's table and the VRM bones, in `names` order.
  for (std::size_t i = 0; i < n; ++i) {
    BoneNameMatch m;
    if (const std::string* mine = user ? user->find(names[i]) : nullptr) {
      settled[i] = true;  // an empty entry: the user says the joint has no counterpart
      if (!mine->empty()) {
        const std::string_view standard = standardJointName(*mine);
        m = {standard.empty() ? *mine : std::string(standard), BoneNameSource::User, names[i]};
      }
    } else if (i < vrmBones.size() && !vrmBones[i].empty()) {
      const std::string_view h = hanimJointForVrmBone(vrmBones[i], vrmMajor);
      if (!h.empty()) {
        settled[i] = true;
        m = {std::string(h), BoneNameSource::Vrm, vrmBones[i]};
      }
    }
    if (!m.standard.empty() && used.insert(m.standard).second) out[i] = std::move(m);
  }

  // 2. The names of the other joints, in `names` order, except that Rigify ORG- bones come
  // after every other (a Rigify export holding both layers: the DEF- bones carry the skin).
  // `parents` is not needed: names are matched one by one, the skeleton giving only context.
  const NameContext ctx = skeletonContext(names);
  std::vector<Candidate> cands(n);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (settled[i]) continue;
    cands[i] = matchCandidate(names[i], ctx);
    if (!cands[i].match.standard.empty()) order.push_back(i);
  }
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return !cands[i].weak; });
  for (std::size_t i : order)
    if (used.insert(cands[i].match.standard).second) out[i] = std::move(cands[i].match);
  return out;
}

}  // namespace hanim::gltf
