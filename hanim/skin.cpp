#include "hanim/skin.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanim/detail/node_fields.h"

namespace hanim {
namespace {

std::string jointLabel(const Joint& j) {
  if (!j.name.empty()) return "'" + j.name + "'";
  if (!j.def.empty()) return "DEF " + j.def;
  return "(unnamed)";
}

std::vector<Vec3> pointsOf(const parser::NodePtr& node, std::string_view field) {
  if (!node) return {};
  return detail::readVec3s(*node, field);
}

// The value for joint-list position i: per joint, a single value for all, identity past the end.
template <typename T>
const T* bindingValue(const std::vector<T>& v, std::size_t i) {
  if (v.size() == 1) return &v[0];
  return i < v.size() ? &v[i] : nullptr;
}

}  // namespace

std::vector<Vec3> skinCoordPoints(const Humanoid& h) { return pointsOf(h.skinCoord, "point"); }
std::vector<Vec3> skinNormalVectors(const Humanoid& h) { return pointsOf(h.skinNormal, "vector"); }

Result<SkinBinding> bindSkin(const Humanoid& h, int vertexCount, const std::string& file) {
  Result<SkinBinding> r;
  SkinBinding& b = r.value;
  parser::Diagnostics& diags = r.diagnostics;
  const std::string& path = file;
  const int n = h.jointCount();
  bool noCoord = false;  // reported once; no per-joint range warnings then
  if (vertexCount < 0) {
    vertexCount = static_cast<int>(skinCoordPoints(h).size());
    if (!h.skinCoord) {
      for (const Joint& j : h.joints)
        if (!j.skinCoordIndex.empty()) {
          diags.error("skin-without-coord", path, j.origin.loc,
                      "joint " + jointLabel(j) +
                          " has skinCoordIndex values but the humanoid has no skinCoord");
          noCoord = true;
          break;
        }
    }
  }
  b.vertexCount = vertexCount;
  b.jointCount = n;

  // Binding matrices, by position in the joints field.
  b.bindings.assign(static_cast<std::size_t>(n), Affine::Identity());
  const std::size_t listed = h.jointList.size();
  auto checkCount = [&](std::size_t count, const char* field) {
    if (count > 1 && count != listed)
      diags.warning("skin-binding-count", path, h.origin.loc,
                    std::string(field) + " has " + std::to_string(count) + " values for " +
                        std::to_string(listed) + " joints" +
                        (count < listed ? "; the joints past the end get identity" : ""));
  };
  checkCount(h.jointBindingPositions.size(), "jointBindingPositions");
  checkCount(h.jointBindingRotations.size(), "jointBindingRotations");
  checkCount(h.jointBindingScales.size(), "jointBindingScales");
  for (std::size_t i = 0; i < listed; ++i) {
    Affine m = Affine::Identity();
    if (const Vec3* t = bindingValue(h.jointBindingPositions, i)) m.translate(*t);
    if (const Quat* q = bindingValue(h.jointBindingRotations, i)) m.rotate(q->normalized());
    if (const Vec3* s = bindingValue(h.jointBindingScales, i)) m.scale(*s);
    b.bindings[static_cast<std::size_t>(h.jointList[i])] = m;
  }

  // Influences: gather (vertex, joint, weight), then group by vertex.
  struct Entry {
    std::int32_t vertex, joint;
    double weight;
  };
  std::vector<Entry> entries;
  for (int ji = 0; ji < n; ++ji) {
    const Joint& j = h.joints[ji];
    const auto& idx = j.skinCoordIndex;
    const auto& w = j.skinCoordWeight;
    if (idx.empty()) {
      if (!w.empty())
        diags.warning("skin-weight-extra", path, j.origin.loc,
                      "joint " + jointLabel(j) + " has skinCoordWeight but no skinCoordIndex");
      continue;
    }
    if (w.size() < idx.size())
      diags.warning("skin-weight-missing", path, j.origin.loc,
                    "joint " + jointLabel(j) + " has " + std::to_string(idx.size()) +
                        " skinCoordIndex values but " + std::to_string(w.size()) +
                        " weights; the missing ones are " +
                        (w.empty() ? std::string("1") : "the last weight repeated"));
    else if (w.size() > idx.size())
      diags.warning("skin-weight-extra", path, j.origin.loc,
                    "joint " + jointLabel(j) + " has " + std::to_string(w.size() - idx.size()) +
                        " more skinCoordWeight values than skinCoordIndex values; ignored");
    int outOfRange = 0, notFinite = 0;
    std::int32_t firstBad = 0;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const double weight = k < w.size() ? w[k] : (w.empty() ? 1.0 : w.back());
      const std::int32_t v = idx[k];
      if (v < 0 || v >= vertexCount) {
        if (outOfRange++ == 0) firstBad = v;
        continue;
      }
      if (!std::isfinite(weight)) {
        ++notFinite;
        continue;
      }
      if (weight == 0.0) continue;
      entries.push_back({v, ji, weight});
    }
    if (outOfRange > 0 && !noCoord)
      diags.warning("skin-index-out-of-range", path, j.origin.loc,
                    "joint " + jointLabel(j) + ": " + std::to_string(outOfRange) +
                        " skinCoordIndex values outside [0, " + std::to_string(vertexCount) +
                        ") skipped (first " + std::to_string(firstBad) + ")");
    if (notFinite > 0)
      diags.warning("skin-weight-not-finite", path, j.origin.loc,
                    "joint " + jointLabel(j) + ": " + std::to_string(notFinite) +
                        " non-finite skinCoordWeight values skipped");
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& c) { return a.vertex < c.vertex; });
  b.start.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  b.restWeight.assign(static_cast<std::size_t>(vertexCount), 1.0);
  b.joint.reserve(entries.size());
  b.weight.reserve(entries.size());
  for (const Entry& e : entries) {
    ++b.start[static_cast<std::size_t>(e.vertex) + 1];
    b.joint.push_back(e.joint);
    b.weight.push_back(e.weight);
    b.restWeight[static_cast<std::size_t>(e.vertex)] -= e.weight;
  }
  for (std::size_t v = 0; v < static_cast<std::size_t>(vertexCount); ++v)
    b.start[v + 1] += b.start[v];

  // Joint displacers (segment displacers act on the segment's own coord: see the header).
  for (const Displacer& d : h.displacers) {
    if (d.segment >= 0 || d.joint < 0) continue;
    int bad = 0;
    if (d.displacements.size() < d.coordIndex.size())
      diags.warning("displacer-displacements-missing", path, d.origin.loc,
                    "displacer '" + d.name + "' has " + std::to_string(d.coordIndex.size()) +
                        " coordIndex values but " + std::to_string(d.displacements.size()) +
                        " displacements; the vertices without one are not moved");
    const std::size_t count = std::min(d.coordIndex.size(), d.displacements.size());
    for (std::size_t k = 0; k < count; ++k) {
      const std::int32_t v = d.coordIndex[k];
      const Vec3 off = d.weight * d.displacements[k];
      if (v < 0 || v >= vertexCount || !off.allFinite()) {
        ++bad;
        continue;
      }
      b.displacements.push_back({v, d.joint, off});
    }
    if (bad > 0)
      diags.warning("displacer-index-out-of-range", path, d.origin.loc,
                    "displacer '" + d.name + "': " + std::to_string(bad) +
                        " coordIndex values outside [0, " + std::to_string(vertexCount) +
                        ") (or non-finite displacements) skipped");
  }
  std::stable_sort(b.displacements.begin(), b.displacements.end(),
                   [](const auto& a, const auto& c) { return a.vertex < c.vertex; });
  return r;
}

void resizeSkinMatrices(const SkinBinding& b, SkinMatrices& out) {
  out.k.resize(static_cast<std::size_t>(b.jointCount) * 12);
  out.n.resize(static_cast<std::size_t>(b.jointCount) * 9);
}

bool computeSkinMatrices(const SkinBinding& b, std::span<const Affine> joints, SkinMatrices& out,
                         bool normals) {
  if (static_cast<int>(joints.size()) != b.jointCount) return false;
  resizeSkinMatrices(b, out);
  for (int i = 0; i < b.jointCount; ++i) {
    const Affine kk = joints[i] * b.bindings[i];
    const Eigen::Matrix<double, 3, 4> m = kk.matrix().topRows<3>();
    double* k = &out.k[static_cast<std::size_t>(i) * 12];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) k[r * 4 + c] = m(r, c);
    if (!normals) continue;
    // ((K3)⁻¹)ᵀ = cofactor(K3) / det(K3).
    const Eigen::Matrix3d a = kk.linear();
    Eigen::Matrix3d cof;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        cof(r, c) = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
      }
    const double det = a.row(0).dot(cof.row(0));
    if (std::isfinite(det) && std::abs(det) > 1e-300) cof /= det;
    double* nn = &out.n[static_cast<std::size_t>(i) * 9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) nn[r * 3 + c] = cof(r, c);
  }
  return true;
}

bool skinPoints(const SkinBinding& b, const SkinMatrices& m, std::span<const Vec3> rest,
                std::span<Vec3> out) {
  const std::size_t nv = static_cast<std::size_t>(b.vertexCount);
  if (rest.size() != nv || out.size() != nv ||
      m.k.size() != static_cast<std::size_t>(b.jointCount) * 12)
    return false;
  const std::int32_t* start = b.start.data();
  const std::int32_t* joint = b.joint.data();
  const double* weight = b.weight.data();
  const double* kk = m.k.data();
  // Blend the matrices (M = Σ w·K), then p' = M·p + (1 − Σw)·p: 12 multiply-adds an influence.
  for (std::size_t v = 0; v < nv; ++v) {
    double a[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (std::int32_t e = start[v], end = start[v + 1]; e < end; ++e) {
      const double w = weight[e];
      const double* k = kk + static_cast<std::ptrdiff_t>(joint[e]) * 12;
      for (int c = 0; c < 12; ++c) a[c] += w * k[c];
    }
    const double x = rest[v].x(), y = rest[v].y(), z = rest[v].z();
    const double r = b.restWeight[v];
    out[v] = Vec3(a[0] * x + a[1] * y + a[2] * z + a[3] + r * x,
                  a[4] * x + a[5] * y + a[6] * z + a[7] + r * y,
                  a[8] * x + a[9] * y + a[10] * z + a[11] + r * z);
  }
  for (const SkinBinding::Displacement& d : b.displacements) {
    const double* k = kk + static_cast<std::ptrdiff_t>(d.joint) * 12;
    const Vec3& o = d.offset;
    out[static_cast<std::size_t>(d.vertex)] +=
        Vec3(k[0] * o.x() + k[1] * o.y() + k[2] * o.z(), k[4] * o.x() + k[5] * o.y() + k[6] * o.z(),
             k[8] * o.x() + k[9] * o.y() + k[10] * o.z());
  }
  return true;
}

bool skinNormals(const SkinBinding& b, const SkinMatrices& m, std::span<const Vec3> rest,
                 std::span<Vec3> out) {
  const std::size_t nv = static_cast<std::size_t>(b.vertexCount);
  if (rest.size() != nv || out.size() != nv ||
      m.n.size() != static_cast<std::size_t>(b.jointCount) * 9)
    return false;
  const std::int32_t* start = b.start.data();
  const std::int32_t* joint = b.joint.data();
  const double* weight = b.weight.data();
  const double* nm = m.n.data();
  for (std::size_t v = 0; v < nv; ++v) {
    double a[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (std::int32_t e = start[v], end = start[v + 1]; e < end; ++e) {
      const double w = weight[e];
      const double* k = nm + static_cast<std::ptrdiff_t>(joint[e]) * 9;
      for (int c = 0; c < 9; ++c) a[c] += w * k[c];
    }
    const double x = rest[v].x(), y = rest[v].y(), z = rest[v].z();
    const double r = b.restWeight[v];
    out[v] = Vec3(a[0] * x + a[1] * y + a[2] * z + r * x, a[3] * x + a[4] * y + a[5] * z + r * y,
                  a[6] * x + a[7] * y + a[8] * z + r * z);
  }
  return true;
}

std::vector<Vec3> skinnedPoints(const SkinBinding& b, std::span<const Affine> joints,
                                std::span<const Vec3> rest) {
  SkinMatrices m;
  std::vector<Vec3> out(rest.size());
  if (!computeSkinMatrices(b, joints, m, false) || !skinPoints(b, m, rest, out)) return {};
  return out;
}

std::vector<Vec3> segmentCoordPoints(const Humanoid& h, int segment) {
  if (segment < 0 || segment >= static_cast<int>(h.segments.size())) return {};
  const parser::NodePtr& node = h.segments[segment].origin.node;
  if (!node) return {};
  return pointsOf(detail::readNode(*node, "coord"), "point");
}

bool displaceSegmentPoints(const Humanoid& h, int segment, std::span<const Vec3> rest,
                           std::span<Vec3> out) {
  if (segment < 0 || segment >= static_cast<int>(h.segments.size()) || rest.size() != out.size())
    return false;
  std::copy(rest.begin(), rest.end(), out.begin());
  const auto n = static_cast<std::int32_t>(out.size());
  for (int di : h.segments[segment].displacers) {
    const Displacer& d = h.displacers[di];
    const std::size_t count = std::min(d.coordIndex.size(), d.displacements.size());
    for (std::size_t k = 0; k < count; ++k) {
      const std::int32_t v = d.coordIndex[k];
      const Vec3 off = d.weight * d.displacements[k];
      if (v >= 0 && v < n && off.allFinite()) out[static_cast<std::size_t>(v)] += off;
    }
  }
  return true;
}

}  // namespace hanim
