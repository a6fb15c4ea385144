// The standard H-Anim 2.0 (ISO/IEC 19774-1:2019) names: 146 joints with their parents at each
// level of articulation (LOA), 146 segments, 118 feature points, and the H-Anim 1.1/200x joint
// names that changed in 2019. The tables are generated (standard_names_data.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace hanim {

inline constexpr int kStandardJointCount = 146;
inline constexpr int kStandardSegmentCount = 146;
inline constexpr int kStandardFeaturePointCount = 118;
inline constexpr int kLegacyJointNameCount = 49;
inline constexpr int kMaxLoa = 4;

struct StandardJoint {
  std::string_view name;
  int minLoa;                          // lowest LOA the joint belongs to (0 for humanoid_root)
  std::array<std::int16_t, 5> parent;  // index of the parent joint at LOA 0..4, -1 if none
  std::int16_t segment;                // index into standardSegments()
  std::span<const std::string_view> aliases;  // pre-2019 names (X3DUOM aliases)
  bool hasCenter;  // the standard suggests a centre (metres, default pose)
  std::array<double, 3> center;
};

struct StandardSegment {
  std::string_view name;
  int minLoa;
  std::int16_t joint;  // the joint the segment hangs from
  std::span<const std::string_view> aliases;
};

// A Site name is a feature point name plus `_tip`, `_view` or `_pt`.
struct StandardFeaturePoint {
  std::string_view name;
  int minLoa;
  std::int16_t segment;
  std::span<const std::string_view> aliases;
  bool hasTranslation;
  std::array<double, 3> translation;
};

struct LegacyJointName {
  std::string_view legacy;  // H-Anim 1.1 / 200x, e.g. "l_wrist"
  std::int16_t joint;       // the 2019 joint, e.g. l_radiocarpal
};

namespace detail {
extern const StandardJoint kStandardJoints[kStandardJointCount];
extern const StandardSegment kStandardSegments[kStandardSegmentCount];
extern const StandardFeaturePoint kStandardFeaturePoints[kStandardFeaturePointCount];
extern const LegacyJointName kLegacyJointNames[kLegacyJointNameCount];
}  // namespace detail

// The tables, in the standard's order (joint 0 is humanoid_root; parents come first).
inline std::span<const StandardJoint> standardJoints() { return detail::kStandardJoints; }
inline std::span<const StandardSegment> standardSegments() { return detail::kStandardSegments; }
inline std::span<const StandardFeaturePoint> standardFeaturePoints() {
  return detail::kStandardFeaturePoints;
}
inline std::span<const LegacyJointName> legacyJointNames() { return detail::kLegacyJointNames; }

// Exact lookups of 2019 names (case-sensitive); -1 / nullptr when not standard.
int standardJointIndex(std::string_view name);
const StandardJoint* findStandardJoint(std::string_view name);
int standardSegmentIndex(std::string_view name);
const StandardSegment* findStandardSegment(std::string_view name);
int standardFeaturePointIndex(std::string_view name);
const StandardFeaturePoint* findStandardFeaturePoint(std::string_view name);

// LOA sets. A joint belongs to LOA n when minLoa <= n; sizes 1/18/71/94/146 for LOA 0..4.
bool jointInLoa(int joint, int loa);
std::vector<int> jointsOfLoa(int loa);  // indices, in table order (parents first)
std::vector<int> segmentsOfLoa(int loa);
// The parent of `joint` in the LOA-n hierarchy (-1 for the root, or when `joint` is not in
// LOA n). LOA > 4 is treated as 4.
int standardParent(int joint, int loa);

}  // namespace hanim
