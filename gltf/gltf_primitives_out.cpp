// Box, Sphere, Cylinder and Cone tessellated for the glTF writer (gltf/detail/gltf_geometry.h),
// with X3D's sizes, defaults and texture layout (the texture wraps counter-clockwise seen from
// above, starting at the back, −Z).
#include <cmath>
#include <numbers>

#include "gltf/detail/gltf_geometry.h"
#include "hanim/detail/node_fields.h"

namespace hanim::gltf::detail {
namespace {

using hanim::detail::readNumber;
using hanim::detail::readVec3;

constexpr int kSegments = 32;  // around the axis
constexpr int kRings = 16;     // sphere latitude bands

std::uint32_t addVertex(MeshPart& out, const Vec3& p, const Vec3& n, double s, double t) {
  out.positions.push_back(p);
  out.normals.push_back(n.normalized());
  out.texCoords.emplace_back(s, 1.0 - t);  // glTF's v runs down the image
  out.coordIndex.push_back(-1);
  return static_cast<std::uint32_t>(out.positions.size() - 1);
}

// A triangle, wound counter-clockwise as seen from the side its normals point to.
void addTriangle(MeshPart& out, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const Vec3 cross =
      (out.positions[b] - out.positions[a]).cross(out.positions[c] - out.positions[a]);
  const Vec3 n = out.normals[a] + out.normals[b] + out.normals[c];
  if (cross.dot(n) < 0) std::swap(b, c);
  out.triangles.insert(out.triangles.end(), {a, b, c});
}

void addQuad(MeshPart& out, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  addTriangle(out, a, b, c);
  addTriangle(out, a, c, d);
}

// The point at angle θ around Y (θ = 0 at −Z, counter-clockwise from above).
Vec3 around(double theta, double radius, double y) {
  return {-radius * std::sin(theta), y, -radius * std::cos(theta)};
}

void box(const parser::Node& g, MeshPart& out) {
  const Vec3 h = readVec3(g, "size", Vec3(2, 2, 2)) / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      // Two in-face directions u (texture s) and v (texture t) with u × v = n.
      Vec3 u = Vec3::Zero(), v = Vec3::Zero();
      v[axis == 1 ? 2 : 1] = axis == 1 ? -sign : 1;
      u = v.cross(n);
      const Vec3 c = n.cwiseProduct(h);
      auto corner = [&](double a, double b) { return Vec3(c + (a * u + b * v).cwiseProduct(h)); };
      const std::uint32_t i0 = addVertex(out, corner(-1, -1), n, 0, 0);
      const std::uint32_t i1 = addVertex(out, corner(1, -1), n, 1, 0);
      const std::uint32_t i2 = addVertex(out, corner(1, 1), n, 1, 1);
      const std::uint32_t i3 = addVertex(out, corner(-1, 1), n, 0, 1);
      addQuad(out, i0, i1, i2, i3);
    }
}

void sphere(const parser::Node& g, MeshPart& out) {
  const double r = readNumber(g, "radius", 1);
  const std::uint32_t first = static_cast<std::uint32_t>(out.positions.size());
  for (int i = 0; i <= kRings; ++i) {
    const double t = static_cast<double>(i) / kRings, phi = std::numbers::pi * t;
    for (int j = 0; j <= kSegments; ++j) {
      const double s = static_cast<double>(j) / kSegments;
      const Vec3 p = around(2 * std::numbers::pi * s, r * std::sin(phi), -r * std::cos(phi));
      const Vec3 n = i == 0 ? Vec3(0, -1, 0) : i == kRings ? Vec3(0, 1, 0) : Vec3(p / r);
      addVertex(out, p, n, s, t);
    }
  }
  auto at = [&](int i, int j) { return first + i * (kSegments + 1) + j; };
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      if (i > 0) addTriangle(out, at(i, j), at(i, j + 1), at(i + 1, j + 1));
      if (i + 1 < kRings) addTriangle(out, at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
}

// A disc at height y facing `ny` (±1), textured as X3D's caps.
void cap(MeshPart& out, double radius, double y, double ny) {
  const Vec3 n(0, ny, 0);
  const std::uint32_t centre = addVertex(out, Vec3(0, y, 0), n, 0.5, 0.5);
  std::vector<std::uint32_t> rim;
  for (int j = 0; j <= kSegments; ++j) {
    const double theta = 2 * std::numbers::pi * j / kSegments;
    const Vec3 p = around(theta, radius, y);
    rim.push_back(
        addVertex(out, p, n, 0.5 + p.x() / (2 * radius), 0.5 - ny * p.z() / (2 * radius)));
  }
  for (int j = 0; j < kSegments; ++j) addTriangle(out, centre, rim[j], rim[j + 1]);
}

// The side of a cylinder (topRadius = bottomRadius) or cone (topRadius 0).
void side(MeshPart& out, double bottomRadius, double topRadius, double height) {
  const double slope = (bottomRadius - topRadius) / height;
  std::vector<std::uint32_t> bottom, top;
  for (int j = 0; j <= kSegments; ++j) {
    const double s = static_cast<double>(j) / kSegments, theta = 2 * std::numbers::pi * s;
    const Vec3 n = around(theta, 1, slope).normalized();
    bottom.push_back(addVertex(out, around(theta, bottomRadius, -height / 2), n, s, 0));
    top.push_back(addVertex(out, around(theta, topRadius, height / 2), n, s, 1));
  }
  for (int j = 0; j < kSegments; ++j) {
    if (topRadius > 0)
      addQuad(out, bottom[j], bottom[j + 1], top[j + 1], top[j]);
    else
      addTriangle(out, bottom[j], bottom[j + 1], top[j]);
  }
}

bool flag(const parser::Node& g, const char* name) { return readNumber(g, name, 1) != 0; }

}  // namespace

bool tessellatePrimitive(const parser::Node& g, MeshPart& out) {
  if (g.type == "Box") {
    box(g, out);
  } else if (g.type == "Sphere") {
    sphere(g, out);
  } else if (g.type == "Cylinder") {
    const double r = readNumber(g, "radius", 1), h = readNumber(g, "height", 2);
    if (flag(g, "side")) side(out, r, r, h);
    if (flag(g, "top")) cap(out, r, h / 2, 1);
    if (flag(g, "bottom")) cap(out, r, -h / 2, -1);
  } else if (g.type == "Cone") {
    const double r = readNumber(g, "bottomRadius", 1), h = readNumber(g, "height", 2);
    if (flag(g, "side")) side(out, r, 0, h);
    if (flag(g, "bottom")) cap(out, r, -h / 2, -1);
  } else {
    return false;
  }
  return true;
}

}  // namespace hanim::gltf::detail
