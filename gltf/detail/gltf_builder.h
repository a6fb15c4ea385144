// The writer's shared state (gltf/write_gltf.h): the TinyGLTF model being filled, its one
// buffer, the diagnostics, and the steps that write_gltf.cpp runs in order (one file each).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "gltf/write_gltf.h"
#include "hanim/humanoid.h"
#include "hanim/skin.h"

namespace hanim::gltf::detail {

// A glTF node's translation / rotation / scale.
struct Trs {
  Vec3 t = Vec3::Zero();
  Quat r = Quat::Identity();
  Vec3 s = Vec3::Ones();
};

// How joint j's pose maps onto its node: M_j = T(−c_p)·offset_j·L_j·T(c_j) with
// offset_j = T(ot)·(σ·Q) (a similarity), so t → ot + σ·Q·(t + c_j) − c_p, r → Q·r, s → σ·s.
struct JointMap {
  Vec3 center = Vec3::Zero(), parentCenter = Vec3::Zero(), offsetTranslation = Vec3::Zero();
  Quat offsetRotation = Quat::Identity();
  double offsetScale = 1;
  Vec3 translation(const Vec3& t) const {
    return offsetTranslation + offsetScale * (offsetRotation * (t + center)) - parentCenter;
  }
  Quat rotation(const Quat& r) const { return offsetRotation * r; }
  Vec3 scale(const Vec3& s) const { return offsetScale * s; }
};

// The same for the humanoid node: X(fields) = T(t + c − R·S·c)·R·S when S is uniform or
// scaleOrientation trivial (rest R and S used for the translation's shift).
struct HumanoidMap {
  Vec3 shift = Vec3::Zero();  // c − R_rest·S_rest·c
};

// A Shape found under some nodes, with the product of the Transforms above it.
struct ShapeRef {
  const parser::Node* shape = nullptr;
  Affine frame = Affine::Identity();
};

struct GltfBuilder {
  const parser::Scene* scene = nullptr;
  const Humanoid* humanoid = nullptr;
  GltfWriteOptions options;
  std::string file;  // for diagnostics
  tinygltf::Model model;
  std::vector<unsigned char>& bytes() { return model.buffers[0].data; }
  parser::Diagnostics diagnostics;
  GltfWriteReport report;

  // Nodes.
  int enclosingNode = -1, humanoidNode = -1, skinMeshNode = -1, remainderNode = -1;
  std::vector<int> jointNodes;  // by tree index
  std::vector<JointMap> jointMaps;
  HumanoidMap humanoidMap;
  std::vector<int> sceneRoots;
  // Materials by (Appearance node, doubleSided).
  std::map<std::pair<const parser::Node*, bool>, int> materials;
  std::map<std::string, int> images;            // by resolved path
  std::map<const parser::Node*, int> textures;  // by ImageTexture node; -1 when not embedded
  std::set<std::string> nodeNames;
  struct Skipped {
    parser::SourceLoc loc;  // of the first node
    int count = 0;
  };
  std::map<std::string, Skipped> skippedGeometry;  // by "type: reason"
  std::vector<ShapeRef> humanoidShapes;  // skin Shapes not on the skinCoord: static, humanoid space

  GltfBuilder();
  void warn(const std::string& code, parser::SourceLoc loc, const std::string& message);
  int addNode(tinygltf::Node node);
  void addChild(int parent, int child);

  // Buffer data: a bufferView over a copy of the bytes (4-byte aligned); target 0 for none.
  int addBufferView(const void* data, std::size_t size, int target);
  // FLOAT accessors; `type` TINYGLTF_TYPE_SCALAR / VEC2 / VEC3 / VEC4 / MAT4. `bounds` writes
  // min / max (required for POSITION and animation inputs).
  int addFloatAccessor(std::span<const float> values, int type, int target, bool bounds);
  int addIndexAccessor(std::span<const std::uint32_t> indices, std::size_t vertexCount);
  int addJointsAccessor(std::span<const std::uint16_t> joints);  // VEC4 unsigned short
};

// glTF's TRS of an affine matrix; false (and the nearest rotation) when it has shear.
bool decomposeTrs(const Affine& m, Trs& out);
std::vector<double> toVector(const Vec3& v);
std::vector<double> toVector(const Quat& q);  // x y z w

// The Shapes under `nodes` through Transform, Group and its kin (Switch: the chosen child, LOD:
// the first); H-Anim nodes are not entered.
void collectShapes(const std::vector<parser::NodePtr>& nodes, const Affine& frame,
                   std::vector<ShapeRef>& out);
// The glTF material of a Shape's appearance (made once per Appearance node and sidedness).
int materialFor(GltfBuilder& b, const parser::Node& shape);
// One primitive (POSITION, NORMAL, TEXCOORD_0 when the part has them, indices) added to `mesh`.
struct MeshPart;
tinygltf::Primitive& addPrimitive(GltfBuilder& b, tinygltf::Mesh& mesh, const MeshPart& part,
                                  int material);
// The Shape's geometry as a part; false (with the warning "gltf-geometry-skipped") when it
// cannot be written. `points` replaces the Coordinate's points (the skin).
bool shapePart(GltfBuilder& b, const parser::Node& shape, MeshPart& part,
               const std::vector<Vec3>* points = nullptr);

// The "gltf-geometry-skipped" warnings, one per geometry type and reason.
void warnSkippedGeometry(GltfBuilder& b);

// Steps, in the order write_gltf.cpp runs them.
void writeSkeleton(GltfBuilder& b);     // gltf_skeleton_out.cpp
void writeSkin(GltfBuilder& b);         // gltf_skin_out.cpp
void writeRigidMeshes(GltfBuilder& b);  // gltf_mesh_out.cpp
void writeAnimations(GltfBuilder& b,
                     const std::vector<anim::Clip>& clips);  // gltf_animation_out.cpp
void writeVrm(GltfBuilder& b);                               // gltf_vrm_out.cpp

// Node names: the joint's name, else its DEF, else "joint_<i>"; unique in the file.
std::string uniqueNodeName(GltfBuilder& b, std::string name);

}  // namespace hanim::gltf::detail
