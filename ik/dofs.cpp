#include "ik/dofs.h"

#include <algorithm>
#include <cmath>

#include "hanim/name_mapping.h"

namespace hanim::ik {

AxisLimit axisLimit(const Joint& joint, int axis, bool equalLimitsMeanFree) {
  const auto& lo = joint.llimit;
  const auto& hi = joint.ulimit;
  const auto k = static_cast<std::size_t>(axis);
  AxisLimit out;
  if (lo.size() <= k || hi.size() <= k) return out;
  if (equalLimitsMeanFree && lo == hi) return out;  // the spec's "no constraint"
  double l = lo[k], u = hi[k];
  if (!std::isfinite(l) || !std::isfinite(u)) return out;
  if (l > u) std::swap(l, u);
  out.kind = l == u ? AxisLimit::Locked : AxisLimit::Limited;
  out.lower = l;
  out.upper = u;
  return out;
}

double axisGain(const Joint& joint, int axis) {
  const auto k = static_cast<std::size_t>(axis);
  if (joint.stiffness.size() <= k || !std::isfinite(joint.stiffness[k])) return 1;
  return 1 - std::clamp(joint.stiffness[k], 0.0, 1.0);
}

namespace {

void addJoint(const Humanoid& h, int j, bool rotation, bool translation, const DofOptions& options,
              DofSet& set) {
  const Joint& joint = h.joints[j];
  JointDofs jd;
  jd.joint = j;
  jd.limitOrientation = joint.limitOrientation.normalized();
  const int slot = static_cast<int>(set.joints.size());
  if (translation) {
    jd.firstTranslation = set.size();
    for (int a = 0; a < 3; ++a) {
      Dof d;
      d.joint = j;
      d.kind = DofKind::Translation;
      d.axis = a;
      d.slot = slot;
      set.dofs.push_back(d);
    }
  }
  if (rotation) {
    AxisLimit lim[3];
    bool anyConstraint = false;
    for (int a = 0; a < 3; ++a) {
      lim[a] = axisLimit(joint, a, options.equalLimitsMeanFree);
      anyConstraint |= lim[a].kind != AxisLimit::Free;
    }
    jd.rotation = anyConstraint ? DofKind::Euler : DofKind::Ball;
    jd.firstRotation = set.size();
    for (int a = 0; a < 3; ++a) {
      if (lim[a].kind == AxisLimit::Locked) continue;
      Dof d;
      d.joint = j;
      d.kind = jd.rotation;
      d.axis = a;
      d.lower = lim[a].lower;
      d.upper = lim[a].upper;
      d.gain = axisGain(joint, a);
      d.slot = slot;
      jd.rotationDof[a] = set.size();
      set.dofs.push_back(d);
    }
    jd.rotationCount = set.size() - jd.firstRotation;
  }
  if (jd.rotationCount == 0 && jd.firstTranslation < 0) return;
  set.slotOfJoint[j] = slot;
  set.joints.push_back(jd);
}

}  // namespace

DofSet buildDofSet(const Humanoid& h, const DofOptions& options) {
  DofSet set;
  const int n = h.jointCount();
  set.slotOfJoint.assign(static_cast<std::size_t>(n), -1);
  std::vector<std::uint8_t> listed(static_cast<std::size_t>(n), options.joints.empty() ? 1 : 0);
  if (options.joints.empty()) {
    for (int j = 0; j < n; ++j)
      if (h.parents[j] < 0) listed[j] = 0;
  }
  for (int j : options.joints)
    if (j >= 0 && j < n) listed[j] = 1;
  for (int j = 0; j < n; ++j) {
    const bool root = h.parents[j] < 0;
    const bool rot = listed[j] || (root && options.rootRotation);
    const bool trans = root && options.rootTranslation;
    if (rot || trans) addJoint(h, j, rot, trans, options, set);
  }
  return set;
}

int resolveJoint(const Humanoid& h, std::string_view name) {
  if (name.empty()) return -1;
  if (int j = h.findJoint(name); j >= 0) return j;
  for (int i = 0; i < h.jointCount(); ++i)
    if (h.joints[i].def == name) return i;
  const std::string_view standard = standardJointName(name);
  if (!standard.empty()) {
    if (int j = h.findJoint(standard); j >= 0) return j;
  }
  // Course spellings: compare the folded forms (POIGNET_G. = poignet g).
  const std::string folded = foldCourseName(name);
  for (int i = 0; i < h.jointCount(); ++i)
    if (!h.joints[i].name.empty() && foldCourseName(h.joints[i].name) == folded) return i;
  return -1;
}

std::vector<int> subtreeEnds(const Humanoid& h) {
  const int n = h.jointCount();
  std::vector<int> end(static_cast<std::size_t>(n));
  for (int j = n - 1; j >= 0; --j) {
    end[j] = std::max(end[j], j + 1);
    if (int p = h.parents[j]; p >= 0) end[p] = std::max(end[p], end[j]);
  }
  return end;
}

std::vector<int> chainJoints(const Humanoid& h, int top, int bottom) {
  std::vector<int> out;
  const int n = h.jointCount();
  if (top < 0 || bottom < 0 || top >= n || bottom >= n) return out;
  for (int j = bottom; j >= 0; j = h.parents[j]) {
    out.push_back(j);
    if (j == top) {
      std::reverse(out.begin(), out.end());
      return out;
    }
  }
  return {};
}

std::vector<int> subtreeJoints(const Humanoid& h, int top) {
  std::vector<int> out;
  if (top < 0 || top >= h.jointCount()) return out;
  const std::vector<int> end = subtreeEnds(h);
  for (int j = top; j < end[top]; ++j) out.push_back(j);
  return out;
}

Quat eulerRotation(const Quat& limitOrientation, const Vec3& angles) {
  const Quat e = Quat(Eigen::AngleAxisd(angles.x(), Vec3::UnitX())) *
                 Quat(Eigen::AngleAxisd(angles.y(), Vec3::UnitY())) *
                 Quat(Eigen::AngleAxisd(angles.z(), Vec3::UnitZ()));
  return (limitOrientation * e * limitOrientation.conjugate()).normalized();
}

Vec3 eulerAngles(const Quat& limitOrientation, const Quat& rotation) {
  // M = Rx(a)·Ry(b)·Rz(c): M(0,2) = sin b, M(1,2) = −sin a cos b, M(2,2) = cos a cos b,
  // M(0,1) = −cos b sin c, M(0,0) = cos b cos c.
  const Eigen::Matrix3d m =
      (limitOrientation.conjugate() * rotation * limitOrientation).toRotationMatrix();
  const double b = std::asin(std::clamp(m(0, 2), -1.0, 1.0));
  double a, c;
  if (std::abs(m(0, 2)) < 1 - 1e-12) {
    a = std::atan2(-m(1, 2), m(2, 2));
    c = std::atan2(-m(0, 1), m(0, 0));
  } else {  // gimbal lock: only a ± c is defined; put it all in a
    c = 0;
    a = std::atan2(m(2, 1), m(1, 1));
  }
  return {a, b, c};
}

}  // namespace hanim::ik
