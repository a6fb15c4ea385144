// X3D face and triangle sets as triangle lists (gltf/detail/gltf_geometry.h).
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "gltf/detail/gltf_geometry.h"
#include "hanim/detail/node_fields.h"

namespace hanim::gltf::detail {
namespace {

using hanim::detail::readInts;
using hanim::detail::readNode;
using hanim::detail::readNumber;
using hanim::detail::readNumbers;
using hanim::detail::readVec3s;

// One corner of a face: indices into the node's points, normals and texture coordinates.
struct Corner {
  int coord = -1, normal = -1, texCoord = -1;
};

// Faces as runs of corners: face f is corners[start[f], start[f + 1]).
struct Faces {
  std::vector<Corner> corners;
  std::vector<std::uint32_t> start{0};
  void close() {
    if (corners.size() > start.back()) start.push_back(static_cast<std::uint32_t>(corners.size()));
  }
  std::size_t count() const { return start.size() - 1; }
};

// The attribute arrays of a geometry node and how its normals are to be made.
struct Attributes {
  std::vector<Vec3> points, normals;
  std::vector<Eigen::Vector2d> texCoords;
  bool ccw = true;
  double creaseAngle = 0;  // for generated normals
};

std::vector<Eigen::Vector2d> readTexCoords(const parser::Node& geometry) {
  std::vector<Eigen::Vector2d> out;
  parser::NodePtr tc = readNode(geometry, "texCoord");
  if (!tc || tc->type != "TextureCoordinate") return out;
  const std::vector<double> v = readNumbers(*tc, "point");
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.emplace_back(v[i], v[i + 1]);
  return out;
}

bool readAttributes(const parser::Node& g, const std::vector<Vec3>* points, Attributes& a,
                    const parser::Node** coordNode) {
  parser::NodePtr coord = readNode(g, "coord");
  *coordNode = coord.get();
  if (points)
    a.points = *points;
  else if (coord)
    a.points = readVec3s(*coord, "point");
  if (parser::NodePtr normal = readNode(g, "normal"); normal && normal->type == "Normal")
    a.normals = readVec3s(*normal, "vector");
  a.texCoords = readTexCoords(g);
  a.ccw = readNumber(g, "ccw", 1) != 0;
  return !a.points.empty();
}

// Corners of one triangle-set vertex `v` of triangle `tri` (index-shared attributes).
Corner setCorner(int v, int tri, bool perVertex) { return {v, perVertex ? v : tri, v}; }

void indexedFaceSetFaces(const parser::Node& g, Faces& faces) {
  const std::vector<std::int32_t> ci = readInts(g, "coordIndex");
  const std::vector<std::int32_t> ni = readInts(g, "normalIndex");
  const std::vector<std::int32_t> ti = readInts(g, "texCoordIndex");
  const bool perVertex = readNumber(g, "normalPerVertex", 1) != 0;
  int face = 0;
  for (std::size_t k = 0; k < ci.size(); ++k) {
    if (ci[k] < 0) {
      faces.close();
      ++face;
      continue;
    }
    Corner c{ci[k], -1, -1};
    if (perVertex)
      c.normal = ni.empty() ? ci[k] : (k < ni.size() ? ni[k] : -1);
    else
      c.normal = ni.empty() ? face : (static_cast<std::size_t>(face) < ni.size() ? ni[face] : -1);
    c.texCoord = ti.empty() ? ci[k] : (k < ti.size() ? ti[k] : -1);
    faces.corners.push_back(c);
  }
  faces.close();
}

void addTriangle(Faces& faces, int a, int b, int c, int tri, bool perVertex) {
  for (int v : {a, b, c}) faces.corners.push_back(setCorner(v, tri, perVertex));
  faces.close();
}

// Vertex runs of the fan and strip sets: from `-1`-separated indices or from counts.
std::vector<std::vector<int>> runs(const parser::Node& g, bool indexed, const char* countField,
                                   std::size_t pointCount) {
  std::vector<std::vector<int>> out(1);
  if (indexed) {
    for (std::int32_t i : readInts(g, "index")) {
      if (i < 0)
        out.emplace_back();
      else
        out.back().push_back(i);
    }
  } else {
    out.clear();
    int next = 0;
    for (std::int32_t n : readInts(g, countField)) {
      out.emplace_back();
      for (int k = 0; k < n && static_cast<std::size_t>(next) < pointCount; ++k)
        out.back().push_back(next++);
    }
  }
  return out;
}

bool triangleSetFaces(const parser::Node& g, std::size_t pointCount, Faces& faces) {
  const std::string& type = g.type;
  const bool perVertex = readNumber(g, "normalPerVertex", 1) != 0;
  int tri = 0;
  if (type == "IndexedTriangleSet" || type == "TriangleSet") {
    std::vector<std::int32_t> index = readInts(g, "index");
    if (type == "TriangleSet") {
      index.resize(pointCount - pointCount % 3);
      for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<std::int32_t>(i);
    }
    for (std::size_t i = 0; i + 2 < index.size(); i += 3, ++tri)
      addTriangle(faces, index[i], index[i + 1], index[i + 2], tri, perVertex);
    return true;
  }
  const bool fan = type == "IndexedTriangleFanSet" || type == "TriangleFanSet";
  const bool strip = type == "IndexedTriangleStripSet" || type == "TriangleStripSet";
  if (!fan && !strip) return false;
  const bool indexed = type.starts_with("Indexed");
  for (const std::vector<int>& run : runs(g, indexed, fan ? "fanCount" : "stripCount", pointCount))
    for (std::size_t k = 2; k < run.size(); ++k, ++tri) {
      if (fan)
        addTriangle(faces, run[0], run[k - 1], run[k], tri, perVertex);
      else if (k % 2 == 0)
        addTriangle(faces, run[k - 2], run[k - 1], run[k], tri, perVertex);
      else
        addTriangle(faces, run[k - 1], run[k - 2], run[k], tri, perVertex);
    }
  return true;
}

// Area-weighted face normals (Newell), in the faces' own winding.
std::vector<Vec3> faceNormals(const Faces& faces, const std::vector<Vec3>& points) {
  std::vector<Vec3> out(faces.count(), Vec3::Zero());
  for (std::size_t f = 0; f < faces.count(); ++f) {
    const std::uint32_t b = faces.start[f], e = faces.start[f + 1];
    for (std::uint32_t k = b; k < e; ++k) {
      const Vec3& p = points[faces.corners[k].coord];
      const Vec3& q = points[faces.corners[k + 1 < e ? k + 1 : b].coord];
      out[f] += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                     (p.x() - q.x()) * (p.y() + q.y()));
    }
    out[f] *= 0.5;
  }
  return out;
}

Vec3 unit(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-300 && std::isfinite(n) ? Vec3(v / n) : fallback;
}

// Generated normals: per corner, the sum of the normals of the faces around its point that lie
// within the crease angle of its own face.
std::vector<Vec3> generatedNormals(const Faces& faces, const std::vector<Vec3>& fn,
                                   std::size_t pointCount, double creaseAngle) {
  std::vector<std::vector<std::uint32_t>> around(pointCount);
  for (std::size_t f = 0; f < faces.count(); ++f)
    for (std::uint32_t k = faces.start[f]; k < faces.start[f + 1]; ++k)
      around[faces.corners[k].coord].push_back(static_cast<std::uint32_t>(f));
  std::vector<Vec3> out(faces.corners.size());
  const bool smooth = creaseAngle >= std::numbers::pi - 1e-9;
  std::vector<Vec3> pointSum;
  if (smooth) {
    pointSum.assign(pointCount, Vec3::Zero());
    for (std::size_t p = 0; p < pointCount; ++p)
      for (std::uint32_t g : around[p]) pointSum[p] += fn[g];
  }
  const double cosCrease = std::cos(creaseAngle);
  for (std::size_t f = 0; f < faces.count(); ++f) {
    const Vec3 own = unit(fn[f], Vec3::UnitZ());
    for (std::uint32_t k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      const int p = faces.corners[k].coord;
      Vec3 sum = Vec3::Zero();
      if (smooth) {
        sum = pointSum[p];
      } else {
        for (std::uint32_t g : around[p])
          if (g == f || own.dot(unit(fn[g], Vec3::UnitZ())) >= cosCrease - 1e-12) sum += fn[g];
      }
      out[k] = unit(sum, own);
    }
  }
  return out;
}

// Drops faces with a corner outside the points and attribute indices outside their arrays.
void checkIndices(Faces& faces, const Attributes& a) {
  Faces kept;
  for (std::size_t f = 0; f < faces.count(); ++f) {
    bool ok = faces.start[f + 1] - faces.start[f] >= 3;
    for (std::uint32_t k = faces.start[f]; ok && k < faces.start[f + 1]; ++k)
      ok = faces.corners[k].coord >= 0 &&
           static_cast<std::size_t>(faces.corners[k].coord) < a.points.size();
    if (!ok) continue;
    for (std::uint32_t k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      Corner c = faces.corners[k];
      if (c.normal < 0 || static_cast<std::size_t>(c.normal) >= a.normals.size()) c.normal = -1;
      if (c.texCoord < 0 || static_cast<std::size_t>(c.texCoord) >= a.texCoords.size())
        c.texCoord = -1;
      kept.corners.push_back(c);
    }
    kept.close();
  }
  faces = std::move(kept);
}

struct VertexKey {
  int coord, texCoord;
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    return std::hash<std::int64_t>()((static_cast<std::int64_t>(k.coord) << 32) ^
                                     static_cast<std::uint32_t>(k.texCoord));
  }
};

// The corners as split vertices and fan triangles.
void buildPart(const Faces& faces, const Attributes& a, MeshPart& out) {
  // Face normals towards the front side (clockwise faces when ccw is FALSE).
  std::vector<Vec3> fn = faceNormals(faces, a.points);
  if (!a.ccw)
    for (Vec3& n : fn) n = -n;
  std::vector<Vec3> generated;
  if (a.normals.empty()) generated = generatedNormals(faces, fn, a.points.size(), a.creaseAngle);
  std::unordered_map<VertexKey, std::vector<std::uint32_t>, VertexKeyHash> seen;
  seen.reserve(faces.corners.size());
  std::vector<std::uint32_t> vertexOf(faces.corners.size());
  const bool hasTex = !a.texCoords.empty();
  for (std::size_t f = 0; f < faces.count(); ++f)
    for (std::uint32_t k = faces.start[f]; k < faces.start[f + 1]; ++k) {
      const Corner& c = faces.corners[k];
      const Vec3 own = unit(fn[f], Vec3::UnitZ());
      Vec3 n =
          generated.empty() ? (c.normal >= 0 ? unit(a.normals[c.normal], own) : own) : generated[k];
      auto& list = seen[{c.coord, hasTex ? c.texCoord : -1}];
      std::uint32_t v = UINT32_MAX;
      for (std::uint32_t cand : list)
        if (out.normals[cand] == n) v = cand;
      if (v == UINT32_MAX) {
        v = static_cast<std::uint32_t>(out.positions.size());
        list.push_back(v);
        out.positions.push_back(a.points[c.coord]);
        out.normals.push_back(n);
        out.coordIndex.push_back(c.coord);
        if (hasTex) {
          const Eigen::Vector2d t =
              c.texCoord >= 0 ? a.texCoords[c.texCoord] : Eigen::Vector2d(0, 0);
          out.texCoords.emplace_back(t.x(), 1.0 - t.y());
        }
      }
      vertexOf[k] = v;
    }
  for (std::size_t f = 0; f < faces.count(); ++f) {
    const std::uint32_t b = faces.start[f];
    for (std::uint32_t k = b + 1; k + 1 < faces.start[f + 1]; ++k) {
      const std::uint32_t i0 = vertexOf[b], i1 = vertexOf[k], i2 = vertexOf[k + 1];
      const int c0 = faces.corners[b].coord, c1 = faces.corners[k].coord,
                c2 = faces.corners[k + 1].coord;
      if (c0 == c1 || c1 == c2 || c0 == c2) continue;  // degenerate
      out.triangles.insert(out.triangles.end(), {i0, a.ccw ? i1 : i2, a.ccw ? i2 : i1});
    }
  }
}

}  // namespace

bool triangulateGeometry(const parser::Node& g, MeshPart& out, std::string& why,
                         const std::vector<Vec3>* points) {
  if (tessellatePrimitive(g, out)) return true;
  Attributes a;
  Faces faces;
  if (g.type == "IndexedFaceSet") {
    if (!readAttributes(g, points, a, &out.coord)) return why = "no coordinates", false;
    a.creaseAngle = readNumber(g, "creaseAngle", 0);
    indexedFaceSetFaces(g, faces);
  } else {
    if (!readAttributes(g, points, a, &out.coord)) {
      why = g.type.ends_with("Set") ? "no coordinates" : "geometry type not written";
      return false;
    }
    if (!triangleSetFaces(g, a.points.size(), faces))
      return why = "geometry type not written", false;
    // X3D generates smooth normals for triangle sets with normalPerVertex TRUE, flat otherwise.
    a.creaseAngle = readNumber(g, "normalPerVertex", 1) != 0 ? std::numbers::pi : 0.0;
  }
  checkIndices(faces, a);
  buildPart(faces, a, out);
  if (out.triangles.empty()) return why = "no triangles", false;
  return true;
}

void transformPart(MeshPart& part, const Affine& m) {
  if (m.matrix().isIdentity(0)) return;
  const Eigen::Matrix3d normalMatrix = m.linear().inverse().transpose();
  for (Vec3& p : part.positions) p = m * p;
  for (Vec3& n : part.normals) n = unit(normalMatrix * n, n);
  if (m.linear().determinant() < 0)
    for (std::size_t t = 0; t + 2 < part.triangles.size(); t += 3)
      std::swap(part.triangles[t + 1], part.triangles[t + 2]);
}

}  // namespace hanim::gltf::detail
