// Maps the joint, segment and site names found in real files to the H-Anim 2.0 (2019) names:
// exact names, the H-Anim 1.1/200x names and X3DUOM aliases (HumanoidRoot -> humanoid_root,
// l_wrist -> l_radiocarpal), case variants, known prefixes (gunner_HumanoidRoot,
// hanim_l_knee, Joe_l_hip), and the French names of the course skeleton (POIGNET G.,
// VERTEBRE 1, ...). The course vocabulary is one table in name_mapping.cpp:
//   VERTEBRE 1..5 (from the pelvis up) -> vl5, vl1, vt10, vt1, vc4 (the LOA 2 spine, skipping
//     every other joint so that VERTEBRE 4 carries the clavicles as vt1 does in the standard
//     and VERTEBRE 5 is the neck); CLAVICULE -> *_sternoclavicular; EPAULE -> *_shoulder;
//     COUDE -> *_elbow; POIGNET -> *_radiocarpal; HANCHE -> *_hip; GENOU -> *_knee;
//     CHEVILLE -> *_talocrural; TALON -> *_tarsometatarsal_2 (the 1.1 *_subtalar).
//   CUISSE (the femur twist) has no standard joint: it maps to no standard name and is reported
//     as NameMatchKind::CourseNonStandard with `related` = *_hip, the joint whose centre it
//     shares.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hanim {

enum class NameMatchKind : std::uint8_t {
  None,               // no standard name
  Standard,           // already the 2019 name
  CaseVariant,        // a 2019 name or alias written in another case (L_HIP, Humanoid_Root)
  Alias,              // 1.1/200x name, X3DUOM alias or known spelling variant
  Prefixed,           // a known name after a stripped prefix (gunner_HumanoidRoot)
  Course,             // a French course name (POIGNET G.)
  CourseNonStandard,  // a course name with no standard joint (CUISSE G.)
};

struct NameMatch {
  std::string_view standard;  // the 2019 name; empty when none
  NameMatchKind kind = NameMatchKind::None;
  std::string_view related;  // CourseNonStandard: the standard joint sharing its centre
  bool found() const { return !standard.empty(); }
};

NameMatch matchJointName(std::string_view name);
NameMatch matchSegmentName(std::string_view name);

// The 2019 standard name, or empty.
std::string_view standardJointName(std::string_view name);
std::string_view standardSegmentName(std::string_view name);
// Site = feature point + `_tip` / `_view` / `_pt`; prefixes and feature-point aliases are
// accepted (hanim_l_infraorbitale_pt -> l_infraorbitale_pt). A bare feature point name
// maps to itself. Empty when not standard.
std::string standardSiteName(std::string_view name);

// The normal form used to match course names: lower case ASCII, accents removed (UTF-8 or
// Latin-1), `.`, `_`, `-` and spaces folded into one space, a space between letters and
// digits, trimmed. "VERTÈBRE_1" -> "vertebre 1", "POIGNET G." -> "poignet g".
std::string foldCourseName(std::string_view name);

}  // namespace hanim
