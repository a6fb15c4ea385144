// Writing a humanoid as glTF 2.0 (.glb binary, .gltf JSON) or VRM (1.0 or 0.x, binary), so that
// three.js / Blender / VRM apps show the same skeleton, skin, rigid meshes and clips that hanim
// computes. TinyGLTF does the JSON, base64 and GLB chunks; this is the mapping.
//
// - Nodes: a humanoid node carries the Humanoid's own transform fields (and, when the scene
//   wraps it in Transforms, an "enclosing" node above it carries their product), so glTF world
//   = humanoid-to-world · humanoid space. Joint j gets a node whose world matrix is
//   W_j = G_j · T(c_j) (origin at the joint centre). Its local matrix is
//   M_j = T(−c_p) · offset_j · L_j · T(c_j) = T(t + c_j − c_p) · R(r) · S(s) when offset_j is
//   the identity and scaleOrientation is trivial, so every key maps one to one (translations
//   shifted by a constant). An offset that is a similarity (rotation, uniform scale,
//   translation) folds into the same map (r → q_O·r, s → σ·s, t → O·(t + c_j) − c_p); anything
//   else (shear) is approximated with the warning "gltf-not-trs".
// - Skin: the joints in `joints` field order (Humanoid::jointList), inverse bind matrices
//   IBM_j = T(−c_j) · B_j (B_j the jointBinding* matrix), so W_j · IBM_j = G_j · B_j = K_j and
//   glTF's Σ w · W · IBM · v is hanim's skin. H-Anim weights are additive: when a vertex's
//   weights sum to s < 1 the remainder 1 − s goes to one extra static joint node (child of the
//   humanoid node, identity local matrix and IBM), whose K is the identity. Sums above 1 and
//   negative weights cannot be written exactly: negative weights are dropped, sums above 1
//   renormalised (warnings "gltf-weight-negative", "gltf-weight-renormalised", with counts).
//   More than 4 influences use JOINTS_1 / WEIGHTS_1 and further sets.
// - Geometry: the skin Shapes (vertices split where normals / texture coordinates are per
//   corner) and the rigid Shapes of segments, sites and joints (IndexedFaceSet, IndexedTriangle
//   Set, TriangleSet, Indexed/TriangleFanSet, Indexed/TriangleStripSet, Box, Sphere, Cylinder,
//   Cone), baked into the owning joint's frame under a child node with translation −c_j (world
//   G_j). Other geometry is skipped with the warning "gltf-geometry-skipped". Normals: the
//   node's own, else generated with its creaseAngle. Material → pbrMetallicRoughness
//   (metallic 0, roughness 1 − shininess, alpha BLEND when transparent), PhysicalMaterial →
//   its fields; ImageTexture (a local PNG / JPEG, refused outside the model's folder unless
//   allowOutsideFolder) embedded in a bufferView.
// - Clips (anim::extractClips): one glTF animation per clip, input = key × cycleInterval,
//   rotations as xyzw quaternions (signs chosen so neighbours take the short way, as hanim's
//   slerp does), LINEAR, or STEP for Interpolation::Step. An X3D step (equal keys) becomes a
//   key kStepNudge seconds (at most half the previous interval) before the step, holding the
//   value hanim plays there, then the step's last value: the played value differs from
//   hanim's only inside that interval (by up to the step's size). Keys outside [0, 1] are cut
//   at 0 and 1. Tracks on the Humanoid drive the humanoid node; tracks on segments and sites
//   are skipped ("gltf-track-skipped").
// - VRM 1.0 (VRMC_vrm) / 0.x (VRM): humanoid bones from the 2019 joint names
//   (gltf/bone_names.h), meta from the file's META title / creator. The VRM 0.x model is turned
//   to face −Z (a 180° turn about Y on the root node), as VRM 0.x apps expect.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "hanim/humanoid.h"
#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::gltf {

// .glb and .vrm: binary. .gltf: one JSON file, buffers and images embedded as data: URIs (one
// self-contained file, written atomically like every other output).
enum class GltfContainer : std::uint8_t { Glb, Gltf };
enum class VrmVersion : std::uint8_t { None, Vrm1, Vrm0 };

// An X3D step (equal keys) is written as a key this many seconds before the later one.
inline constexpr double kStepNudge = 1e-4;

struct GltfWriteOptions {
  GltfContainer container = GltfContainer::Glb;
  VrmVersion vrm = VrmVersion::None;
  bool allowOutsideFolder = false;  // ImageTexture URLs leaving the model's folder
  bool animations = true;           // write the clips
  bool prettyPrint = false;         // .gltf JSON indented
};

struct GltfWriteReport {
  int joints = 0;      // joint nodes
  int skins = 0;       // 0 or 1
  int meshes = 0;      // glTF meshes (the skin's and one per joint / humanoid with geometry)
  int primitives = 0;  // one per Shape
  int vertices = 0;    // over all primitives
  int triangles = 0;
  int materials = 0, textures = 0;
  int animations = 0, channels = 0;
  bool remainderJoint = false;               // the extra static joint for weights summing below 1
  int weightsRenormalised = 0;               // skin vertices whose weights summed above 1
  int weightsNegative = 0;                   // negative weights dropped
  int stepsNudged = 0;                       // equal key pairs written as a nudged key
  std::vector<std::string> vrmBones;         // VRM bones written
  std::vector<std::string> missingVrmBones;  // required VRM bones with no joint
};

struct GltfOutput {
  std::string bytes;  // the .glb / .gltf / .vrm file
  GltfWriteReport report;
};

// The container and VRM version an output name asks for: .glb → Glb, .gltf → Gltf, .vrm → Glb
// with VRM 1.0 (VRM 0.x when `vrm0`); nullopt for other extensions.
struct GltfFormat {
  GltfContainer container = GltfContainer::Glb;
  VrmVersion vrm = VrmVersion::None;
};
std::optional<GltfFormat> gltfFormatFromExtension(const std::string& path, bool vrm0 = false);

// The humanoid `h` of `scene` with `clips`. `scene.sourcePath` locates texture files and names
// the file in diagnostics. Errors (nothing written): "gltf-serialise" (TinyGLTF failed).
Result<GltfOutput> writeGltf(const parser::Scene& scene, const Humanoid& h,
                             const std::vector<anim::Clip>& clips,
                             const GltfWriteOptions& options = {});

// The scene's first humanoid and its clips (anim::extractClips); an error "no-humanoid" when
// there is none. Diagnostics of building the humanoid and its clips are included.
Result<GltfOutput> writeGltf(const parser::Scene& scene, const GltfWriteOptions& options = {});

}  // namespace hanim::gltf
