// X3D geometry nodes as triangle lists with per-vertex attributes, for the glTF writer: the
// faces of IndexedFaceSet (convex polygons as fans), the triangle / fan / strip sets, and the
// primitives Box, Sphere, Cylinder, Cone tessellated. A vertex is split wherever its normal or
// texture coordinate differs between corners; `coordIndex` keeps, per vertex, the index of the
// Coordinate point it came from (for the skin weights; -1 for primitives).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hanim/transform.h"
#include "parser/scene.h"

namespace hanim::gltf::detail {

struct MeshPart {
  std::vector<Vec3> positions, normals;
  std::vector<Eigen::Vector2d> texCoords;  // glTF convention (v down); empty when none
  std::vector<std::int32_t> coordIndex;
  std::vector<std::uint32_t> triangles;  // counter-clockwise, 3 per triangle
  const parser::Node* coord = nullptr;   // the Coordinate node, when the geometry has one

  std::size_t vertexCount() const { return positions.size(); }
};

// The triangles of one geometry node; false (with `why`) for a type not handled or an empty
// geometry. Points come from the node's Coordinate, except for the skin: `points` (when not
// null) replaces the Coordinate's points (the skinCoord read by hanim).
bool triangulateGeometry(const parser::Node& geometry, MeshPart& out, std::string& why,
                         const std::vector<Vec3>* points = nullptr);

// Box, Sphere, Cylinder, Cone (X3D sizes and texture layout); false for other types.
bool tessellatePrimitive(const parser::Node& geometry, MeshPart& out);

// Applies `m` to positions and normals (inverse transpose, renormalised); a mirroring `m`
// reverses the triangles so that they stay counter-clockwise.
void transformPart(MeshPart& part, const Affine& m);

}  // namespace hanim::gltf::detail
