// Meshes of the glTF writer (gltf/write_gltf.h): Shapes found under nodes, their primitives, and
// the rigid geometry of joints, segments and sites under a child of each joint's node.
#include <algorithm>

#include "gltf/detail/gltf_builder.h"
#include "gltf/detail/gltf_geometry.h"
#include "hanim/detail/node_fields.h"

namespace hanim::gltf::detail {
namespace {

using hanim::detail::readInts;
using hanim::detail::readNode;
using hanim::detail::readNodes;
using hanim::detail::readTransformFields;

std::vector<float> floats(const std::vector<Vec3>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const Vec3& p : v)
    for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>(p[c]));
  return out;
}

// Unit normals after the conversion to float (the validator checks their length).
std::vector<float> unitFloats(const std::vector<Vec3>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const Vec3& n : v) {
    const Eigen::Vector3f f = n.cast<float>().normalized();
    out.insert(out.end(), {f.x(), f.y(), f.z()});
  }
  return out;
}

// X3D's default texture coordinates: the bounding box's largest side is s, the next t.
std::vector<Eigen::Vector2d> defaultTexCoords(const std::vector<Vec3>& p) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const Vec3 size = hi - lo;
  int s = 0;
  for (int c = 1; c < 3; ++c)
    if (size[c] > size[s]) s = c;
  int t = s == 0 ? 1 : 0;
  for (int c = 0; c < 3; ++c)
    if (c != s && size[c] > size[t]) t = c;
  const double scale = size[s] > 0 ? 1 / size[s] : 1;
  std::vector<Eigen::Vector2d> out;
  for (const Vec3& q : p) out.emplace_back((q[s] - lo[s]) * scale, 1 - (q[t] - lo[t]) * scale);
  return out;
}

bool groupingNode(const std::string& type) {
  return type == "Group" || type == "StaticGroup" || type == "Collision" || type == "Anchor" ||
         type == "Billboard" || type == "Transform";
}

}  // namespace

void collectShapes(const std::vector<parser::NodePtr>& nodes, const Affine& frame,
                   std::vector<ShapeRef>& out) {
  for (const parser::NodePtr& n : nodes) {
    if (!n || hanimKind(*n) != HAnimKind::None) continue;
    if (n->type == "Shape") {
      out.push_back({n.get(), frame});
    } else if (groupingNode(n->type)) {
      const Affine f =
          n->type == "Transform" ? Affine(frame * x3dTransform(readTransformFields(*n))) : frame;
      collectShapes(readNodes(*n, "children"), f, out);
    } else if (n->type == "Switch") {
      const std::vector<parser::NodePtr> kids =
          readNodes(*n, "children").empty() ? readNodes(*n, "choice") : readNodes(*n, "children");
      const std::vector<std::int32_t> which = readInts(*n, "whichChoice");
      if (!which.empty() && which[0] >= 0 && static_cast<std::size_t>(which[0]) < kids.size())
        collectShapes({kids[which[0]]}, frame, out);
    } else if (n->type == "LOD") {
      std::vector<parser::NodePtr> kids = readNodes(*n, "children");
      if (kids.empty()) kids = readNodes(*n, "level");
      if (!kids.empty()) collectShapes({kids[0]}, frame, out);
    }
  }
}

bool shapePart(GltfBuilder& b, const parser::Node& shape, MeshPart& part,
               const std::vector<Vec3>* points) {
  parser::NodePtr geometry = readNode(shape, "geometry");
  if (!geometry) return false;
  std::string why;
  if (triangulateGeometry(*geometry, part, why, points)) return true;
  // One warning per geometry type and reason, at its first node, with the count.
  auto [it, fresh] = b.skippedGeometry.try_emplace(geometry->type + ": " + why);
  if (fresh) it->second.loc = geometry->loc;
  ++it->second.count;
  return false;
}

void warnSkippedGeometry(GltfBuilder& b) {
  for (const auto& [what, skipped] : b.skippedGeometry) {
    const std::string type = what.substr(0, what.find(':'));
    b.warn("gltf-geometry-skipped", skipped.loc,
           type + " not written to glTF (" + what.substr(what.find(':') + 2) + ")" +
               (skipped.count > 1
                    ? ": " + std::to_string(skipped.count) + " such nodes, the first here"
                    : ""));
  }
}

tinygltf::Primitive& addPrimitive(GltfBuilder& b, tinygltf::Mesh& mesh, const MeshPart& part,
                                  int material) {
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.material = material;
  p.attributes["POSITION"] = b.addFloatAccessor(floats(part.positions), TINYGLTF_TYPE_VEC3,
                                                TINYGLTF_TARGET_ARRAY_BUFFER, true);
  p.attributes["NORMAL"] = b.addFloatAccessor(unitFloats(part.normals), TINYGLTF_TYPE_VEC3,
                                              TINYGLTF_TARGET_ARRAY_BUFFER, false);
  const bool textured =
      material >= 0 && b.model.materials[material].pbrMetallicRoughness.baseColorTexture.index >= 0;
  if (textured) {  // texture coordinates only where a texture uses them
    const std::vector<Eigen::Vector2d> uv =
        part.texCoords.empty() ? defaultTexCoords(part.positions) : part.texCoords;
    std::vector<float> f;
    f.reserve(uv.size() * 2);
    for (const Eigen::Vector2d& t : uv)
      f.insert(f.end(), {static_cast<float>(t.x()), static_cast<float>(t.y())});
    p.attributes["TEXCOORD_0"] =
        b.addFloatAccessor(f, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  p.indices = b.addIndexAccessor(part.triangles, part.vertexCount());
  mesh.primitives.push_back(std::move(p));
  return mesh.primitives.back();
}

namespace {

// One mesh from the Shapes, each baked into `frame`·(its own frame); -1 when none is written.
int meshOf(GltfBuilder& b, const std::vector<ShapeRef>& shapes, const std::string& name) {
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (const ShapeRef& s : shapes) {
    MeshPart part;
    if (!shapePart(b, *s.shape, part)) continue;
    transformPart(part, s.frame);
    addPrimitive(b, mesh, part, materialFor(b, *s.shape));
  }
  if (mesh.primitives.empty()) return -1;
  b.model.meshes.push_back(std::move(mesh));
  return static_cast<int>(b.model.meshes.size() - 1);
}

// A child of `parent` holding the mesh, placed at `translation` in the parent's frame.
void placeMesh(GltfBuilder& b, int parent, int mesh, const Vec3& translation,
               const std::string& name) {
  tinygltf::Node n;
  n.name = uniqueNodeName(b, name);
  n.mesh = mesh;
  if (!translation.isZero(0)) n.translation = toVector(translation);
  b.addChild(parent, b.addNode(std::move(n)));
}

std::vector<parser::NodePtr> childrenOf(const parser::NodePtr& node) {
  return node ? readNodes(*node, "children") : std::vector<parser::NodePtr>{};
}

}  // namespace

void writeRigidMeshes(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  const int n = h.jointCount();
  // Per joint: its own non-H-Anim children, its segments' and its sites' children, in the
  // joint's frame (humanoid space through G_j).
  std::vector<std::vector<ShapeRef>> byJoint(n);
  std::vector<ShapeRef> humanoidShapes = b.humanoidShapes;
  for (int j = 0; j < n; ++j)
    collectShapes(childrenOf(h.joints[j].origin.node), Affine::Identity(), byJoint[j]);
  for (const Segment& s : h.segments)
    if (s.joint >= 0) collectShapes(childrenOf(s.origin.node), s.offset, byJoint[s.joint]);
  for (const Site& s : h.sites) {
    const Affine frame = s.offset * x3dTransform(s.local);
    collectShapes(childrenOf(s.origin.node), frame,
                  s.joint >= 0 ? byJoint[s.joint] : humanoidShapes);
  }
  for (int j = 0; j < n; ++j) {
    if (byJoint[j].empty()) continue;
    const std::string& name = b.model.nodes[b.jointNodes[j]].name;
    const int mesh = meshOf(b, byJoint[j], name + "_geometry");
    if (mesh >= 0) placeMesh(b, b.jointNodes[j], mesh, -h.centers[j], name + "_geometry");
  }
  if (!humanoidShapes.empty()) {
    const std::string& name = b.model.nodes[b.humanoidNode].name;
    const int mesh = meshOf(b, humanoidShapes, name + "_geometry");
    if (mesh >= 0) placeMesh(b, b.humanoidNode, mesh, Vec3::Zero(), name + "_geometry");
  }
}

}  // namespace hanim::gltf::detail
