#include "anim/bvh_names.h"

#include <array>

#include "parser/ascii.h"

namespace hanim::anim {

namespace {

// Families an entry belongs to.
enum : std::uint8_t { kCmu = 1, kMixamo = 2, kBiovision = 4, kGeneric = 8, kAll = 15 };

struct Entry {
  std::uint8_t families;
  const char* bvh;    // left side or centre; the right side is derived (Left→Right, L→R)
  const char* hanim;  // "" = a known joint with no H-Anim counterpart
};

// The one table. Sources: the CMU clips (cmu_12_01_walk), the Mixamo / MotionBuilder rig, the
// Biovision-style mocapbank file; H-Anim names from ISO/IEC 19774-1:2019 (hanim_joints.csv).
constexpr Entry kTable[] = {
    // Legs and root: the same in every family.
    {kAll, "Hips", "humanoid_root"},
    {kAll, "LeftUpLeg", "l_hip"},
    {kAll, "LeftLeg", "l_knee"},
    {kAll, "LeftFoot", "l_talocrural"},
    {kAll, "LeftToeBase", "l_metatarsophalangeal_2"},
    {kAll, "LeftToe", "l_metatarsophalangeal_2"},
    {kAll, "LeftHip", "l_hip"},
    {kAll, "LeftKnee", "l_knee"},
    {kAll, "LeftAnkle", "l_talocrural"},
    // Arms.
    {kAll, "LeftCollar", "l_sternoclavicular"},
    {kCmu | kMixamo, "LeftShoulder", "l_sternoclavicular"},  // the clavicle
    {kBiovision, "LeftShoulder", "l_shoulder"},              // the upper arm
    {kAll, "LeftArm", "l_shoulder"},
    {kAll, "LeftForeArm", "l_elbow"},
    {kAll, "LeftElbow", "l_elbow"},
    {kAll, "LeftHand", "l_radiocarpal"},
    {kAll, "LeftWrist", "l_radiocarpal"},
    // Neck and head.
    {kAll, "Neck", "vc4"},
    {kCmu | kMixamo, "Neck1", "vc2"},
    {kAll, "Head", "skullbase"},
    // Spine: each family spreads it over different joints (lowest → vl5, top → vt1).
    {kCmu, "LowerBack", "vl5"},
    {kCmu, "Spine", "vt10"},
    {kCmu, "Spine1", "vt1"},
    {kMixamo, "Spine", "vl5"},
    {kMixamo, "Spine1", "vt10"},
    {kMixamo, "Spine2", "vt1"},
    {kGeneric, "Spine", "vl5"},
    {kBiovision, "Chest", "vl5"},
    {kBiovision, "Chest2", "vt10"},
    // CMU pelvis links (offset 0 from Hips, normally unrotated) and hand.
    {kCmu, "LHipJoint", ""},
    {kCmu, "LeftFingerBase", "l_carpometacarpal_2"},
    {kCmu | kMixamo | kGeneric, "LeftHandIndex1", "l_metacarpophalangeal_2"},
    {kCmu, "LThumb", "l_carpometacarpal_1"},
    // Mixamo fingers: 1 = the base joint, 4 = the end joint (no counterpart).
    {kMixamo, "LeftHandThumb1", "l_carpometacarpal_1"},
    {kMixamo, "LeftHandThumb2", "l_metacarpophalangeal_1"},
    {kMixamo, "LeftHandThumb3", "l_carpal_interphalangeal_1"},
    {kMixamo, "LeftHandThumb4", ""},
    {kMixamo, "LeftHandIndex2", "l_carpal_proximal_interphalangeal_2"},
    {kMixamo, "LeftHandIndex3", "l_carpal_distal_interphalangeal_2"},
    {kMixamo, "LeftHandIndex4", ""},
    {kMixamo, "LeftHandMiddle1", "l_metacarpophalangeal_3"},
    {kMixamo, "LeftHandMiddle2", "l_carpal_proximal_interphalangeal_3"},
    {kMixamo, "LeftHandMiddle3", "l_carpal_distal_interphalangeal_3"},
    {kMixamo, "LeftHandMiddle4", ""},
    {kMixamo, "LeftHandRing1", "l_metacarpophalangeal_4"},
    {kMixamo, "LeftHandRing2", "l_carpal_proximal_interphalangeal_4"},
    {kMixamo, "LeftHandRing3", "l_carpal_distal_interphalangeal_4"},
    {kMixamo, "LeftHandRing4", ""},
    {kMixamo, "LeftHandPinky1", "l_metacarpophalangeal_5"},
    {kMixamo, "LeftHandPinky2", "l_carpal_proximal_interphalangeal_5"},
    {kMixamo, "LeftHandPinky3", "l_carpal_distal_interphalangeal_5"},
    {kMixamo, "LeftHandPinky4", ""},
    {kMixamo, "LeftToe_End", ""},
    {kMixamo, "HeadTop_End", ""},
};

// Names that only one family uses, for guessing.
struct Marker {
  BvhNaming naming;
  const char* name;
};
constexpr Marker kMarkers[] = {
    {BvhNaming::Cmu, "LHipJoint"},
    {BvhNaming::Cmu, "RHipJoint"},
    {BvhNaming::Cmu, "LowerBack"},
    {BvhNaming::Cmu, "LeftFingerBase"},
    {BvhNaming::Cmu, "LThumb"},
    {BvhNaming::Mixamo, "Spine2"},
    {BvhNaming::Mixamo, "LeftHandThumb1"},
    {BvhNaming::Mixamo, "HeadTop_End"},
    {BvhNaming::Mixamo, "LeftToe_End"},
    {BvhNaming::Biovision, "Chest"},
    {BvhNaming::Biovision, "Chest2"},
    {BvhNaming::Biovision, "LeftCollar"},
    {BvhNaming::Biovision, "RightCollar"},
    {BvhNaming::Biovision, "LeftElbow"},
    {BvhNaming::Biovision, "LeftWrist"},
    {BvhNaming::Biovision, "LeftHip"},
};

using parser::equalsIgnoreAsciiCase;

using parser::startsWithIgnoreAsciiCase;

std::uint8_t familyBit(BvhNaming n) {
  switch (n) {
    case BvhNaming::Cmu:
      return kCmu;
    case BvhNaming::Mixamo:
      return kMixamo;
    case BvhNaming::Biovision:
      return kBiovision;
    case BvhNaming::Generic:
      return kGeneric;
  }
  return kGeneric;
}

struct Expanded {
  std::uint8_t families;
  std::string bvh, hanim;
};

// kTable plus its mirror image, built once so that lookups can return views into it.
const std::vector<Expanded>& expandedTable() {
  static const std::vector<Expanded> table = [] {
    std::vector<Expanded> t;
    for (const Entry& e : kTable) {
      t.push_back({e.families, e.bvh, e.hanim});
      std::string bvh = e.bvh, hanim = e.hanim;
      if (bvh.starts_with("Left"))
        bvh.replace(0, 4, "Right");
      else if (bvh.size() > 1 && bvh[0] == 'L' && bvh[1] >= 'A' && bvh[1] <= 'Z')
        bvh[0] = 'R';
      else
        continue;  // centre joint
      if (hanim.starts_with("l_")) hanim[0] = 'r';
      t.push_back({e.families, std::move(bvh), std::move(hanim)});
    }
    return t;
  }();
  return table;
}

const Expanded* lookup(std::string_view bvhName, BvhNaming naming) {
  const std::string_view name = stripBvhNamePrefix(bvhName);
  const std::uint8_t bit = familyBit(naming);
  for (const Expanded& e : expandedTable())
    if ((e.families & bit) && equalsIgnoreAsciiCase(e.bvh, name)) return &e;
  return nullptr;
}

}  // namespace

std::string_view bvhNamingName(BvhNaming n) {
  switch (n) {
    case BvhNaming::Cmu:
      return "CMU";
    case BvhNaming::Mixamo:
      return "Mixamo";
    case BvhNaming::Biovision:
      return "Biovision";
    case BvhNaming::Generic:
      return "generic";
  }
  return "generic";
}

std::string_view stripBvhNamePrefix(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

BvhNaming guessBvhNaming(const std::vector<std::string>& jointNames) {
  std::array<int, 4> score{};
  for (const std::string& full : jointNames) {
    if (startsWithIgnoreAsciiCase(full, "mixamorig"))
      score[static_cast<int>(BvhNaming::Mixamo)] += 10;
    const std::string_view name = stripBvhNamePrefix(full);
    for (const Marker& mk : kMarkers)
      if (equalsIgnoreAsciiCase(name, mk.name)) ++score[static_cast<int>(mk.naming)];
  }
  int best = static_cast<int>(BvhNaming::Generic);
  for (int i = 0; i < 3; ++i)
    if (score[i] > 0 && (best == static_cast<int>(BvhNaming::Generic) || score[i] > score[best]))
      best = i;
  return static_cast<BvhNaming>(best);
}

std::string_view hanimJointForBvh(std::string_view bvhName, BvhNaming naming) {
  const Expanded* e = lookup(bvhName, naming);
  return e ? std::string_view(e->hanim) : std::string_view();
}

bool bvhJointIsKnown(std::string_view bvhName, BvhNaming naming) {
  return lookup(bvhName, naming) != nullptr;
}

std::vector<std::string> hanimJointsForBvh(const BvhMotion& m) {
  const BvhNaming naming = guessBvhNaming(m.names);
  std::vector<std::string> out;
  out.reserve(m.jointCount());
  for (const std::string& n : m.names) out.emplace_back(hanimJointForBvh(n, naming));
  return out;
}

}  // namespace hanim::anim
