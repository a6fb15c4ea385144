#include "gltf/skeleton_shape.h"

#include <algorithm>
#include <optional>
#include <set>
#include <string>

namespace hanim::gltf {
namespace {

struct Shape {
  const std::vector<int>& parents;
  const std::vector<Eigen::Vector3d>& rest;
  std::vector<std::vector<int>> children;
  std::vector<double> low, high;  // lowest and highest Y in each joint's subtree
  double height = 0;
};

// Subtree extents by a post-order walk (`parents` need not list parents first).
void extend(Shape& s, int j) {
  s.low[j] = s.high[j] = s.rest[j].y();
  for (int c : s.children[j]) {
    extend(s, c);
    s.low[j] = std::min(s.low[j], s.low[c]);
    s.high[j] = std::max(s.high[j], s.high[c]);
  }
}

Shape measure(const std::vector<int>& parents, const std::vector<Eigen::Vector3d>& rest) {
  const std::size_t n = parents.size();
  Shape s{parents,
          rest,
          std::vector<std::vector<int>>(n),
          std::vector<double>(n),
          std::vector<double>(n),
          0};
  for (std::size_t j = 0; j < n; ++j)
    if (parents[j] >= 0) s.children[parents[j]].push_back(static_cast<int>(j));
  double lo = 0, hi = 0;
  bool first = true;
  for (std::size_t j = 0; j < n; ++j) {
    if (parents[j] >= 0) continue;
    extend(s, static_cast<int>(j));
    lo = first ? s.low[j] : std::min(lo, s.low[j]);
    hi = first ? s.high[j] : std::max(hi, s.high[j]);
    first = false;
  }
  s.height = hi - lo;
  return s;
}

// From `j`, the path that follows the child chosen by `better` at each joint, to a leaf.
template <class Better>
std::vector<int> follow(const Shape& s, int j, Better better) {
  std::vector<int> path{j};
  while (!s.children[j].empty()) {
    j = *std::min_element(s.children[j].begin(), s.children[j].end(), better);
    path.push_back(j);
  }
  return path;
}

struct Pelvis {
  int joint = -1, spine = -1;
  int legs[2] = {-1, -1};
};

// The child of `j` (other than `except`) whose subtree reaches highest, if that is 20 % of
// the height above j; else -1.
int upChild(const Shape& s, int j, int except) {
  int up = -1;
  for (int c : s.children[j])
    if (c != except && s.high[c] - s.rest[j].y() > 0.2 * s.height &&
        (up < 0 || s.high[c] > s.high[up]))
      up = c;
  return up;
}

// The first joint with two children whose subtrees reach 35 % of the height below it (the
// legs); the spine is its child that reaches up, else that of its nearest ancestor (H-Anim
// hangs the legs from sacroiliac and the spine from humanoid_root).
std::optional<Pelvis> findPelvis(const Shape& s) {
  for (std::size_t j = 0; j < s.parents.size(); ++j) {
    std::vector<int> down;
    for (int c : s.children[j])
      if (s.rest[j].y() - s.low[c] > 0.35 * s.height) down.push_back(c);
    if (down.size() != 2) continue;
    Pelvis p;
    p.joint = static_cast<int>(j);
    p.legs[0] = down[0];
    p.legs[1] = down[1];
    for (int at = p.joint, from = -1; at >= 0 && p.spine < 0; from = at, at = s.parents[at]) {
      p.spine = upChild(s, at, from);
      if (p.spine == down[0] || p.spine == down[1]) p.spine = -1;
    }
    if (p.spine >= 0) return p;
  }
  return std::nullopt;
}

// The path from the hip to the lowest joint below it: hip, knee, ankle and the joints of the
// foot. Empty when it is too short or does not descend.
std::vector<int> legPath(const Shape& s, int top) {
  std::vector<int> c = follow(s, top, [&](int a, int b) { return s.low[a] < s.low[b]; });
  if (c.size() < 3) return {};
  const double y0 = s.rest[c[0]].y(), y1 = s.rest[c[1]].y(), y2 = s.rest[c[2]].y();
  if (!(y0 - y1 > 0.15 * s.height && y1 - y2 > 0.15 * s.height)) return {};
  return c;
}

// The figure's forward direction on the floor: ankle to the end of the foot, both feet; else
// the knees' bend (knees sit ahead of the hip–ankle line).
std::optional<Eigen::Vector3d> facing(const Shape& s, const std::vector<int> (&legs)[2]) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const std::vector<int>& l : legs)
    f += l.size() > 3 ? Eigen::Vector3d(s.rest[l.back()] - s.rest[l[2]])
                      : Eigen::Vector3d(s.rest[l[1]] - 0.5 * (s.rest[l[0]] + s.rest[l[2]]));
  f.y() = 0;
  if (f.norm() < 1e-3 * s.height) return std::nullopt;
  return f.normalized();
}

// The chest: following the highest child up from `top`, the first joint with two sideways
// children (subtrees reaching 10 % of the height out along ±left) and one going up.
struct Chest {
  std::vector<int> spine;  // from `top` to the chest, both included
  int arms[2] = {-1, -1};  // left, right
  int neck = -1;
};

std::optional<Chest> findChest(const Shape& s, int top, const Eigen::Vector3d& left) {
  Chest c;
  for (int j = top; j >= 0;) {
    c.spine.push_back(j);
    int outL = -1, outR = -1, up = -1;
    double bestL = 0.1 * s.height, bestR = 0.1 * s.height;
    for (int k : s.children[j]) {
      const std::vector<int> reach = follow(s, k, [&](int a, int b) {
        return std::abs((s.rest[a] - s.rest[j]).dot(left)) >
               std::abs((s.rest[b] - s.rest[j]).dot(left));
      });
      const double side = (s.rest[reach.back()] - s.rest[j]).dot(left);
      if (side > bestL) bestL = side, outL = k;
      if (-side > bestR) bestR = -side, outR = k;
    }
    const bool arms = outL >= 0 && outR >= 0 && outL != outR;
    for (int k : s.children[j])
      if ((!arms || (k != outL && k != outR)) && (up < 0 || s.high[k] > s.high[up])) up = k;
    if (arms) {
      c.arms[0] = outL;
      c.arms[1] = outR;
      c.neck = up;
      return c;
    }
    j = up;
  }
  return std::nullopt;
}

// An arm: the single-child run from the chest's child. A run that ends where the fingers
// branch ends at the wrist; one that ends in a leaf ends at the wrist when it is 3 joints long
// (or 4 with a short first bone, the clavicle), else at a hand tip after the wrist.
struct Arm {
  int clavicle = -1, shoulder = -1, elbow = -1, wrist = -1;
};

std::optional<Arm> armChain(const Shape& s, int top) {
  std::vector<int> c{top};
  while (s.children[c.back()].size() == 1) c.push_back(s.children[c.back()][0]);
  const std::size_t m = c.size();
  if (m < 3) return std::nullopt;
  const auto bone = [&](std::size_t i) { return (s.rest[c[i + 1]] - s.rest[c[i]]).norm(); };
  const bool hand = !s.children[c.back()].empty();
  const bool tip = !hand && (m > 4 || (m == 4 && bone(0) >= 0.7 * bone(1)));
  const std::size_t w = tip ? m - 2 : m - 1;
  if (w < 2) return std::nullopt;
  Arm a{w >= 3 ? c[0] : -1, c[w - 2], c[w - 1], c[w]};
  return a;
}

struct Namer {
  std::vector<BoneNameMatch>& match;
  std::set<std::string> used;
  int named = 0;
  void name(int j, const std::string& standard) {
    if (j < 0 || match[j].source != BoneNameSource::None || used.count(standard)) return;
    match[j] = {standard, BoneNameSource::Shape, ""};
    used.insert(standard);
    ++named;
  }
};

// Every parent index in range and every walk up ending at a root.
bool isForest(const std::vector<int>& parents) {
  const int n = static_cast<int>(parents.size());
  for (int j = 0; j < n; ++j) {
    int k = j, steps = 0;
    while (k >= 0 && steps++ <= n) {
      if (parents[k] >= n) return false;
      k = parents[k];
    }
    if (k >= 0) return false;
  }
  return true;
}

}  // namespace

int nameSkeletonByShape(const std::vector<int>& parents, const std::vector<Eigen::Vector3d>& rest,
                        std::vector<BoneNameMatch>& match) {
  if (parents.size() != rest.size() || match.size() != rest.size() || rest.empty() ||
      !isForest(parents))
    return 0;
  const Shape s = measure(parents, rest);
  if (s.height <= 0) return 0;
  const std::optional<Pelvis> pelvis = findPelvis(s);
  if (!pelvis) return 0;
  std::vector<int> legs[2] = {legPath(s, pelvis->legs[0]), legPath(s, pelvis->legs[1])};
  if (legs[0].empty() || legs[1].empty()) return 0;
  const std::optional<Eigen::Vector3d> forward = facing(s, legs);
  if (!forward) return 0;
  const Eigen::Vector3d left = Eigen::Vector3d::UnitY().cross(*forward);
  if ((rest[legs[0][0]] - rest[legs[1][0]]).dot(left) < 0) std::swap(legs[0], legs[1]);
  const std::optional<Chest> chest = findChest(s, pelvis->spine, left);
  if (!chest) return 0;
  const std::optional<Arm> arms[2] = {armChain(s, chest->arms[0]), armChain(s, chest->arms[1])};
  if (!arms[0] || !arms[1]) return 0;

  Namer n{match, {}, 0};
  for (const BoneNameMatch& m : match)
    if (!m.standard.empty()) n.used.insert(m.standard);
  int root = pelvis->joint;
  while (parents[root] >= 0) root = parents[root];
  n.name(root, "humanoid_root");
  if (root != pelvis->joint) n.name(pelvis->joint, "sacroiliac");
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == 0 ? "l_" : "r_";
    const std::vector<int>& l = legs[side];
    n.name(l[0], p + "hip");
    n.name(l[1], p + "knee");
    n.name(l[2], p + "talocrural");
    if (l.size() == 4) n.name(l[3], p + "metatarsophalangeal_2");  // a foot of one bone
    n.name(arms[side]->clavicle, p + "sternoclavicular");
    n.name(arms[side]->shoulder, p + "shoulder");
    n.name(arms[side]->elbow, p + "elbow");
    n.name(arms[side]->wrist, p + "radiocarpal");
  }
  n.name(chest->spine.front(), "vl5");
  if (chest->spine.size() > 1) n.name(chest->spine.back(), "vt1");
  if (chest->neck >= 0) {
    const std::vector<int> head =
        follow(s, chest->neck, [&](int a, int b) { return s.high[a] > s.high[b]; });
    if (head.size() == 2) n.name(head[0], "vc4");
    n.name(head.back(), "skullbase");
  }
  return n.named;
}

}  // namespace hanim::gltf
