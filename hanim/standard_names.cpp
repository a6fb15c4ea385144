#include "hanim/standard_names.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace hanim {
namespace {

template <typename Row>
std::unordered_map<std::string_view, int> indexByName(std::span<const Row> rows) {
  std::unordered_map<std::string_view, int> m;
  for (std::size_t i = 0; i < rows.size(); ++i) m.emplace(rows[i].name, static_cast<int>(i));
  return m;
}

int find(const std::unordered_map<std::string_view, int>& m, std::string_view name) {
  auto it = m.find(name);
  return it == m.end() ? -1 : it->second;
}

int clampLoa(int loa) { return std::clamp(loa, 0, kMaxLoa); }

}  // namespace

int standardJointIndex(std::string_view name) {
  static const auto m = indexByName(standardJoints());
  return find(m, name);
}

const StandardJoint* findStandardJoint(std::string_view name) {
  int i = standardJointIndex(name);
  return i < 0 ? nullptr : &standardJoints()[i];
}

int standardSegmentIndex(std::string_view name) {
  static const auto m = indexByName(standardSegments());
  return find(m, name);
}

const StandardSegment* findStandardSegment(std::string_view name) {
  int i = standardSegmentIndex(name);
  return i < 0 ? nullptr : &standardSegments()[i];
}

int standardFeaturePointIndex(std::string_view name) {
  static const auto m = indexByName(standardFeaturePoints());
  return find(m, name);
}

const StandardFeaturePoint* findStandardFeaturePoint(std::string_view name) {
  int i = standardFeaturePointIndex(name);
  return i < 0 ? nullptr : &standardFeaturePoints()[i];
}

bool jointInLoa(int joint, int loa) {
  if (joint < 0 || joint >= kStandardJointCount || loa < 0) return false;
  return standardJoints()[joint].minLoa <= loa;
}

std::vector<int> jointsOfLoa(int loa) {
  std::vector<int> out;
  for (int i = 0; i < kStandardJointCount; ++i)
    if (jointInLoa(i, loa)) out.push_back(i);
  return out;
}

std::vector<int> segmentsOfLoa(int loa) {
  std::vector<int> out;
  if (loa < 0) return out;
  for (int i = 0; i < kStandardSegmentCount; ++i)
    if (standardSegments()[i].minLoa <= loa) out.push_back(i);
  return out;
}

int standardParent(int joint, int loa) {
  if (!jointInLoa(joint, loa)) return -1;
  return standardJoints()[joint].parent[clampLoa(loa)];
}

}  // namespace hanim
